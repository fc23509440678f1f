"""SVG documents to :class:`~vecblend.model.Drawing` s.

The document layer is vecblend's own, on a hardened XML parser: defusedxml's ElementTree
(no external entities, no DTD fetching) after a pre-pass that allows only *internal* entity
declarations whose total expansion is bounded (Illustrator and the SVG test suites use
them; a "billion laughs" document is refused). CSS comes from :mod:`.style`, path data from
:mod:`.pathdata`, units and transforms from :mod:`.values`.

Covered (SVG 2 unless noted): ``path``, ``rect`` (rx/ry auto rules), ``circle``, ``ellipse``,
``line``, ``polyline``, ``polygon``; ``g``, ``a``, ``switch`` (first child); ``use`` of
elements, ``symbol`` and ``svg``; nested ``svg`` viewports (viewBox, preserveAspectRatio,
clipping unless ``overflow`` is visible); transforms with ``transform-origin``; the cascade
and inheritance; ``currentColor``; group and element ``opacity``; linear and radial
gradients with ``href`` inheritance, units, transforms, spread and stops; ``display``,
``visibility``. Not rendered (ignored): text, images, filters, masks, clip paths, patterns,
markers.
"""

from __future__ import annotations

import math
import os
import re
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import BinaryIO, Union

import defusedxml.ElementTree as DET
import numpy as np
from defusedxml import DefusedXmlException

from .. import config
from ..color import CURRENT_COLOR, parse_color
from ..errors import SVGError, VecblendWarning
from ..io import read_input
from ..model import (
    IDENTITY,
    Affine,
    Color,
    Contour,
    Drawing,
    GradientStop,
    Group,
    LinearGradient,
    Paint,
    RadialGradient,
    Shape,
    apply_affine,
    compose,
    invert,
)
from .pathdata import arc_to_cubics, parse_path_data
from .style import INHERITED, PROPERTIES, local_name, specified_styles
from .values import parse_length, parse_number_list, parse_transform, parse_view_box, viewbox_transform

__all__ = ["read_svg", "parse_svg"]

PathLike = Union[str, "os.PathLike[str]"]
XLINK_HREF = "{http://www.w3.org/1999/xlink}href"
_ENTITY_DECL = re.compile(rb"<!ENTITY\s+(%\s+)?([^\s>]+)\s+(\"[^\"]*\"|'[^']*'|[^>]*)>", re.S)
_SHAPES = frozenset({"path", "rect", "circle", "ellipse", "line", "polyline", "polygon"})
_CONTAINERS = frozenset({"g", "a", "switch"})
_MARKABLE = frozenset({"path", "line", "polyline", "polygon"})


def _marker_ref(value: str) -> str | None:
    """The id in ``url(#id)``, or None."""
    v = value.strip()
    if not v.startswith("url(") or not v.endswith(")"):
        return None
    ref = v[4:-1].strip().strip("'\"")
    return ref[1:] if ref.startswith("#") else None


def _direction(d: np.ndarray) -> float | None:
    """The angle of the first non-zero vector among ``d``'s rows, or None."""
    for v in d:
        if v[0] != 0 or v[1] != 0:
            return math.atan2(float(v[1]), float(v[0]))
    return None


def _bisect(a: float | None, b: float | None) -> float:
    if a is None:
        return b or 0.0
    if b is None:
        return a
    d = (b - a + math.pi) % (2 * math.pi) - math.pi
    return a + d / 2


def _vertices(subpaths: list[tuple[np.ndarray, bool]]) -> list[tuple[float, float, float]]:
    """Every vertex of a path, in order, with the marker direction there (SVG 2 13.7.4):
    the bisector of the incoming and outgoing directions; a subpath's open ends use the one
    direction they have; a closed subpath's start and end use its closing and first
    segments."""
    out = []
    for seg, closed in subpaths:
        if not len(seg):
            continue
        starts = [_direction(s[1:] - s[0]) for s in seg]
        ends = [_direction(s[3] - s[2::-1]) for s in seg]
        first = _bisect(ends[-1], starts[0]) if closed else (starts[0] if starts[0] is not None else ends[0] or 0.0)
        out.append((float(seg[0, 0, 0]), float(seg[0, 0, 1]), first))
        for i in range(1, len(seg)):
            out.append((float(seg[i, 0, 0]), float(seg[i, 0, 1]), _bisect(ends[i - 1], starts[i])))
        last = first if closed else (ends[-1] if ends[-1] is not None else starts[-1] or 0.0)
        out.append((float(seg[-1, 3, 0]), float(seg[-1, 3, 1]), last))
    return out


# --- loading and XML safety -------------------------------------------------------------


def read_svg(source: PathLike | BinaryIO) -> Drawing:
    """Read an SVG file (a path or a binary file object) into a :class:`Drawing`.

    Raises :class:`~vecblend.errors.SVGError` naming the file for anything wrong with it:
    missing, unreadable, too large, malformed or hostile XML, not SVG, ``use`` expanding past
    ``config.MAX_EXPANDED`` elements. A cyclic ``use`` is skipped with a :class:`VecblendWarning`.
    """
    if hasattr(source, "read"):
        name = getattr(source, "name", "<stream>")
        data = source.read(config.MAX_SVG_BYTES + 1)
        if isinstance(data, str):
            data = data.encode("utf-8")
    else:
        name = os.fspath(source)
        data = read_input(name, config.MAX_SVG_BYTES, SVGError, "an SVG file")
    return _parse_bytes(data, str(name))


def parse_svg(text: str | bytes, source: str = "<string>") -> Drawing:
    """Parse SVG markup into a :class:`Drawing`.

    >>> d = parse_svg('<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10">'
    ...               '<rect width="5" height="5" fill="red"/></svg>')
    >>> len(d.shapes), d.shapes[0].paint.fill.to_hex()
    (1, '#ff0000')
    """
    data = text.encode("utf-8") if isinstance(text, str) else bytes(text)
    return _parse_bytes(data, source)


def _check_entities(data: bytes, source: str) -> None:
    """Allow internal general entities only, without nesting, with bounded expansion."""
    head = data[: data.find(b"<svg")] if b"<svg" in data else data
    if b"<!ENTITY" not in head and b"<!ENTITY" not in data:
        return
    total = 0
    for m in _ENTITY_DECL.finditer(data):
        parameter, name, value = m.group(1), m.group(2), m.group(3)
        if parameter:
            raise SVGError("parameter entities are not allowed", source)
        if not (value.startswith(b'"') or value.startswith(b"'")):
            raise SVGError(f"external entity {name.decode(errors='replace')!r} is not allowed", source)
        if b"&" in value[1:-1] or b"%" in value[1:-1]:
            raise SVGError(f"entity {name.decode(errors='replace')!r} refers to other entities", source)
        uses = data.count(b"&" + name + b";")
        total += uses * (len(value) - 2)
        if total > config.MAX_ENTITY_EXPANSION:
            raise SVGError(
                f"entity expansion would add more than {config.MAX_ENTITY_EXPANSION} characters", source
            )


def _parse_bytes(data: bytes, source: str) -> Drawing:
    if len(data) > config.MAX_SVG_BYTES:
        raise SVGError(f"document is larger than the limit of {config.MAX_SVG_BYTES} bytes", source)
    if not data.strip():
        raise SVGError("empty document", source)
    _check_entities(data, source)
    try:
        root = DET.fromstring(data, forbid_dtd=False, forbid_entities=False, forbid_external=True)
    except DefusedXmlException as e:
        raise SVGError(f"refused: {e}", source) from None
    except ET.ParseError as e:
        raise SVGError(f"malformed XML: {e}", source) from None
    except (ValueError, RecursionError) as e:
        raise SVGError(f"malformed XML: {e}", source) from None
    count = 0
    for _ in root.iter():
        count += 1
        if count > config.MAX_ELEMENTS:
            raise SVGError(f"more than {config.MAX_ELEMENTS} elements", source)
    if local_name(root.tag) != "svg":
        raise SVGError(f"root element is <{local_name(root.tag)}>, not <svg>", source)
    with np.errstate(over="ignore", invalid="ignore"):  # out-of-range values are refused by name, not warned of
        return _Reader(root, source).read()


# --- the walk ---------------------------------------------------------------------------


@dataclass
class _Ctx:
    transform: Affine
    style: dict[str, str]  # computed values
    viewport: tuple[float, float]
    groups: tuple[int, ...] = ()
    uses: frozenset[str] = frozenset()
    depth: int = 0
    in_marker: bool = False  # marker content draws no markers of its own


@dataclass
class _Reader:
    root: ET.Element
    source: str
    shapes: list[Shape] = field(default_factory=list)
    groups: list[Group] = field(default_factory=list)
    segments: int = 0
    expanded: int = 0

    def __post_init__(self) -> None:
        self.ids: dict[str, ET.Element] = {}
        for el in self.root.iter():
            i = el.get("id")
            if i is not None and i not in self.ids:
                self.ids[i] = el
        self.specified = specified_styles(self.root)
        self.parent = {c: p for p in self.root.iter() for c in p}
        self.root_fs = 16.0
        self._tree_style: dict[ET.Element, dict[str, str]] = {}

    def error(self, msg: str) -> SVGError:
        return SVGError(msg, self.source)

    def warn(self, msg: str) -> None:
        warnings.warn(f"{self.source}: {msg}" if self.source else msg, VecblendWarning, stacklevel=2)

    # -- style ---------------------------------------------------------------------------

    def computed(self, el: ET.Element, parent: dict[str, str]) -> dict[str, str]:
        spec = self.specified.get(el, {})
        out: dict[str, str] = {k: v for k, v in parent.items() if k in INHERITED}
        for name in PROPERTIES:
            if name not in INHERITED:
                out[name] = PROPERTIES[name]
        for name, value in spec.items():
            if value == "inherit":
                out[name] = parent.get(name, PROPERTIES[name])
            elif value in ("initial", "unset") and name not in INHERITED:
                out[name] = PROPERTIES[name]
            elif value == "initial":
                out[name] = PROPERTIES[name]
            elif value != "unset":
                out[name] = value
        # font-size in em / % is relative to the parent's
        fs = out.get("font-size", "16px")
        if fs != parent.get("font-size"):
            pfs = parse_length(parent.get("font-size", "16px"), default=16.0) or 16.0
            val = parse_length(fs, reference=pfs, font_size=pfs, default=pfs)
            out["font-size"] = f"{val}px"
        return out

    def tree_style(self, el: ET.Element) -> dict[str, str]:
        """Computed style of an element where it stands in the document (for elements that
        are not rendered by the walk but referenced, such as gradient stops)."""
        if el not in self._tree_style:
            parent = self.parent.get(el)
            base = self.tree_style(parent) if parent is not None else dict(PROPERTIES)
            self._tree_style[el] = self.computed(el, base)
        return self._tree_style[el]

    def font_size(self, style: dict[str, str]) -> float:
        return parse_length(style.get("font-size"), default=16.0) or 16.0

    def length(self, el: ET.Element, name: str, ctx: _Ctx, axis: str, default: float | None = 0.0) -> float | None:
        w, h = ctx.viewport
        ref = w if axis == "x" else h if axis == "y" else math.hypot(w, h) / math.sqrt(2)
        return parse_length(
            el.get(name), reference=ref, font_size=self.font_size(ctx.style), default=default, root_font_size=self.root_fs
        )

    # -- entry ---------------------------------------------------------------------------

    def expansion(self) -> int:
        """How many elements the document holds once every ``<use>`` is expanded (counted
        on the tree, before anything is drawn, up to just past ``config.MAX_EXPANDED``):
        clones of clones multiply, ten uses of ten uses nine deep make a billion."""
        limit = config.MAX_EXPANDED + 1
        memo: dict[ET.Element, int] = {}
        active: set[ET.Element] = set()

        def size(el: ET.Element, depth: int) -> int:
            known = memo.get(el)
            if known is not None:
                return known
            if el in active or depth > 2 * config.MAX_DEPTH:
                return 0  # a cycle (skipped when drawn), or too deep (refused when drawn)
            active.add(el)
            n = 1
            for child in el:
                n = min(limit, n + size(child, depth + 1))
            if local_name(el.tag) == "use":
                href = el.get("href") or el.get(XLINK_HREF) or ""
                target = self.ids.get(href[1:]) if href.startswith("#") else None
                if target is not None:
                    n = min(limit, n + size(target, depth + 1))
            active.discard(el)
            memo[el] = n
            return n

        return size(self.root, 0)

    def read(self) -> Drawing:
        root = self.root
        if self.expansion() > config.MAX_EXPANDED:
            raise self.error(f"more than {config.MAX_EXPANDED} elements once <use> is expanded "
                             "(clones of clones multiply)")
        style = self.computed(root, dict(PROPERTIES))
        vb = parse_view_box(root.get("viewBox"))
        fs = self.root_fs = self.font_size(style)
        width = parse_length(root.get("width"), reference=vb[2] if vb else 100.0, font_size=fs)
        height = parse_length(root.get("height"), reference=vb[3] if vb else 100.0, font_size=fs)
        if root.get("width") is None or width is None or width <= 0:
            width = vb[2] if vb else 100.0 if root.get("width") is None else None
        if root.get("height") is None or height is None or height <= 0:
            height = vb[3] if vb else 100.0 if root.get("height") is None else None
        par = root.get("preserveAspectRatio") or "xMidYMid meet"
        if width is None or height is None:
            # a zero size draws nothing, and a negative one is an error of the document
            # (SVG 1.1): browsers and resvg draw nothing; the drawing keeps the default size
            self.warn("the root <svg> has a zero or negative width or height: nothing is drawn")
            w, h = 100.0 if width is None else width, 100.0 if height is None else height
            return Drawing(shapes=(), width=w, height=h, view_box=vb or (0.0, 0.0, w, h), preserve_aspect_ratio=par)
        if vb is not None and (root.get("width") is None) != (root.get("height") is None):
            # one side given: the other keeps the viewBox's aspect ratio (SVG 2, CSS sizing)
            if root.get("height") is None:
                height = width * vb[3] / vb[2]
            else:
                width = height * vb[2] / vb[3]
        view_box = vb or (0.0, 0.0, width, height)
        ctx = _Ctx(IDENTITY, style, (view_box[2], view_box[3]))
        opacity = _unit_float(style.get("opacity"), 1.0)
        if opacity < 1.0:  # the root's own opacity: the whole picture as one layer
            ctx.groups = self.new_group((), opacity, None)
        if style.get("display") != "none" and opacity > 0.0:
            self.background(style.get("background-color", "transparent"), view_box, width, height, par, ctx.groups)
            self.children(root, ctx)
        return Drawing(
            shapes=tuple(self.shapes),
            width=width,
            height=height,
            view_box=view_box,
            preserve_aspect_ratio=par,
            groups=tuple(self.groups),
        )

    def background(self, value: str, view_box: tuple[float, float, float, float], width: float, height: float,
                   par: str, groups: tuple[int, ...]) -> None:
        """The root's CSS ``background-color``, as browsers paint it under the picture: a
        first shape filling the viewport (mapped into the viewBox's units)."""
        if value.strip().lower() in ("transparent", "initial", "inherit", "unset", ""):
            return
        colour = parse_color(value)
        if colour == CURRENT_COLOR:
            colour = parse_color(self.computed(self.root, dict(PROPERTIES)).get("color", "black"))
        if not isinstance(colour, Color):
            self.warn(f"background-color {value!r} is not a colour: ignored")
            return
        if colour.a <= 0.0:
            return
        back = invert(viewbox_transform(view_box, 0.0, 0.0, width, height, par))
        if back is None:
            return
        corners = apply_affine(back, np.array([(0.0, 0.0), (width, 0.0), (width, height), (0.0, height)]))
        self.shapes.append(Shape((Contour.polygon(corners),), Paint(fill=colour), IDENTITY, groups, None))

    def children(self, el: ET.Element, ctx: _Ctx) -> None:
        kids = [c for c in el if isinstance(c.tag, str)]
        if local_name(el.tag) == "switch":
            kids = [c for c in kids if self.switch_ok(c)][:1]
        for child in kids:
            self.element(child, ctx)

    def switch_ok(self, el: ET.Element) -> bool:
        if el.get("requiredExtensions") is not None or el.get("systemLanguage") not in (None, "en", "en-US"):
            return False
        return local_name(el.tag) in _SHAPES | _CONTAINERS | {"svg", "use", "text", "image"}

    def element(self, el: ET.Element, ctx: _Ctx, via_use: bool = False) -> None:
        name = local_name(el.tag)
        if ctx.depth >= config.MAX_DEPTH:
            raise self.error(f"elements nest deeper than {config.MAX_DEPTH} levels")
        self.expanded += 1
        if self.expanded > config.MAX_EXPANDED:
            raise self.error(f"more than {config.MAX_EXPANDED} elements once <use> is expanded "
                             "(clones of clones multiply)")
        if not el.tag.startswith("{http://www.w3.org/2000/svg}") and el.tag.startswith("{"):
            return  # foreign namespace
        if name not in _SHAPES and name not in _CONTAINERS and name not in ("svg", "use", "symbol"):
            return  # defs, gradients, style, text, unsupported: not rendered here
        if name == "symbol" and not via_use:
            return
        style = self.computed(el, ctx.style)
        if style.get("display") == "none":
            return
        local = self.element_transform(el, style, ctx)
        if local is None:
            return
        sub = _Ctx(compose(ctx.transform, local), style, ctx.viewport, ctx.groups, ctx.uses, ctx.depth + 1, ctx.in_marker)
        clip = self.clip_path(el, sub.transform)
        if clip is not None:
            if not clip:
                return  # an empty clip region hides the element
            sub.groups = self.new_group(sub.groups, 1.0, clip)
            clip = None
        if name in _SHAPES:
            self.shape(el, sub)
            return
        opacity = _unit_float(style.get("opacity"), 1.0)
        if name in ("svg", "symbol"):
            inner, clip = self.viewport(el, sub, ctx, style, name)
            if inner is None:
                return
            sub = inner
        elif name == "use":
            self.use(el, sub)
            return
        if opacity < 1.0 or clip is not None:
            sub.groups = self.new_group(sub.groups, opacity, clip)
        if opacity <= 0.0:
            return
        self.children(el, sub)

    def new_group(self, chain: tuple[int, ...], opacity: float, clip: tuple[Contour, ...] | None) -> tuple[int, ...]:
        """Open a compositing group inside ``chain``; the chain for its content."""
        self.groups.append(Group(opacity=opacity, clip=clip, parent=chain[-1] if chain else None))
        return chain + (len(self.groups) - 1,)

    def element_transform(self, el: ET.Element, style: dict[str, str], ctx: _Ctx) -> Affine | None:
        spec = self.specified.get(el, {})
        text = spec.get("transform")
        t = parse_transform(text)
        if t is None:
            t = IDENTITY  # an invalid transform is ignored
        origin = spec.get("transform-origin")
        if origin and t != IDENTITY:
            ox, oy = self.origin(origin, ctx)
            t = compose(compose((1.0, 0.0, 0.0, 1.0, ox, oy), t), (1.0, 0.0, 0.0, 1.0, -ox, -oy))
        a, b, c, d, _e, _f = t
        if abs(a * d - b * c) < 1e-300:
            return None  # a singular transform renders nothing
        return t

    def origin(self, text: str, ctx: _Ctx) -> tuple[float, float]:
        words = text.replace(",", " ").split()
        keys = {"left": ("x", 0), "right": ("x", 100), "top": ("y", 0), "bottom": ("y", 100), "center": (None, 50)}
        x = y = None
        rest: list[str] = []
        for w in words[:2]:
            if w in keys:
                axis, pct = keys[w]
                if axis == "x":
                    x = f"{pct}%"
                elif axis == "y":
                    y = f"{pct}%"
                else:
                    rest.append(f"{pct}%")
            else:
                rest.append(w)
        for w in rest:
            if x is None:
                x = w
            elif y is None:
                y = w
        fs = self.font_size(ctx.style)
        ox = parse_length(x or "50%", reference=ctx.viewport[0], font_size=fs, default=0.0) or 0.0
        oy = parse_length(y or "50%", reference=ctx.viewport[1], font_size=fs, default=0.0) or 0.0
        return ox, oy

    def viewport(
        self, el: ET.Element, sub: _Ctx, ctx: _Ctx, style: dict[str, str], name: str, size: tuple | None = None
    ) -> tuple[_Ctx | None, tuple | None]:
        x = self.length(el, "x", ctx, "x") or 0.0
        y = self.length(el, "y", ctx, "y") or 0.0
        if size is not None:
            w, h = size
        else:
            w = self.length(el, "width", ctx, "x", default=None)
            h = self.length(el, "height", ctx, "y", default=None)
            w = ctx.viewport[0] if w is None else w
            h = ctx.viewport[1] if h is None else h
        if name == "symbol":
            x = y = 0.0
        if w <= 0 or h <= 0:
            return None, None
        vb = parse_view_box(el.get("viewBox"))
        if vb is not None:
            inner = viewbox_transform(vb, x, y, w, h, el.get("preserveAspectRatio"))
            vp = (vb[2], vb[3])
        else:
            inner = (1.0, 0.0, 0.0, 1.0, x, y)
            vp = (w, h)
        clip = None
        # the UA sheet gives inner svg and symbol overflow:hidden
        if self.specified.get(el, {}).get("overflow", "hidden") not in ("visible", "auto"):
            rect = np.array([(x, y), (x + w, y), (x + w, y + h), (x, y + h)])
            clip = (Contour.polygon(apply_affine(sub.transform, rect)),)
        sub = _Ctx(compose(sub.transform, inner), sub.style, vp, sub.groups, sub.uses, sub.depth, sub.in_marker)
        return sub, clip

    def clip_path(self, el: ET.Element, transform: Affine) -> tuple[Contour, ...] | None:
        """The contours of the ``clip-path`` an element refers to (user-space units only),
        ``None`` when it has none or it cannot be used."""
        text = (el.get("clip-path") or "").strip()
        if not text.startswith("url(#"):
            return None
        target = self.ids.get(text[5 : text.find(")")].strip("'\""))
        if target is None or local_name(target.tag) != "clipPath":
            return None
        if target.get("clipPathUnits") == "objectBoundingBox":
            return None
        base = parse_transform(target.get("transform")) or IDENTITY
        ctx = _Ctx(compose(transform, base), self.computed(target, dict(PROPERTIES)), self.root_viewport())
        out: list[Contour] = []
        for child in target:
            if local_name(child.tag) not in _SHAPES:
                continue
            t = parse_transform(child.get("transform")) or IDENTITY
            sub = _Ctx(compose(ctx.transform, t), ctx.style, ctx.viewport)
            for seg, _closed in self.geometry(child, sub):
                out.append(Contour(apply_affine(sub.transform, seg), True))
        return tuple(out)

    def use(self, el: ET.Element, ctx: _Ctx) -> None:
        href = el.get("href") or el.get(XLINK_HREF)
        if not href or not href.startswith("#"):
            return  # external references are never followed
        ref = href[1:]
        target = self.ids.get(ref)
        if target is None:
            return
        # a cycle is a reference back into its own chain of references (a use of a use is
        # fine), or a use of one of its own ancestors; browsers and resvg skip the element
        cyclic = ref in ctx.uses
        p: ET.Element | None = el
        while p is not None and not cyclic:
            cyclic = p is target
            p = self.parent.get(p)
        if cyclic:
            self.warn(f"<use> of #{ref} refers back to itself (cyclic use): skipped")
            return
        x = self.length(el, "x", ctx, "x") or 0.0
        y = self.length(el, "y", ctx, "y") or 0.0
        opacity = _unit_float(ctx.style.get("opacity"), 1.0)
        uses = ctx.uses | {ref}
        sub = _Ctx(compose(ctx.transform, (1.0, 0.0, 0.0, 1.0, x, y)), ctx.style, ctx.viewport, ctx.groups, uses,
                   ctx.depth + 1, ctx.in_marker)
        if opacity < 1.0:
            if opacity <= 0:
                return
            sub.groups = self.new_group(sub.groups, opacity, None)
        # the used element's opacity must not be applied twice: use's own style is the parent
        sub.style = {**ctx.style, "opacity": "1"}
        tname = local_name(target.tag)
        if tname in ("symbol", "svg"):
            w = self.length(el, "width", ctx, "x", default=None)
            h = self.length(el, "height", ctx, "y", default=None)
            if tname == "svg":
                w = w if w is not None else self.length(target, "width", ctx, "x", default=None)
                h = h if h is not None else self.length(target, "height", ctx, "y", default=None)
            else:
                w = w if w is not None else self.length(target, "width", ctx, "x", default=None)
                h = h if h is not None else self.length(target, "height", ctx, "y", default=None)
            size = (ctx.viewport[0] if w is None else w, ctx.viewport[1] if h is None else h)
            style = self.computed(target, sub.style)
            if style.get("display") == "none":
                return
            # SVG 1.1 has no transform on symbol; browsers and resvg ignore it
            local = self.element_transform(target, style, sub) if tname == "svg" else IDENTITY
            if local is None:
                return
            inner = _Ctx(compose(sub.transform, local), style, sub.viewport, sub.groups, sub.uses, sub.depth + 1,
                         sub.in_marker)
            placed, clip = self.viewport(target, inner, sub, style, tname, size=size)
            if placed is None:
                return
            inner = placed
            t_opacity = _unit_float(style.get("opacity"), 1.0)
            if t_opacity < 1.0 or clip is not None:
                inner.groups = self.new_group(inner.groups, t_opacity, clip)
            self.children(target, inner)
            return
        self.element(target, sub, via_use=True)

    # -- shapes ----------------------------------------------------------------------------

    def shape(self, el: ET.Element, ctx: _Ctx) -> None:
        style = ctx.style
        if style.get("visibility") in ("hidden", "collapse"):
            return
        try:
            subpaths = self.geometry(el, ctx)
        except ValueError:  # a contour of numbers so large that its cubics overflow
            raise self.error(f"<{local_name(el.tag)}> has coordinates too large to represent") from None
        subpaths = [sp for sp in subpaths if len(sp[0])]  # a rect or arc so small it has no segment left
        if not subpaths:
            return
        contours = []
        for seg, closed in subpaths:
            self.segments += len(seg)
            if self.segments > config.MAX_SEGMENTS:
                raise self.error(f"more than {config.MAX_SEGMENTS} path segments")
            with np.errstate(over="ignore", invalid="ignore"):
                pts = apply_affine(ctx.transform, seg)
                if not (np.abs(pts) <= config.MAX_COORDINATE).all():  # (NaN fails too)
                    raise self.error(f"<{local_name(el.tag)}> has coordinates too large to represent "
                                     f"(beyond {config.MAX_COORDINATE:g})")
            contours.append(Contour(pts, closed))
        paint = self.paint(el, ctx, subpaths)
        if paint is not None and paint.visible:
            self.shapes.append(Shape(tuple(contours), paint, ctx.transform, ctx.groups, el.get("id")))
        if local_name(el.tag) in _MARKABLE and not ctx.in_marker:
            self.markers(el, ctx, subpaths)

    # -- markers (SVG 1.1 11.6, SVG 2 13.7) ------------------------------------------------

    def markers(self, el: ET.Element, ctx: _Ctx, subpaths: list[tuple[np.ndarray, bool]]) -> None:
        """Draw the element's marker-start, -mid and -end at its vertices, after it."""
        style = ctx.style
        refs = {k: _marker_ref(style.get(f"marker-{k}", "none")) for k in ("start", "mid", "end")}
        if not any(refs.values()):
            return
        places = _vertices(subpaths)
        if not places:
            return
        width = parse_length(style.get("stroke-width"), reference=math.hypot(*ctx.viewport) / math.sqrt(2),
                             font_size=self.font_size(style), default=1.0)
        width = 1.0 if width is None or width < 0 else width
        for k, (x, y, angle) in enumerate(places):
            which = "start" if k == 0 else "end" if k == len(places) - 1 else "mid"
            ref = refs[which]
            target = self.ids.get(ref) if ref else None
            if target is None or local_name(target.tag) != "marker":
                continue
            self.marker(target, ctx, (x, y), angle, width, which == "start")

    def marker(self, m: ET.Element, ctx: _Ctx, at: tuple[float, float], angle: float, stroke_width: float,
               start: bool) -> None:
        style = dict(PROPERTIES)
        chain = []
        p: ET.Element | None = m
        while p is not None:
            chain.append(p)
            p = self.parent.get(p)
        for anc in reversed(chain):  # marker content inherits from the marker's own ancestors
            style = self.computed(anc, style)
        outer = _Ctx(ctx.transform, style, ctx.viewport, ctx.groups, ctx.uses, ctx.depth + 1, in_marker=True)
        mw = self.length(m, "markerWidth", outer, "x", default=3.0)
        mh = self.length(m, "markerHeight", outer, "y", default=3.0)
        if mw is None or mh is None or mw <= 0 or mh <= 0:
            return
        orient = (m.get("orient") or "0").strip()
        if orient == "auto":
            turn = angle
        elif orient == "auto-start-reverse":
            turn = angle + (math.pi if start else 0.0)
        else:
            try:
                turn = math.radians(float(orient.removesuffix("deg")))
            except ValueError:
                turn = 0.0
        scale = 1.0 if m.get("markerUnits") == "userSpaceOnUse" else stroke_width
        vb = parse_view_box(m.get("viewBox"))
        inner = viewbox_transform(vb, 0, 0, mw, mh, m.get("preserveAspectRatio")) if vb is not None else IDENTITY
        rx = self.length(m, "refX", outer, "x") or 0.0
        ry = self.length(m, "refY", outer, "y") or 0.0
        ref = apply_affine(inner, np.array([rx, ry]))
        c, s = math.cos(turn), math.sin(turn)
        place = compose(ctx.transform, (c * scale, s * scale, -s * scale, c * scale, at[0], at[1]))
        place = compose(place, (1.0, 0.0, 0.0, 1.0, -float(ref[0]), -float(ref[1])))
        groups = ctx.groups
        if self.specified.get(m, {}).get("overflow", "hidden") not in ("visible", "auto"):
            rect = np.array([(0.0, 0.0), (mw, 0.0), (mw, mh), (0.0, mh)])
            groups = self.new_group(groups, 1.0, (Contour.polygon(apply_affine(place, rect)),))
        content = _Ctx(compose(place, inner), style, (vb[2], vb[3]) if vb is not None else (mw, mh), groups,
                       ctx.uses, ctx.depth + 1, in_marker=True)
        self.children(m, content)

    def geometry(self, el: ET.Element, ctx: _Ctx) -> list[tuple[np.ndarray, bool]]:
        name = local_name(el.tag)
        L = lambda attr, axis, default=0.0: self.length(el, attr, ctx, axis, default)  # noqa: E731
        if name == "path":
            d = el.get("d")
            if not d:
                return []
            parsed = parse_path_data(d)
            if parsed.error is not None:
                where = f' (id "{el.get("id")}")' if el.get("id") else ""
                self.warn(f"<path>{where}: {parsed.error}; drawn up to there, as browsers do")
            return parsed.subpaths
        if name == "rect":
            x, y, w, h = L("x", "x"), L("y", "y"), L("width", "x"), L("height", "y")
            if not w or not h or w <= 0 or h <= 0:
                return []
            rx = L("rx", "x", None)
            ry = L("ry", "y", None)
            rx = None if rx is not None and rx < 0 else rx
            ry = None if ry is not None and ry < 0 else ry
            if rx is None and ry is None:
                rx = ry = 0.0
            elif rx is None:
                rx = ry
            elif ry is None:
                ry = rx
            rx, ry = min(rx, w / 2), min(ry, h / 2)  # type: ignore[type-var]
            return [_rect(x, y, w, h, rx, ry)]  # type: ignore[arg-type]
        if name in ("circle", "ellipse"):
            cx, cy = L("cx", "x"), L("cy", "y")
            if name == "circle":
                rx = ry = L("r", "xy")
            else:
                rx, ry = L("rx", "x", None), L("ry", "y", None)
                if rx is None or rx < 0:
                    rx = ry
                if ry is None or ry < 0:
                    ry = rx
            if not rx or not ry or rx <= 0 or ry <= 0:
                return []
            return [_ellipse(cx, cy, rx, ry)]  # type: ignore[arg-type]
        if name == "line":
            x1, y1, x2, y2 = L("x1", "x"), L("y1", "y"), L("x2", "x"), L("y2", "y")
            p = np.array([[x1, y1], [x2, y2]], dtype=np.float64)
            return [(Contour.polygon(p, closed=False).segments.copy(), False)]
        if name in ("polyline", "polygon"):
            nums = parse_number_list(el.get("points"))
            if len(nums) < 4:
                return []
            p = np.array(nums[: len(nums) // 2 * 2], dtype=np.float64).reshape(-1, 2)
            closed = name == "polygon"
            return [(Contour.polygon(p, closed=closed).segments.copy(), closed)]
        return []

    # -- paint -----------------------------------------------------------------------------

    def paint(self, el: ET.Element, ctx: _Ctx, subpaths: list) -> Paint | None:
        s = ctx.style
        color = parse_color(s.get("color", "black"))
        current = color if isinstance(color, Color) else Color(0, 0, 0)
        fill, fill_fb = self.paint_source(s.get("fill", "black"), current, Color(0, 0, 0))
        stroke, stroke_fb = self.paint_source(s.get("stroke", "none"), current, None)
        fs = self.font_size(s)
        diag = math.hypot(*ctx.viewport) / math.sqrt(2)
        width = parse_length(s.get("stroke-width"), reference=diag, font_size=fs, default=1.0)
        if width is None or width < 0:
            width = 1.0
        dashes: tuple[float, ...] = ()
        dash_text = s.get("stroke-dasharray", "none")
        if dash_text and dash_text != "none":
            parts = [p for p in re.split(r"[\s,]+", dash_text.strip()) if p]
            read = [parse_length(p, reference=diag, font_size=fs, default=None) for p in parts]
            vals = [v for v in read if v is not None and v >= 0]
            if len(vals) == len(read) and sum(vals) > 0:
                if len(vals) % 2:
                    vals = vals * 2
                dashes = tuple(vals)
        if isinstance(fill, (LinearGradient, RadialGradient)) or isinstance(stroke, (LinearGradient, RadialGradient)):
            # objectBoundingBox gradients need a non-degenerate box in local coordinates
            pts = np.concatenate([seg.reshape(-1, 2) for seg, _ in subpaths])
            lo, hi = pts.min(0), pts.max(0)
            degenerate = hi[0] - lo[0] <= 0 or hi[1] - lo[1] <= 0
            if degenerate:
                if isinstance(fill, (LinearGradient, RadialGradient)) and fill.units == "objectBoundingBox":
                    fill = fill_fb
                if isinstance(stroke, (LinearGradient, RadialGradient)) and stroke.units == "objectBoundingBox":
                    stroke = stroke_fb
        join = s.get("stroke-linejoin", "miter")
        cap = s.get("stroke-linecap", "butt")
        miter = _float(s.get("stroke-miterlimit"), 4.0)
        fill_opacity = _unit_float(s.get("fill-opacity"), 1.0)
        stroke_opacity = _unit_float(s.get("stroke-opacity"), 1.0)
        # a colour's own alpha is held in the opacity, so colours are always opaque
        if isinstance(fill, Color) and fill.a < 1:
            fill, fill_opacity = fill.with_alpha(1.0), fill_opacity * fill.a
        if isinstance(stroke, Color) and stroke.a < 1:
            stroke, stroke_opacity = stroke.with_alpha(1.0), stroke_opacity * stroke.a
        return Paint(
            fill=fill,
            fill_opacity=fill_opacity,
            fill_rule="evenodd" if s.get("fill-rule") == "evenodd" else "nonzero",
            stroke=stroke,
            stroke_opacity=stroke_opacity,
            stroke_width=width,
            stroke_linejoin=join if join in ("miter", "round", "bevel", "miter-clip", "arcs") else "miter",  # type: ignore[arg-type]
            stroke_linecap=cap if cap in ("butt", "round", "square") else "butt",  # type: ignore[arg-type]
            stroke_miterlimit=miter if miter >= 1 else 4.0,
            stroke_dasharray=dashes,
            stroke_dashoffset=parse_length(s.get("stroke-dashoffset"), reference=diag, font_size=fs, default=0.0) or 0.0,
            opacity=_unit_float(s.get("opacity"), 1.0),
        )

    def paint_source(self, text: str, current: Color, invalid: Color | None) -> tuple:
        """``(source, fallback)``: what paints, and the fallback colour of a ``url()``
        (used where the gradient cannot apply, e.g. a bounding box of zero width)."""
        text = text.strip()
        if text == "none":
            return None, None
        if text.startswith("url("):
            end = text.find(")")
            if end < 0:  # unclosed at the end of the value: CSS ends the url() there
                end = len(text)
            ref = text[4:end].strip().strip("'\"")
            fallback = self.paint_source(text[end + 1 :], current, None)[0] if text[end + 1 :].strip() else None
            server = self.gradient(ref[1:]) if ref.startswith("#") else None
            if server is not False and server is not None:
                return server, fallback
            return fallback, None  # a missing or stop-less server: the fallback, or nothing
        c = parse_color(text)
        if c == CURRENT_COLOR:
            return current, None
        if c is None:
            return invalid, None
        return c, None

    def gradient(self, ref: str):
        """The gradient ``ref`` names, a :class:`Color` for one stop, ``False`` for none."""
        el = self.ids.get(ref)
        if el is None or local_name(el.tag) not in ("linearGradient", "radialGradient"):
            return None
        kind = local_name(el.tag)
        chain = [el]
        seen = {id(el)}
        while True:
            href = chain[-1].get("href") or chain[-1].get(XLINK_HREF)
            nxt = self.ids.get(href[1:]) if href and href.startswith("#") else None
            if nxt is None or id(nxt) in seen or local_name(nxt.tag) not in ("linearGradient", "radialGradient"):
                break
            seen.add(id(nxt))
            chain.append(nxt)

        def attr(name: str, same_kind: bool = False) -> str | None:
            for g in chain:
                if same_kind and local_name(g.tag) != kind:
                    continue
                v = g.get(name)
                if v is not None:
                    return v
            return None

        stops_el = next((g for g in chain if any(local_name(c.tag) == "stop" for c in g)), None)
        stops: list[GradientStop] = []
        if stops_el is not None:
            last = 0.0
            for st in stops_el:
                if local_name(st.tag) != "stop":
                    continue
                style = self.tree_style(st)
                off_text = st.get("offset", "0").strip()
                try:
                    off = float(off_text[:-1]) / 100 if off_text.endswith("%") else float(off_text)
                except ValueError:
                    off = 0.0
                off = min(1.0, max(0.0, off)) if math.isfinite(off) else 0.0
                off = max(off, last)
                last = off
                c = parse_color(style.get("stop-color", "black"))
                if c == CURRENT_COLOR:
                    cc = parse_color(style.get("color", "black"))
                    c = cc if isinstance(cc, Color) else Color(0, 0, 0)
                if not isinstance(c, Color):
                    c = Color(0, 0, 0)
                a = c.a * _unit_float(style.get("stop-opacity"), 1.0)
                stops.append(GradientStop(off, c.with_alpha(a)))
        if not stops:
            return False
        if len(stops) == 1:
            return stops[0].color
        units = "userSpaceOnUse" if attr("gradientUnits") == "userSpaceOnUse" else "objectBoundingBox"
        t = parse_transform(attr("gradientTransform")) or IDENTITY
        if invert(t) is None:  # a singular gradientTransform is ignored, as resvg and browsers do
            t = IDENTITY
        origin = attr("transform-origin")
        if origin and t != IDENTITY:
            nums = parse_number_list(origin)
            if len(nums) == 2:
                ox, oy = nums
                t = compose(compose((1.0, 0.0, 0.0, 1.0, ox, oy), t), (1.0, 0.0, 0.0, 1.0, -ox, -oy))
        spread = attr("spreadMethod")
        spread = spread if spread in ("pad", "reflect", "repeat") else "pad"
        vw, vh = self.root_viewport()
        diag = math.hypot(vw, vh) / math.sqrt(2)

        def coord(name: str, default: str, ref: float, unset: float | None = None) -> float:
            """The attribute, or ``default`` where it is missing or invalid; with ``unset``
            (the focus: its centre), a missing or invalid value is that instead."""
            v = attr(name, same_kind=True)
            if units == "objectBoundingBox":
                v = v if v is not None else default
                v = v.strip()
                try:
                    return float(v[:-1]) / 100 if v.endswith("%") else float(v)
                except ValueError:
                    return unset if unset is not None else float(default.rstrip("%")) / 100
            r = parse_length(v if v is not None else default, reference=ref, default=None)
            if r is None and unset is not None:
                return unset
            return r if r is not None else parse_length(default, reference=ref) or 0.0

        if kind == "linearGradient":
            return LinearGradient(
                coord("x1", "0%", vw),
                coord("y1", "0%", vh),
                coord("x2", "100%", vw),
                coord("y2", "0%", vh),
                tuple(stops),
                units,  # type: ignore[arg-type]
                t,
                spread,  # type: ignore[arg-type]
            )
        cx, cy = coord("cx", "50%", vw), coord("cy", "50%", vh)
        r = coord("r", "50%", diag)
        fx = coord("fx", "", vw, unset=cx)
        fy = coord("fy", "", vh, unset=cy)
        fr = coord("fr", "0%", diag) if attr("fr", True) is not None else 0.0
        if r <= 0:
            return stops[-1].color
        return RadialGradient(cx, cy, r, fx, fy, tuple(stops), max(0.0, fr), units, t, spread)  # type: ignore[arg-type]

    def root_viewport(self) -> tuple[float, float]:
        vb = parse_view_box(self.root.get("viewBox"))
        if vb:
            return vb[2], vb[3]
        return (parse_length(self.root.get("width"), default=100.0) or 100.0, parse_length(self.root.get("height"), default=100.0) or 100.0)


def _float(text: str | None, default: float) -> float:
    try:
        v = float(text) if text is not None else default
    except ValueError:
        return default
    return v if math.isfinite(v) else default


def _unit_float(text: str | None, default: float) -> float:
    """An opacity: a number or percentage, clamped to [0, 1]."""
    if text is None:
        return default
    t = text.strip()
    try:
        v = float(t[:-1]) / 100 if t.endswith("%") else float(t)
    except ValueError:
        return default
    if not math.isfinite(v):
        return default
    return min(1.0, max(0.0, v))


_KAPPA = 4.0 / 3.0 * math.tan(math.pi / 8)  # handle length of a quarter-circle cubic


def _ellipse(cx: float, cy: float, rx: float, ry: float) -> tuple[np.ndarray, bool]:
    """Four quarter-turn cubics, starting at (cx + rx, cy) and turning towards +y as SVG
    does; the quadrant points are exact."""
    kx, ky = _KAPPA * rx, _KAPPA * ry
    e, s, w, n = (cx + rx, cy), (cx, cy + ry), (cx - rx, cy), (cx, cy - ry)
    segs = [
        [e, (e[0], e[1] + ky), (s[0] + kx, s[1]), s],
        [s, (s[0] - kx, s[1]), (w[0], w[1] + ky), w],
        [w, (w[0], w[1] - ky), (n[0] - kx, n[1]), n],
        [n, (n[0] + kx, n[1]), (e[0], e[1] - ky), e],
    ]
    return np.array(segs, dtype=np.float64), True


def _rect(x: float, y: float, w: float, h: float, rx: float, ry: float) -> tuple[np.ndarray, bool]:
    if rx <= 0 or ry <= 0:
        p = np.array([(x, y), (x + w, y), (x + w, y + h), (x, y + h)], dtype=np.float64)
        return Contour.polygon(p).segments.copy(), True
    # SVG 2 §10.2: start at (x + rx, y), clockwise, arcs at the corners
    pts = [
        ("L", x + w - rx, y),
        ("A", x + w, y + ry),
        ("L", x + w, y + h - ry),
        ("A", x + w - rx, y + h),
        ("L", x + rx, y + h),
        ("A", x, y + h - ry),
        ("L", x, y + ry),
        ("A", x + rx, y),
    ]
    segs: list[list[float]] = []
    px, py = x + rx, y
    for kind, qx, qy in pts:
        if kind == "L":
            if (qx, qy) != (px, py):
                dx, dy = qx - px, qy - py
                segs.append([px, py, px + dx / 3, py + dy / 3, px + 2 * dx / 3, py + 2 * dy / 3, qx, qy])
        else:
            segs.extend(arc_to_cubics(px, py, rx, ry, 0, False, True, qx, qy))
        px, py = qx, qy
    return np.array(segs, dtype=np.float64).reshape(-1, 4, 2), True
