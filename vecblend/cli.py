"""The ``vecblend`` command: argument parsing and calls into the public API, nothing else."""

from __future__ import annotations

import argparse
import sys

from .errors import VecblendError

EPILOG = """\
examples:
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
    i = sub.add_parser(
        "info",
        help="describe an SVG file: shapes, contours, segments, bounds, paints",
        description="Print what vecblend reads from IN.svg: size, viewBox, and per shape its "
        "contours, segments, bounds and paint.",
    )
    i.add_argument("input", metavar="IN.svg")
    return p


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    from . import api

    try:
        if args.command == "render":
            api.render_file(args.input, args.output, width=args.width, height=args.height, background=args.background)
        elif args.command == "info":
            print(api.describe(api.read_svg(args.input)))
    except VecblendError as e:
        print(f"vecblend: error: {e}", file=sys.stderr)
        return 1
    except ValueError as e:
        print(f"vecblend: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())


def main_exit() -> None:
    """Console-script entry point."""
    sys.exit(main())
