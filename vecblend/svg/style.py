"""The CSS cascade for SVG: presentation attributes, ``<style>`` sheets and ``style``.

Precedence follows SVG 2 §6.4 and CSS Cascade 4: presentation attributes count as author
rules of specificity zero placed before every sheet; then ``<style>`` rules by specificity and
order; then the ``style`` attribute; ``!important`` declarations win over all of those, in
the same order. Stylesheets are parsed by tinycss2 and selectors matched by cssselect2
(type, class, id, attribute, combinators, structural pseudo-classes). ``@import`` is
ignored: a document never makes vecblend read another file or the network.

The result is the *specified* value of each property on each element; inheritance is
applied while the tree is walked (:mod:`vecblend.svg.read`), because ``use`` makes an
element inherit from where it is used, not where it is written.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import cssselect2
import tinycss2

__all__ = ["PROPERTIES", "INHERITED", "specified_styles", "local_name"]

SVG_NS = "{http://www.w3.org/2000/svg}"

#: property -> initial value
PROPERTIES: dict[str, str] = {
    "fill": "black",
    "fill-opacity": "1",
    "fill-rule": "nonzero",
    "stroke": "none",
    "stroke-width": "1",
    "stroke-linecap": "butt",
    "stroke-linejoin": "miter",
    "stroke-miterlimit": "4",
    "stroke-dasharray": "none",
    "stroke-dashoffset": "0",
    "stroke-opacity": "1",
    "color": "black",
    "visibility": "visible",
    "font-size": "16px",
    "opacity": "1",
    "display": "inline",
    "stop-color": "black",
    "stop-opacity": "1",
    "overflow": "visible",
    "transform": "",
    "transform-origin": "0 0",
    "transform-box": "view-box",
    "marker-start": "none",
    "marker-mid": "none",
    "marker-end": "none",
    "marker": "",  # the shorthand: sets the three above
    "background-color": "transparent",  # CSS only (no presentation attribute): the root's is painted
}
#: properties CSS sets but no presentation attribute does
CSS_ONLY = frozenset({"background-color"})
INHERITED = frozenset(
    {
        "fill",
        "fill-opacity",
        "fill-rule",
        "stroke",
        "stroke-width",
        "stroke-linecap",
        "stroke-linejoin",
        "stroke-miterlimit",
        "stroke-dasharray",
        "stroke-dashoffset",
        "stroke-opacity",
        "color",
        "visibility",
        "font-size",
        "marker-start",
        "marker-mid",
        "marker-end",
    }
)
# Properties that exist only as CSS (no presentation attribute of that name on the element)
# are still accepted as attributes here; transform is an attribute that CSS may override.


def local_name(tag: object) -> str:
    if not isinstance(tag, str):
        return ""  # comments, processing instructions
    return tag.rsplit("}", 1)[-1] if tag.startswith("{") else tag


def _declarations(tokens: list) -> list[tuple[str, str, bool]]:
    out = []
    if tokens and not isinstance(tokens, str) and getattr(tokens[0], "type", "") == "declaration":
        decls = tokens
    else:
        decls = tinycss2.parse_declaration_list(tokens, skip_comments=True, skip_whitespace=True)
    for decl in decls:
        if decl.type != "declaration":
            continue
        name = decl.lower_name
        if name in PROPERTIES:
            value = tinycss2.serialize(decl.value).strip()
            out.append((name, value, bool(decl.important)))
    return out


def parse_style_attribute(text: str) -> list[tuple[str, str, bool]]:
    return _declarations(tinycss2.parse_declaration_list(text))


def _sheet_text(el: ET.Element) -> str | None:
    kind = (el.get("type") or "text/css").strip().lower()
    if kind not in ("text/css", ""):
        return None
    return "".join(el.itertext())


def specified_styles(root: ET.Element) -> dict[ET.Element, dict[str, str]]:
    """Specified property values per element that has any (others inherit everything)."""
    matcher = cssselect2.Matcher()
    order = 0
    for el in root.iter():
        if local_name(el.tag) != "style":
            continue
        text = _sheet_text(el)
        if not text:
            continue
        for rule in tinycss2.parse_stylesheet(text, skip_comments=True, skip_whitespace=True):
            if rule.type != "qualified-rule":
                continue  # @import, @media, @font-face: not followed
            decls = _declarations(rule.content)
            if not decls:
                continue
            try:
                selectors = cssselect2.compile_selector_list(rule.prelude)
            except cssselect2.SelectorError:
                continue  # an invalid selector drops its rule, as in CSS
            for sel in selectors:
                matcher.add_selector(sel, (order, decls))
            order += 1

    result: dict[ET.Element, dict[str, str]] = {}
    matches_for = {}
    if order:
        for w in cssselect2.ElementWrapper.from_xml_root(root).iter_subtree():
            m = matcher.match(w)
            if m:
                matches_for[w.etree_element] = m
    for el in root.iter():
        if not isinstance(el.tag, str):
            continue
        # (important, level, specificity, order) -> later wins
        ranked: list[tuple[tuple, str, str]] = []
        for attr, value in el.attrib.items():
            name = local_name(attr)
            if name in PROPERTIES and attr == name and name not in CSS_ONLY:
                ranked.append(((0, 0, (0, 0, 0), 0), name, value.strip()))
        for spec, _order, _pseudo, (rule_order, decls) in matches_for.get(el, ()):
            for name, value, imp in decls:
                ranked.append(((int(imp), 1, spec, rule_order), name, value))
        style = el.get("style")
        if style:
            for name, value, imp in parse_style_attribute(style):
                ranked.append(((int(imp), 2, (0, 0, 0), 0), name, value))
        if not ranked:
            continue
        ranked.sort(key=lambda r: r[0])  # stable: source order breaks ties
        values: dict[str, str] = {}
        for _k, name, value in ranked:
            if name == "marker":  # the shorthand, in its place in the cascade
                values.update({"marker-start": value, "marker-mid": value, "marker-end": value})
            else:
                values[name] = value
        result[el] = values
    return result
