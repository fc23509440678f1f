"""The animated SVG in a real browser: headless Chromium, paused at a few times, matches our
own rendering of the morph at those times."""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from vecblend import morph, read_svg, render_array
from vecblend.render.animation import animated_svg

from .conftest import SAMPLES

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="no Chromium on this machine (Debian package 'chromium'; .ci/run installs it)")

PAGE = """<!DOCTYPE html><html><head><style>html,body{{margin:0;background:#fff}}svg{{display:block}}</style></head>
<body>{svg}<script>
const s = document.querySelector('svg');
s.setAttribute('width', '{size}'); s.setAttribute('height', '{size}');
s.pauseAnimations(); s.setCurrentTime({time});
</script></body></html>"""


def screenshot(html: str, size: int) -> np.ndarray:
    with tempfile.TemporaryDirectory() as d:
        page = Path(d) / "page.html"
        page.write_text(html)
        shot = Path(d) / "shot.png"
        subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--hide-scrollbars", f"--user-data-dir={d}/profile", f"--window-size={size},{size}",
             "--force-device-scale-factor=1", "--virtual-time-budget=2000", f"--screenshot={shot}", page.as_uri()],
            check=True, capture_output=True, timeout=120,
        )
        with Image.open(shot) as im:
            return np.array(im.convert("RGB"))


@pytest.mark.parametrize("pair", [("heart", "ring"), ("heart", "star"), ("star", "ring")])
def test_animated_svg_matches_our_frames(pair: tuple[str, str]) -> None:
    """Colours, and a colour turning into a gradient (the gradient's stops and geometry
    are what is animated: Chromium does not animate a switch between url() fills)."""
    m = morph(read_svg(SAMPLES / f"{pair[0]}.svg"), read_svg(SAMPLES / f"{pair[1]}.svg"))
    frames, fps, size = 11, 10.0, 200
    svg = animated_svg(m, frames=frames, fps=fps, loop=False)
    duration = frames / fps
    for k in (0, 3, 5, 8):
        t = k / (frames - 1)
        # SMIL keyTimes sit at k/(frames-1) of the duration
        shot = screenshot(PAGE.format(svg=svg, size=size, time=t * duration), size)
        ours = render_array(m.at(t), size, size, background="white")[..., :3]
        assert shot.shape == ours.shape
        differ = (np.abs(shot.astype(int) - ours.astype(int)).max(-1) > 24).mean()
        assert differ < 0.01, f"t={t}: {differ:.1%} of pixels differ from our rendering"
