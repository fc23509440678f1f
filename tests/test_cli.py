"""The CLI verbs through main([...]), as a user runs them."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
from PIL import Image

from vecblend.cli import main

from .conftest import SAMPLES


def test_render(tmp_path) -> None:
    out = tmp_path / "star.png"
    assert main(["render", str(SAMPLES / "star.svg"), "-o", str(out), "--width", "64", "--background", "white"]) == 0
    im = np.array(Image.open(out).convert("RGBA"))
    assert im.shape == (64, 64, 4) and (im[..., 3] == 255).all()
    assert (im[32, 32, :3] != 255).any()  # the star covers the centre


def test_info(capsys) -> None:
    assert main(["info", str(SAMPLES / "ring.svg")]) == 0
    out = capsys.readouterr().out
    assert "1 shapes, 2 contours" in out and "evenodd" in out and "viewBox 0 0 240 240" in out


def test_help_teaches() -> None:
    r = subprocess.run([sys.executable, "-m", "vecblend.cli", "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and "render" in r.stdout and "examples:" in r.stdout


def test_missing_input_one_line(tmp_path, capsys) -> None:
    assert main(["info", str(tmp_path / "none.svg")]) == 1
    err = capsys.readouterr().err
    assert err.strip().endswith("none.svg: no such file") and err.count("\n") == 1


def test_importing_submodules_keeps_the_functions() -> None:
    """Importing the modules behind ``vecblend.morph`` and ``vecblend.correspond`` (the
    functions) must not hide them, in any import form."""
    import subprocess
    import sys

    code = ("import vecblend.morph.sample, vecblend.morph.plan, vecblend.correspondence.core, vecblend\n"
            "import vecblend.correspondence._kernels as K\n"
            "assert callable(vecblend.morph) and callable(vecblend.correspond), (vecblend.morph, vecblend.correspond)\n"
            "from vecblend.morph.sample import Morph\n"
            "from vecblend.morph import MorphPlan\n"
            "import vecblend.morph.transfer\n"
            "assert callable(vecblend.morph) and vecblend.MorphPlan is MorphPlan\n"
            "assert vecblend.Morph is Morph and K.OK == 0\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_first_morph_says_it_is_compiling(tmp_path, monkeypatch, capsys) -> None:
    """A morph that will compile the kernels says so first; once they are cached, it does
    not. (The check looks for numba's index files where numba keeps them.)"""
    from vecblend import api, kernel_cache

    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache"))
    assert not kernel_cache.kernels_cached()
    index = tmp_path / "cache" / "work" / "main" / "vecblend" / "correspondence"
    index.mkdir(parents=True)
    (index / "_kernels.lattice_path-412.py311.nbi").write_bytes(b"")
    assert kernel_cache.kernels_cached()

    out = tmp_path / "mid.svg"
    args = ["frame", str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "--t", "0.5", "-o", str(out)]
    for cached in (False, True):
        monkeypatch.setattr(api, "kernels_cached", lambda cached=cached: cached)
        assert main(args) == 0 and out.exists()
        err = capsys.readouterr().err
        assert ("compiling the correspondence kernels" in err) is not cached


def test_a_path_typo_warns_once_and_nothing_else_leaks(tmp_path, capsys) -> None:
    """The issue's example: the path is drawn up to the typo, one warning line names the
    file and the place, and no numpy warning reaches the terminal (a shape of lines only
    has no area: pairing compares it by a floor, not log(0))."""
    bad = tmp_path / "typo.svg"
    bad.write_text('<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">'
                   '<path d="M10 10 L 90 10 L 9O 90 Z"/></svg>')
    assert main(["morph", str(bad), str(SAMPLES / "star.svg"), "-o", str(tmp_path / "x.gif"), "--frames", "3"]) == 0
    err = [line for line in capsys.readouterr().err.splitlines() if "warning" in line]
    assert len(err) == 1 and f"{bad}: <path>: expected a number for 'L'" in err[0]


def test_the_correspondence_kernels_compile_at_their_own_level(tmp_path) -> None:
    """In a fresh process with an empty cache, the kernels are compiled at
    ``CORRESPONDENCE_OPT`` and numba's own level is back afterwards; a ``NUMBA_OPT`` of the
    user's is left alone."""
    code = (
        "import numba.core.config as c\n"
        "from vecblend import kernel_cache as k\n"
        "seen = []\n"
        "import numba.core.compiler as comp\n"
        "orig = comp.compile_extra\n"
        "def spy(*a, **kw):\n"
        "    seen.append(int(vars(c)['OPT']))\n"
        "    return orig(*a, **kw)\n"
        "comp.compile_extra = spy\n"
        "import numba.core.dispatcher as d\n"
        "d.compiler.compile_extra = spy\n"
        "import vecblend.correspondence.cyclic\n"
        "import json\n"
        "print(json.dumps([sorted(set(seen)), int(vars(c)['OPT']), k.CORRESPONDENCE_OPT]))\n"
    )
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    env.pop("NUMBA_OPT", None)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    levels, after, wanted = json.loads(r.stdout.splitlines()[-1])
    assert levels == [wanted] and after == 3
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env={**env, "NUMBA_OPT": "1", "NUMBA_CACHE_DIR": str(tmp_path / "cache1")})
    assert r.returncode == 0, r.stderr
    levels, after, _ = json.loads(r.stdout.splitlines()[-1])
    assert levels == [1] and after == 1


def test_warnings_are_capped_per_file_and_strict_makes_them_errors(tmp_path, capsys) -> None:
    """Recoverable problems are one line each, at most WARNINGS_PER_FILE per file and then a
    count; --strict makes the first an error (exit 1, one line, no output written)."""
    from vecblend.cli import WARNINGS_PER_FILE, main

    bad = tmp_path / "bad.svg"
    bad.write_text('<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">'
                   + '<path d="M10 10 L 90 10 L 9O 90 Z"/>' * (WARNINGS_PER_FILE + 2) + "</svg>")
    assert main(["info", str(bad)]) == 0
    err = capsys.readouterr().err.splitlines()
    assert len(err) == WARNINGS_PER_FILE + 1
    assert all(line.startswith(f"vecblend: warning: {bad}: <path>: expected a number") for line in err[:-1])
    assert err[-1] == f"vecblend: warning: {bad}: 2 more warnings"
    out = tmp_path / "x.png"
    assert main(["render", str(bad), "-o", str(out), "--strict"]) == 1
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith(f"vecblend: error: {bad}: <path>: expected a number")
    assert not out.exists()
