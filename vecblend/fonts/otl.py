"""The second master's layout tables in the first master's structure, so that varLib can
merge them into a variable font.

varLib merges the masters' GDEF, GSUB and GPOS only where they have the same structure:
the same lookups in the same order, the same flags, compatible subtables. Masters made as
separate fonts rarely do (DejaVu Sans and Sans Bold order their lookups differently, and
Sans has a mark-to-ligature lookup Bold lacks). So, after both are cut to the same glyphs
in the same order:

- **GDEF and GSUB**: the first master's, in both. Glyph classes and substitutions do not
  vary along an axis.
- **GPOS**: the first master's lookups, subtables, coverage and classes, carrying the
  second master's values wherever it has them — kerning pairs and class pairs, mark,
  mark-to-mark and mark-to-ligature anchors, single and cursive positioning — found by
  asking the second master's lookups of the same type and feature what they do for the
  same glyphs. Where it has nothing, the first master's value stays (no variation there).
  varLib then varies the values between the masters.

:func:`align_layout` returns notes saying what was done (for the build report).
"""

from __future__ import annotations

import copy
from collections import Counter
from typing import Any, Iterable

__all__ = ["align_layout"]

# ValueRecord fields, by ValueFormat bit (device tables, 0x10-0x80, are not carried)
_VALUE_FIELDS = (("XPlacement", 0x1), ("YPlacement", 0x2), ("XAdvance", 0x4), ("YAdvance", 0x8))
# glyph pairs tried per class pair of a class-kerning subtable
_REPRESENTATIVES = 3


def align_layout(default: Any, other: Any) -> list[str]:
    """Give ``other`` (a master with the same glyphs, in the same order, as ``default``)
    ``default``'s GDEF and GSUB and a GPOS of ``default``'s structure with ``other``'s
    values. Returns notes on what was done."""
    notes = []
    for tag in ("GDEF", "GSUB"):
        if tag in default:
            if tag in other and _compiled(default, tag) != _compiled(other, tag):
                notes.append(f"{tag}: the first master's in both (the second's differs; a variable font has one)")
            other[tag] = copy.deepcopy(default[tag])
        elif tag in other:
            del other[tag]
            notes.append(f"{tag}: left out (only the second master has one)")
    if "GPOS" not in default:
        if "GPOS" in other:
            del other["GPOS"]
            notes.append("GPOS: left out (only the second master has one)")
    else:
        counts: Counter[str] = Counter()
        theirs = other["GPOS"].table if "GPOS" in other else None
        other["GPOS"] = copy.deepcopy(default["GPOS"])
        if theirs is not None:
            _carry_gpos(other["GPOS"].table, theirs, default["GPOS"].table, default.getReverseGlyphMap(), counts)
        carried, kept = counts["carried"], counts["kept"]
        notes.append(f"GPOS: the first master's structure; {carried} values from the second master, "
                     f"{kept} the first master's where the second has none (marks it does not place), "
                     f"{counts['exceptions']} kerning pairs added to both as exceptions to the classes"
                     + ("" if theirs is not None else " (the second master has no GPOS)"))
    if "kern" in default:
        notes.append("kern (legacy table): the first master's, not varied (GPOS kerning is)")
    if not any(t in f for f in (default, other) for t in ("GDEF", "GSUB", "GPOS", "kern")):
        notes.append("no layout tables in either master")
    return notes


def _compiled(font: Any, tag: str) -> bytes:
    return bytes(font[tag].compile(font))


# -- lookups ---------------------------------------------------------------------------------

def _kind(lookup: Any) -> int:
    if lookup.LookupType == 9 and lookup.SubTable:
        return int(lookup.SubTable[0].ExtensionLookupType)
    return int(lookup.LookupType)


def _subtables(lookup: Any) -> list[Any]:
    return [st.ExtSubTable if lookup.LookupType == 9 else st for st in lookup.SubTable]


def _features(table: Any) -> list[set[str]]:
    tags: list[set[str]] = [set() for _ in table.LookupList.Lookup] if table.LookupList else []
    if table.FeatureList:
        for rec in table.FeatureList.FeatureRecord:
            for i in rec.Feature.LookupListIndex:
                if i < len(tags):
                    tags[i].add(rec.FeatureTag)
    return tags


def _carry_gpos(mine: Any, theirs: Any, original: Any, glyph_map: dict[str, int], counts: Counter[str]) -> None:
    """Fill ``mine`` (a copy of ``original``, the first master's GPOS) with ``theirs``'
    values. Kerning exceptions go into both ``mine`` and ``original``."""
    if not mine.LookupList or not theirs.LookupList:
        return
    fa, fb = _features(mine), _features(theirs)
    la, lb = mine.LookupList.Lookup, theirs.LookupList.Lookup
    for i, lookup in enumerate(la):
        kind = _kind(lookup)
        cands = [j for j, other in enumerate(lb) if _kind(other) == kind and (fb[j] & fa[i] or not fa[i])]
        if kind == 2:
            # kerning lookups add up: pair them one to one, in order, when both have as many
            mine_same = [k for k, lk in enumerate(la) if _kind(lk) == 2 and fa[k] == fa[i]]
            theirs_same = [j for j in cands if fb[j] == fa[i]]
            if len(mine_same) == len(theirs_same):
                cands = [theirs_same[mine_same.index(i)]]
        source = [st for j in cands for st in _subtables(lb[j])]
        if kind == 2:
            _carry_pairs(lookup, original.LookupList.Lookup[i], source, glyph_map, counts)
            continue
        for st in _subtables(lookup):
            fill = _FILL.get((kind, getattr(st, "Format", 0)))
            if fill is not None:
                fill(st, source, counts)


def _value_like(template: Any, source: Any, fmt: int) -> Any:
    if template is None:
        return None
    out = copy.copy(template)
    for name, bit in _VALUE_FIELDS:
        if fmt & bit:
            setattr(out, name, int(getattr(source, name, 0) or 0) if source is not None else 0)
    return out


def _anchor_like(template: Any, source: Any) -> Any:
    if template is None or source is None:
        return template
    out = copy.copy(template)
    out.XCoordinate, out.YCoordinate = source.XCoordinate, source.YCoordinate
    return out


def _class_members(classdef: Any, glyphs: Iterable[str] | None = None) -> dict[int, list[str]]:
    defs = classdef.classDefs if classdef is not None else {}
    out: dict[int, list[str]] = {}
    for g in glyphs if glyphs is not None else defs:
        out.setdefault(defs.get(g, 0), []).append(g)
    return out


# -- single and pair positioning -------------------------------------------------------------

def _single_value(source: list[Any], glyph: str) -> Any:
    for st in source:
        if glyph in st.Coverage.glyphs:
            if st.Format == 1:
                return st.Value
            return st.Value[st.Coverage.glyphs.index(glyph)]
    return None


def _fill_single(st: Any, source: list[Any], counts: Counter[str]) -> None:
    if st.Format == 1:
        found = [v for v in (_single_value(source, g) for g in st.Coverage.glyphs) if v is not None]
        if found:
            st.Value = _value_like(st.Value, _majority(found, st.ValueFormat), st.ValueFormat)
        counts["carried" if found else "kept"] += 1
        return
    for k, g in enumerate(st.Coverage.glyphs):
        v = _single_value(source, g)
        if v is not None:
            st.Value[k] = _value_like(st.Value[k], v, st.ValueFormat)
        counts["carried" if v is not None else "kept"] += 1


def _majority(values: list[Any], fmt: int) -> Any:
    key = Counter(tuple(getattr(v, n, 0) or 0 for n, bit in _VALUE_FIELDS if fmt & bit) for v in values)
    best = key.most_common(1)[0][0]
    for v in values:
        if tuple(getattr(v, n, 0) or 0 for n, bit in _VALUE_FIELDS if fmt & bit) == best:
            return v
    return values[0]


class _Pairs:
    """What a list of PairPos subtables does for a glyph pair, the first that applies."""

    def __init__(self, subtables: list[Any]) -> None:
        self.tables: list[tuple[int, Any, Any, Any, Any]] = []
        for st in subtables:
            if st.Format == 1:
                sets = {g: ps for g, ps in zip(st.Coverage.glyphs, st.PairSet)}
                self.tables.append((1, sets, None, None, st))
            elif st.Format == 2:
                cov = set(st.Coverage.glyphs)
                c1 = st.ClassDef1.classDefs if st.ClassDef1 else {}
                c2 = st.ClassDef2.classDefs if st.ClassDef2 else {}
                self.tables.append((2, cov, c1, c2, st))
        self.records: dict[tuple[int, str], dict[str, Any]] = {}

    def value(self, first: str, second: str) -> tuple[Any, Any] | None:
        for k, (fmt, cov, c1, c2, st) in enumerate(self.tables):
            if first not in cov:
                continue
            if fmt == 1:
                recs = self.records.get((k, first))
                if recs is None:
                    recs = self.records[k, first] = {r.SecondGlyph: r for r in cov[first].PairValueRecord}
                r = recs.get(second)
                if r is not None:
                    return r.Value1, r.Value2
                continue
            rec = st.Class1Record[c1.get(first, 0)].Class2Record[c2.get(second, 0)]
            return rec.Value1, rec.Value2
        return None


def _fill_pairs1(st: Any, pairs: _Pairs, counts: Counter[str]) -> None:
    for first, ps in zip(st.Coverage.glyphs, st.PairSet):
        for rec in ps.PairValueRecord:
            # where the second master does not kern the pair, it is not kerned there
            v = pairs.value(first, rec.SecondGlyph) or (None, None)
            rec.Value1 = _value_like(rec.Value1, v[0], st.ValueFormat1)
            rec.Value2 = _value_like(rec.Value2, v[1], st.ValueFormat2)
            counts["carried"] += 1


def _fill_pairs2(st: Any, pairs: _Pairs, counts: Counter[str]) -> None:
    firsts = _class_members(st.ClassDef1, st.Coverage.glyphs)
    seconds = _class_members(st.ClassDef2)
    for c1, row in enumerate(st.Class1Record):
        reps1 = firsts.get(c1, [])[:_REPRESENTATIVES]
        for c2, rec in enumerate(row.Class2Record):
            if not c2:
                continue  # "every other glyph": left as it is
            reps2 = seconds.get(c2, [])[:_REPRESENTATIVES]
            found = [pairs.value(a, b) or (None, None) for a in reps1 for b in reps2]
            if not found:
                continue
            best = _majority([v[0] for v in found], st.ValueFormat1)
            second = next(v[1] for v in found if v[0] is best)
            rec.Value1 = _value_like(rec.Value1, best, st.ValueFormat1)
            rec.Value2 = _value_like(rec.Value2, second, st.ValueFormat2)
            counts["carried"] += 1


def _kerned(subtables: list[Any]) -> set[tuple[str, str]]:
    """Every glyph pair a list of PairPos subtables gives a nonzero value (class 0 of the
    second class definition, "every other glyph", aside)."""
    out: set[tuple[str, str]] = set()
    for st in subtables:
        if st.Format == 1:
            out.update((g, r.SecondGlyph) for g, ps in zip(st.Coverage.glyphs, st.PairSet)
                       for r in ps.PairValueRecord if _key(r.Value1) or _key(r.Value2))
        elif st.Format == 2:
            firsts = _class_members(st.ClassDef1, st.Coverage.glyphs)
            seconds = _class_members(st.ClassDef2)
            for c1, row in enumerate(st.Class1Record):
                for c2, rec in enumerate(row.Class2Record):
                    if c2 and (_key(rec.Value1) or _key(rec.Value2)):
                        out.update((a, b) for a in firsts.get(c1, []) for b in seconds.get(c2, []))
    return out


def _key(v: Any) -> tuple[int, ...]:
    """A value record's numbers, zero where absent (no record: all zero)."""
    vals = tuple(int(getattr(v, n, 0) or 0) for n, _bit in _VALUE_FIELDS)
    return vals if any(vals) else ()


def _pair_key(v: tuple[Any, Any] | None) -> tuple[tuple[int, ...], tuple[int, ...]]:
    return ((), ()) if v is None else (_key(v[0]), _key(v[1]))


def _carry_pairs(lookup: Any, original: Any, source: list[Any], glyph_map: dict[str, int],
                 counts: Counter[str]) -> None:
    """A kerning lookup of the first master's structure (``lookup``, a copy of ``original``)
    given the second master's values (``source``: its matching subtables), cell by cell;
    then every pair the cells cannot give as the second master kerns it — its classes split
    the first master's — is added to both masters as an exception, a glyph-pair subtable
    placed first (it applies before the classes do)."""
    from fontTools.otlLib.builder import buildPairPosGlyphsSubtable, buildValue

    if lookup.LookupType != 2:
        return  # an extension lookup: its cells are filled, no exceptions added
    truth = _Pairs(source)
    subs = list(lookup.SubTable)
    for st in subs:
        (_fill_pairs1 if st.Format == 1 else _fill_pairs2)(st, truth, counts)
    got, own = _Pairs(subs), _Pairs(list(original.SubTable))
    wanted = _kerned(source) | _kerned(subs)
    fmt1 = fmt2 = 0
    for st in subs:
        fmt1, fmt2 = fmt1 | st.ValueFormat1, fmt2 | st.ValueFormat2
    exceptions = {}
    for pair in sorted(wanted):
        t = truth.value(*pair)
        if _pair_key(t) != _pair_key(got.value(*pair)):
            exceptions[pair] = (own.value(*pair), t)
    if not exceptions:
        return

    def record(v: Any, fmt: int) -> Any:
        if not fmt:
            return None
        return buildValue({n: int(getattr(v, n, 0) or 0) for n, bit in _VALUE_FIELDS if fmt & bit})

    for target, side in ((original, 0), (lookup, 1)):
        pairs = {p: (record((v[side] or (None, None))[0], fmt1), record((v[side] or (None, None))[1], fmt2))
                 for p, v in exceptions.items()}
        st = buildPairPosGlyphsSubtable(pairs, glyph_map, fmt1, fmt2)
        target.SubTable.insert(0, st)
        target.SubTableCount = len(target.SubTable)
    counts["exceptions"] += len(exceptions)


# -- cursive and mark attachment -------------------------------------------------------------

def _fill_cursive(st: Any, source: list[Any], counts: Counter[str]) -> None:
    theirs: dict[str, Any] = {}
    for s in reversed(source):
        theirs.update(zip(s.Coverage.glyphs, s.EntryExitRecord))
    for g, rec in zip(st.Coverage.glyphs, st.EntryExitRecord):
        other = theirs.get(g)
        if other is None:
            counts["kept"] += 1
            continue
        rec.EntryAnchor = _anchor_like(rec.EntryAnchor, other.EntryAnchor)
        rec.ExitAnchor = _anchor_like(rec.ExitAnchor, other.ExitAnchor)
        counts["carried"] += 1


# per mark-attachment lookup type: the base coverage, array, records and anchor names
_BASES = {
    4: ("BaseCoverage", "BaseArray", "BaseRecord", "BaseAnchor"),
    5: ("LigatureCoverage", "LigatureArray", "LigatureAttach", ""),
    6: ("Mark2Coverage", "Mark2Array", "Mark2Record", "Mark2Anchor"),
}
_MARKS = {4: "MarkCoverage", 5: "MarkCoverage", 6: "Mark1Coverage"}
_MARK_ARRAYS = {4: "MarkArray", 5: "MarkArray", 6: "Mark1Array"}


class _Attach:
    """One mark-attachment subtable, by glyph: marks (class, anchor) and bases (their
    anchors per class; for ligatures, per component)."""

    def __init__(self, st: Any, kind: int) -> None:
        cov, arr, recs, anchor = _BASES[kind]
        marks = getattr(st, _MARKS[kind]).glyphs
        self.marks = {g: r for g, r in zip(marks, getattr(st, _MARK_ARRAYS[kind]).MarkRecord)}
        self.bases = dict(zip(getattr(st, cov).glyphs, getattr(getattr(st, arr), recs)))
        self.kind, self.anchor = kind, anchor

    def anchors(self, base: Any, cls: int) -> list[Any]:
        """A base record's anchors for a mark class: one, or one per ligature component."""
        if self.kind == 5:
            return [c.LigatureAnchor[cls] for c in base.ComponentRecord]
        return [getattr(base, self.anchor)[cls]]

    def set_anchors(self, base: Any, cls: int, anchors: list[Any]) -> None:
        if self.kind == 5:
            for c, a in zip(base.ComponentRecord, anchors):
                c.LigatureAnchor[cls] = a
        else:
            getattr(base, self.anchor)[cls] = anchors[0]


def _mark_filler(kind: int) -> Any:
    def fill(st: Any, source: list[Any], counts: Counter[str]) -> None:
        mine = _Attach(st, kind)
        theirs = [_Attach(s, kind) for s in source]
        # the second master's subtable most like this one: the most bases in common
        overlap = sorted(theirs, key=lambda t: -len(t.bases.keys() & mine.bases.keys()))
        reps: dict[int, list[str]] = {}
        for g, rec in mine.marks.items():
            reps.setdefault(rec.Class, []).append(g)
            other = next((t.marks[g] for t in overlap if g in t.marks), None)
            if other is None:
                counts["kept"] += 1
                continue
            rec.MarkAnchor = _anchor_like(rec.MarkAnchor, other.MarkAnchor)
            counts["carried"] += 1
        for b, base in mine.bases.items():
            for cls, marks in reps.items():
                new = None
                for m in marks[:_REPRESENTATIVES]:
                    for t in overlap:
                        if m in t.marks and b in t.bases:
                            got = t.anchors(t.bases[b], t.marks[m].Class)
                            if len(got) == len(mine.anchors(base, cls)) and all(a is not None for a in got):
                                new = got
                                break
                    if new is not None:
                        break
                if new is None:
                    counts["kept"] += 1
                    continue
                mine.set_anchors(base, cls, [_anchor_like(a, s) for a, s in zip(mine.anchors(base, cls), new)])
                counts["carried"] += 1
    return fill


_FILL = {
    (1, 1): _fill_single,
    (1, 2): _fill_single,
    (3, 1): _fill_cursive,
    (4, 1): _mark_filler(4),
    (5, 1): _mark_filler(5),
    (6, 1): _mark_filler(6),
}
