"""The ``vecblend`` command: argument parsing and calls into the public API, nothing else."""

from __future__ import annotations

import argparse
import sys
from typing import Callable

from .errors import VecblendError

EPILOG = """\
examples:
  vecblend morph heart.svg star.svg -o morph.gif --frames 40 --size 256
  vecblend morph a.svg b.svg -o frames/ --format png --size 512x512
  vecblend morph a.svg b.svg -o morph.svg --pingpong          (animated SVG, plays in browsers)
  vecblend morph a.svg b.svg -o morph.html                    (a page with a t slider)
  vecblend frame a.svg b.svg --t 0.5 -o middle.svg
  vecblend morph face_a.svg face_b.svg -o faces.gif --features faces.features.json
  vecblend warp logo.svg -o twisted.svg --twist 0.8
  vecblend render icon.svg -o icon.png --width 512
  vecblend render logo.svg -o logo.png --width 800 --height 600 --background white
  vecblend info drawing.svg

Every error is one line on stderr and exit status 1; output files are written
atomically, so a failed run never leaves a half-written file.
"""


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="vecblend",
        description="Blend (morph) 2D vector drawings; read, render and inspect SVG.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = p.add_subparsers(dest="command", metavar="COMMAND", required=True)
    r = sub.add_parser(
        "render",
        help="render an SVG file to PNG with skia",
        description="Render IN.svg to a PNG. With neither --width nor --height the SVG's own size is "
        "used; with one, the other follows the drawing's aspect ratio; with both, the viewBox is "
        "fitted into that canvas as a browser does (preserveAspectRatio).",
    )
    r.add_argument("input", metavar="IN.svg")
    r.add_argument("-o", "--output", metavar="OUT.png", required=True)
    r.add_argument("--width", type=int, metavar="W", help="canvas width in pixels")
    r.add_argument("--height", type=int, metavar="H", help="canvas height in pixels")
    r.add_argument("--background", metavar="COLOUR", help="any CSS colour (default: transparent)")
    def blend_options(q: argparse.ArgumentParser) -> None:
        q.add_argument("a", metavar="A.svg")
        q.add_argument("b", metavar="B.svg")
        q.add_argument("--method", choices=["work", "merge"], default="work",
                       help="correspondence: least work (Sederberg-Greenwood, default) or circle projection")
        q.add_argument("--path", choices=["auto", "linear", "intrinsic", "rigid", "embedded"], default="auto",
                       help="vertex paths: auto (default: per shape the cheapest that does not knot), linear "
                            "(straight lines), intrinsic (keeps edge lengths and angles), rigid (as rigid as "
                            "possible), embedded (guaranteed never to knot)")
        q.add_argument("--ease", metavar="EASING", help="shape timing: linear, ease-in-out, cubic-bezier(x1,y1,x2,y2), steps(n), ...")
        q.add_argument("--paint-ease", metavar="EASING",
                       help="paint timing (default: as --ease); 'template' keeps colour still at both ends")
        q.add_argument("--features", metavar="F.json",
                       help="corresponding points and lines on A and B (see README): warp then blend")
        q.add_argument("--warp-ease", metavar="EASING", help="timing of the features (default: as --ease)")
        q.add_argument("--pins", metavar="P.json",
                       help="places of A that go to places of B (see README: getting the correspondence you want)")
        q.add_argument("--report", nargs="?", const="text", choices=["text", "json"],
                       help="print what was paired with what (a table; 'json' for tools) on stdout")

    f = sub.add_parser(
        "frame",
        help="write one in-between of two SVG files",
        description="Write the in-between of A.svg and B.svg at time t (0 is A, 1 is B) as SVG, or PNG by extension.",
    )
    blend_options(f)
    f.add_argument("--t", type=float, default=0.5, help="time in [0, 1] (default 0.5)")
    f.add_argument("-o", "--output", metavar="OUT.svg", required=True)
    f.add_argument("--size", metavar="W[xH]", help="pixel size for PNG output")
    f.add_argument("--background", metavar="COLOUR", help="background for PNG output")
    mo = sub.add_parser(
        "morph",
        help="morph two SVG files into an animation or frames",
        description="Morph A.svg into B.svg. OUT picks the form: a folder (numbered SVG frames, or PNG with "
        "--format png), .gif, .png (APNG), .webp, .mp4/.webm (needs vecblend[video]), .svg (one animated SVG, "
        "SMIL) or .html (a page with the animation and a t slider).",
    )
    blend_options(mo)
    mo.add_argument("-o", "--output", metavar="OUT", required=True)
    mo.add_argument("--frames", type=int, default=30, metavar="N", help="frames from A to B inclusive (default 30)")
    mo.add_argument("--size", metavar="W[xH]", help="pixel size of raster output (default: the drawing's size)")
    mo.add_argument("--fps", type=float, default=30.0, help="frames per second (default 30)")
    mo.add_argument("--loop", action=argparse.BooleanOptionalAction, default=True, help="loop forever (default) or play once")
    mo.add_argument("--pingpong", action="store_true", help="play forwards then backwards")
    mo.add_argument("--format", choices=["svg", "png"], default="svg", help="frame files in a folder (default svg)")
    mo.add_argument("--background", metavar="COLOUR", help="background colour (GIF and video default to white)")
    mo.add_argument("--scheduler", metavar="ADDRESS", help="make the frames on this Dask cluster (GIF, APNG, WebP)")
    mo.add_argument("--workers", type=int, metavar="N", help="make the frames on a local Dask cluster of N processes")
    bt = sub.add_parser(
        "batch", help="many morphs on a Dask cluster (local by default)",
        description="Run the morphs of JOBS (one JSON object a line: {\"a\": ..., \"b\": ..., \"out\": ...} and any "
                    "option of 'vecblend morph' by its long name) on Dask, writing OUTDIR/manifest.jsonl as jobs finish.",
    )
    bt.add_argument("jobs", metavar="JOBS.jsonl")
    bt.add_argument("-o", "--output", metavar="OUTDIR", required=True)
    bt.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler, e.g. tcp://host:8786 "
                                                         "(default: a local cluster)")
    bt.add_argument("--workers", type=int, metavar="N", help="local worker processes (default: one a core)")
    bt.add_argument("--resume", action="store_true", help="skip jobs the manifest says are done")
    w = sub.add_parser(
        "warp",
        help="warp an SVG file (features, taper, twist, bend or a lattice)",
        description="Warp IN.svg and write OUT (.svg, .png or .pdf). Curves stay curves: they are refined "
        "until the warped outline is within --tolerance of the true warp of the original.",
    )
    w.add_argument("input", metavar="IN.svg")
    w.add_argument("-o", "--output", metavar="OUT.svg", required=True)
    how = w.add_mutually_exclusive_group(required=True)
    how.add_argument("--features", metavar="F.json", help="move each feature's first position to its second")
    how.add_argument("--taper", type=float, metavar="K", help="width grows by K from the middle to the bottom")
    how.add_argument("--twist", type=float, metavar="A", help="turn by A radians at the corners, 0 at the centre")
    how.add_argument("--bend", type=float, metavar="K", help="bend the width through K radians")
    how.add_argument("--lattice", metavar="L.json", help="free-form deformation lattice (see README)")
    w.add_argument("--tolerance", type=float, metavar="T", help="in drawing units (default: 0.05%% of the diagonal)")
    w.add_argument("--scale-strokes", action="store_true", help="strokes (and user-space gradients) follow the warp's local scale")
    w.add_argument("--size", metavar="W[xH]", help="pixel size for PNG output")
    w.add_argument("--background", metavar="COLOUR", help="background for PNG output")
    i = sub.add_parser(
        "info",
        help="describe an SVG file: shapes, contours, segments, bounds, paints",
        description="Print what vecblend reads from IN.svg: size, viewBox, and per shape its "
        "contours, segments, bounds and paint.",
    )
    i.add_argument("input", metavar="IN.svg")
    for command in sub.choices.values():
        command.add_argument("--strict", action="store_true",
                             help="treat warnings (a path-data error, a cyclic <use>, ...) as errors: exit 1")
    return p


#: warnings printed per file before the rest are only counted
WARNINGS_PER_FILE = 3


def report_errors(call: Callable[[], int | None], prog: str | None = "vecblend", strict: bool = False) -> int:
    """Run ``call``; a :class:`VecblendError` or a bad value (``ValueError``) becomes one line
    on stderr (``PROG: error: ...``) and exit status 1, never a traceback. Our warnings
    (:class:`~vecblend.errors.VecblendWarning`, ``FILE: what``) are one line each, at most
    ``WARNINGS_PER_FILE`` per file and then a count; with ``strict`` the first is an error
    instead. The one place that does so, for this command and the ``fonts_demo`` scripts."""
    import warnings

    from .errors import VecblendWarning

    head = f"{prog + ': ' if prog else ''}"
    seen: dict[str, int] = {}

    def one_line(message: Warning | str, category: type[Warning], *_args: object, **_kw: object) -> None:
        text = str(message)
        where = text.split(": ", 1)[0] if ": " in text else ""
        seen[where] = seen.get(where, 0) + 1
        if seen[where] <= WARNINGS_PER_FILE:
            print(f"{head}warning: {text}", file=sys.stderr)

    def counts() -> None:
        for where, n in seen.items():
            if n > WARNINGS_PER_FILE:
                more = n - WARNINGS_PER_FILE
                print(f"{head}warning: {where + ': ' if where else ''}{more} more warning{'s' * (more > 1)}",
                      file=sys.stderr)

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error" if strict else "always", VecblendWarning)
            warnings.showwarning = one_line
            try:
                return call() or 0
            finally:
                counts()
    except (VecblendError, ValueError, VecblendWarning) as e:
        print(f"{head}error: {e}", file=sys.stderr)
        return 1


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    return report_errors(lambda: _run(args), strict=args.strict)


COMPILING = "vecblend: compiling the correspondence kernels, once per install (a few seconds)..."


def _run(args: argparse.Namespace) -> int | None:
    from . import api

    if args.command in ("frame", "morph") and not api.kernels_cached():
        print(COMPILING, file=sys.stderr)
    if args.command == "render":
        api.render_file(args.input, args.output, width=args.width, height=args.height, background=args.background)
    elif args.command == "info":
        print(api.describe(api.read_svg(args.input)))
    elif args.command == "frame":
        api.frame_file(args.a, args.b, args.t, args.output, method=args.method, path=args.path, ease=args.ease,
                       paint_ease=args.paint_ease, size=api.parse_size(args.size), background=args.background,
                       features=args.features, warp_ease=args.warp_ease, pins=args.pins,
                       report=_reporter(args.report))
    elif args.command == "warp":
        api.warp_file(args.input, args.output, features=args.features, taper=args.taper, twist=args.twist,
                      bend=args.bend, lattice=args.lattice, tolerance=args.tolerance,
                      scale_strokes=args.scale_strokes, size=api.parse_size(args.size), background=args.background)
    elif args.command == "batch":
        from .batch import run_file

        records = run_file(args.jobs, args.output, scheduler=args.scheduler, workers=args.workers, resume=args.resume,
                           progress=sys.stderr.isatty())
        failed = [r for r in records if r.status != "ok"]
        for r in failed:
            print(f"vecblend: error: {r.error}", file=sys.stderr)
        print(f"{len(records) - len(failed)} ok, {len(failed)} failed", file=sys.stderr)
        return 1 if failed else 0
    elif args.command == "morph":
        common = dict(method=args.method, path=args.path, ease=args.ease, paint_ease=args.paint_ease, frames=args.frames,
                      size=api.parse_size(args.size), fps=args.fps, loop=args.loop, pingpong=args.pingpong,
                      background=args.background, progress=sys.stderr.isatty(), features=args.features,
                      warp_ease=args.warp_ease, pins=args.pins, report=_reporter(args.report))
        if args.scheduler is not None or args.workers is not None:
            from .batch.frames import morph_files_on

            kind = morph_files_on(args.a, args.b, args.output, scheduler=args.scheduler, workers=args.workers, **common)
        else:
            kind = api.morph_files(args.a, args.b, args.output, frame_format=args.format, **common)
        print(f"wrote {args.output} ({kind})", file=sys.stderr)
    return 0


def _reporter(fmt: str | None) -> Callable[[object], None] | None:
    """Print a morph's report on stdout, as a table or as JSON."""
    if fmt is None:
        return None

    def show(report: object) -> None:
        if fmt == "json":
            import json

            print(json.dumps(report.to_dict(), indent=1))  # type: ignore[attr-defined]
        else:
            print(report)
        sys.stdout.flush()

    return show


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())


def main_exit() -> None:
    """Console-script entry point."""
    sys.exit(main())
