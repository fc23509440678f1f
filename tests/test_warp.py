"""Warps: exactness of the closed forms, inverses, Jacobians, the field warp's defining
property, foldovers, refinement within tolerance (property-based), the feature-driven
morph's ends and its worked example, and the CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vecblend import Contour, Drawing, Shape, morph, read_svg
from vecblend.cli import main
from vecblend.errors import FoldoverError, WarpError
from vecblend.warp import (
    AffineWarp,
    Bend,
    Features,
    FieldWarp,
    FreeFormDeformation,
    MeshWarp,
    ProjectiveWarp,
    Taper,
    Twist,
    Warp,
    affine_from_points,
    projective_from_points,
    read_features,
    warp_drawing,
)

from .conftest import ROOT

SAMPLES = ROOT / "svg_samples"
rng = np.random.default_rng(7)
PTS = rng.uniform(-1, 1, (40, 2))


def numeric_jacobian(w: Warp, p: np.ndarray) -> np.ndarray:
    return Warp.jacobian(w, p)


def _ffd() -> FreeFormDeformation:
    box = (-1.0, -1.0, 2.0, 2.0)
    lat = FreeFormDeformation.lattice(box, 4, 3)
    lat = lat + np.random.default_rng(3).normal(0, 0.08, lat.shape)
    return FreeFormDeformation(box, lat)


def _mesh() -> MeshWarp:
    src = np.array([[-0.8, -0.8], [0.8, -0.8], [0.8, 0.8], [-0.8, 0.8], [0.0, 0.1]])
    return MeshWarp(src, src + np.array([[0.05, 0], [0, 0.1], [-0.05, 0.02], [0.03, -0.04], [0.12, 0.05]]))


WARPS = {
    "affine": AffineWarp([[1.2, 0.3, 0.5], [-0.2, 0.9, -1.0]]),
    "projective": projective_from_points([(0, 0), (1, 0), (1, 1), (0, 1)], [(0, 0), (2, 0.1), (2.2, 2), (0.1, 1.5)]),
    "taper": Taper(0.6, (0, 0), (2, 2)),
    "twist": Twist(1.3, (0.1, 0), (2, 2)),
    "bend": Bend(1.5, (0, 0), (2, 2)),
    "ffd": _ffd(),
    "mesh": _mesh(),
    "field": FieldWarp([[[-0.5, 0], [0.5, 0]], [[0, -0.5], [0, 0.5]]], [[[-0.45, 0.1], [0.55, 0.05]], [[0.05, -0.5], [0, 0.6]]]),
}


@pytest.mark.parametrize("name", sorted(WARPS))
def test_inverse_composes_to_identity(name: str) -> None:
    w = WARPS[name]
    np.testing.assert_allclose(w.inverse(w(PTS)), PTS, atol=1e-8)
    np.testing.assert_allclose(w(w.inverse(PTS)), PTS, atol=1e-8)


@pytest.mark.parametrize("name", ["projective", "ffd", "mesh", "affine"])
def test_analytic_jacobians_match_differences(name: str) -> None:
    w = WARPS[name]
    p = PTS + 1e-4  # off the mesh edges
    np.testing.assert_allclose(w.jacobian(p), numeric_jacobian(w, p), atol=1e-6)


@given(st.lists(st.floats(-3, 3), min_size=6, max_size=6), st.integers(3, 9))
def test_affine_from_points_recovers_the_matrix(m, n) -> None:
    M = np.array(m).reshape(2, 3) + np.array([[1.0, 0, 0], [0, 1.0, 0]])
    if abs(np.linalg.det(M[:, :2])) < 1e-3:
        return
    src = np.random.default_rng(n).uniform(-10, 10, (n, 2))
    dst = src @ M[:, :2].T + M[:, 2]
    w = affine_from_points(src, dst)
    np.testing.assert_allclose(w.matrix, M, atol=1e-8)
    np.testing.assert_allclose(w(src), dst, atol=1e-8)


@given(st.lists(st.floats(-0.3, 0.3), min_size=8, max_size=8), st.integers(4, 9))
def test_projective_from_points_reproduces_its_pairs(h, n) -> None:
    H = np.eye(3) + np.append(h, 0.0).reshape(3, 3) * np.array([[1, 1, 1], [1, 1, 1], [0.1, 0.1, 0]])
    src = np.random.default_rng(n).uniform(-2, 2, (n, 2))
    q = np.hstack([src, np.ones((n, 1))]) @ H.T
    if np.any(np.abs(q[:, 2]) < 0.2):
        return
    dst = q[:, :2] / q[:, 2:]
    w = projective_from_points(src, dst)
    np.testing.assert_allclose(w(src), dst, atol=1e-7)
    np.testing.assert_allclose(w.matrix / w.matrix[2, 2], H / H[2, 2], atol=1e-6)
    assert isinstance(w, ProjectiveWarp)


def test_too_few_or_degenerate_pairs_are_errors() -> None:
    with pytest.raises(WarpError, match="at least 3"):
        affine_from_points([(0, 0), (1, 1)], [(0, 0), (1, 1)])
    with pytest.raises(WarpError, match="collinear"):
        affine_from_points([(0, 0), (1, 1), (2, 2)], [(0, 0), (1, 1), (2, 3)])
    with pytest.raises(WarpError, match="collinear"):
        projective_from_points([(0, 0), (1, 1), (2, 2), (3, 3)], [(0, 0), (1, 0), (1, 1), (0, 1)])


def test_identity_features_give_the_identity() -> None:
    lines = [[[0, 0], [10, 0]], [[3, 3], [3, 9]]]
    pts = PTS * 20
    np.testing.assert_allclose(FieldWarp(lines, lines)(pts), pts, atol=1e-9)
    src = np.array([[0, 0], [10, 0], [0, 10], [7, 7]], dtype=float)
    np.testing.assert_allclose(MeshWarp(src, src)(pts), pts, atol=1e-9)
    f = Features(points=np.stack([src, src], axis=1), lines=np.zeros((0, 2, 2, 2)))
    np.testing.assert_allclose(f.warp(0, 0.0)(pts), pts, atol=1e-9)


def test_field_warp_maps_each_segment_onto_its_partner() -> None:
    """With a = 0 a point on a source segment has infinite weight for it: it lands at the
    same fraction of the target segment, whatever the other features do."""
    src = np.array([[[0, 0], [10, 0]], [[0, 5], [4, 9]], [[8, 8], [12, 3]]], dtype=float)
    dst = src + np.array([[[1, 2], [11, 1]], [[-1, 0], [3, 12]], [[9, 9], [15, 2]]]) - src * 0.1
    w = FieldWarp(src, dst, a=0.0)
    u = np.linspace(0, 1, 11)[:, None]
    for s, d in zip(src, dst, strict=True):
        on = s[0] + u * (s[1] - s[0])
        np.testing.assert_allclose(w(on), d[0] + u * (d[1] - d[0]), atol=1e-9)


def test_mesh_maps_its_points_and_reports_foldover() -> None:
    src = np.array([[0, 0], [10, 0], [10, 10], [0, 10], [5, 5]], dtype=float)
    dst = src.copy()
    dst[4] = (5, 4)
    np.testing.assert_allclose(MeshWarp(src, dst)(src), dst, atol=1e-9)
    folded = src.copy()
    folded[4] = (15, 5)  # the centre pushed past the right edge: triangles turn over
    with pytest.raises(FoldoverError) as e:
        MeshWarp(src, folded)
    assert e.value.triangles and all(4 in t for t in e.value.triangles)
    m = MeshWarp(src, folded, allow_foldover=True)
    assert m.foldovers


def test_mesh_segments_become_edges() -> None:
    """A feature segment that Delaunay alone would not keep is split until it is in the
    mesh: points on it land on the target segment."""
    pts = np.array([[0, 0], [10, 0], [10, 10], [0, 10], [4.9, 5.0], [5.1, 5.2]], dtype=float)
    src_line = np.array([[[1, 5], [9, 5.5]]])
    dst_line = np.array([[[1, 6], [9, 4]]])
    w = MeshWarp(pts, pts, src_lines=src_line, dst_lines=dst_line, allow_foldover=True)
    u = np.linspace(0, 1, 9)[:, None]
    on = src_line[0, 0] + u * (src_line[0, 1] - src_line[0, 0])
    np.testing.assert_allclose(w(on), dst_line[0, 0] + u * (dst_line[0, 1] - dst_line[0, 0]), atol=1e-9)


def dense(c: Contour, n: int) -> np.ndarray:
    """Points at n parameters on every segment, straight ones too (flatten keeps lines whole)."""
    t = np.linspace(0, 1, n, endpoint=False)[:, None, None]
    seg = c.segments[None]
    u = 1 - t
    pts = u**3 * seg[:, :, 0] + 3 * u * u * t * seg[:, :, 1] + 3 * u * t * t * seg[:, :, 2] + t**3 * seg[:, :, 3]
    return pts.transpose(1, 0, 2).reshape(-1, 2)


def _dense_error(d: Drawing, out: Drawing, w: Warp) -> float:
    """How far the true warp of d's outline (densely sampled) strays from out's outline."""
    import shapely

    truth = np.vstack([w(dense(c, 200)) for s in d.shapes for c in s.contours])
    rings = [np.vstack([r, r[:1]]) for r in (dense(c, 256) for s in out.shapes for c in s.contours)]
    return float(shapely.distance(shapely.points(truth), shapely.MultiLineString(rings)).max())


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 10_000), st.sampled_from(["twist", "taper", "bend", "ffd", "field"]), st.floats(0.2, 1.0))
def test_refined_outline_stays_within_tolerance(seed: int, kind: str, amount: float) -> None:
    r = np.random.default_rng(seed)
    n = int(r.integers(3, 9))
    ang = np.sort(r.uniform(0, 2 * np.pi, n))
    pts = np.stack([np.cos(ang), np.sin(ang)], axis=1) * r.uniform(0.3, 0.9, (n, 1))
    seg = Contour.polygon(pts).segments.copy()
    seg[:, 1] += r.normal(0, 0.1, (n, 2))  # some curves
    d = Drawing((Shape((Contour(seg, True),)),), view_box=(-1, -1, 2, 2), width=2, height=2)
    box = (0.0, 0.0), (2.0, 2.0)
    w = {"twist": Twist(2 * amount, *box), "taper": Taper(amount, *box), "bend": Bend(2 * amount, *box),
         "ffd": _ffd(), "field": WARPS["field"]}[kind]
    tol = 1e-3
    out = warp_drawing(d, w, tolerance=tol)
    # the probes bound the error at 5 places per piece; between them it stays close
    assert _dense_error(d, out, w) <= 2 * tol
    for c, o in zip(d.shapes[0].contours, out.shapes[0].contours, strict=True):
        np.testing.assert_allclose(o.segments[0, 0], w(c.segments[0, 0]), atol=1e-12)  # start kept


def test_affine_warps_are_exact_and_not_refined() -> None:
    d = read_svg(SAMPLES / "heart.svg")
    w = AffineWarp([[0.5, 0.2, 3], [0.1, 1.5, -2]])
    out = warp_drawing(d, w)
    assert out.segment_count == d.segment_count
    assert all(s.transform == o.transform for s, o in zip(d.shapes, out.shapes, strict=True))  # strokes kept
    scaled = warp_drawing(d, w, scale_strokes=True)
    assert scaled.shapes[0].transform == pytest.approx((0.5, 0.1, 0.2, 1.5, 3, -2))  # the stroke follows
    for s, o in zip(d.shapes, out.shapes, strict=True):
        for c, oc in zip(s.contours, o.contours, strict=True):
            np.testing.assert_allclose(oc.segments, w(c.segments.reshape(-1, 2)).reshape(c.segments.shape), atol=1e-12)


def test_feature_morph_ends_and_keeps_features_together() -> None:
    a, b = read_svg(SAMPLES / "face_a.svg"), read_svg(SAMPLES / "face_b.svg")
    feats = read_features(SAMPLES / "faces.features.json")
    m = morph(a, b, features=feats)
    assert m.at(0) is a and m.at(1) is b
    ids = lambda d, k: None if k is None else d.shapes[k].id  # noqa: E731
    pairs = {(ids(a, t.a), ids(b, t.b)) for t in m.plan.shapes}
    assert pairs == {("head", "head"), ("left-eye", "left-eye"), ("right-eye", "right-eye"), ("mouth", "mouth")}
    plain = {(ids(a, t.a), ids(b, t.b)) for t in morph(a, b).plan.shapes}
    assert plain != pairs  # the worked example's point: without features the eyes go astray
    # continuity at the ends: just after 0 the frame is A, just before 1 it is B
    for t, ref in ((1e-7, a), (1 - 1e-7, b)):
        f = m.at(t)
        for s in f.shapes:
            k = next(i for i, x in enumerate(ref.shapes) if x.id == s.id)
            want = Drawing((ref.shapes[k],))
            assert _dense_error(want, Drawing((s,)), AffineWarp([[1, 0, 0], [0, 1, 0]])) < 1e-3
    # mid-way the head keeps its size (lines turn by angle, not by their end points)
    mid = m.at(0.5)
    head = next(s for s in mid.shapes if s.id == "head")
    bx = np.array(head.bounds())
    assert (bx[2] - bx[0]) * (bx[3] - bx[1]) > 0.8 * 160 * 150


def test_feature_files_are_checked(tmp_path) -> None:
    bad = tmp_path / "f.json"
    for text, msg in (("{", "not JSON"), ('{"points": [[1, 2]]}', "shape"), ('{"nope": 1}', "unknown keys"),
                      ("{}", "no features"), ('{"points": [[[0,0],[1,1]]], "warp": "blur"}', "unknown feature warp"),
                      ('{"points": [[[0,0],[1,1]]]}', "at least 3"),
                      ('{"lines": [[[[0,0],[0,0]],[[1,1],[2,2]]]]}', "zero length on A")):
        bad.write_text(text)
        with pytest.raises(WarpError, match=msg) as e:
            read_features(bad)
        assert "f.json" in str(e.value)


def test_cli_warp_every_kind(tmp_path, capsys) -> None:
    src = str(SAMPLES / "heart.svg")
    lattice = tmp_path / "l.json"
    lattice.write_text(json.dumps({"rows": 2, "cols": 2, "offsets": [[0, 0], [20, 0], [0, 0], [-20, 10]]}))
    for opt in (["--twist", "0.7"], ["--taper", "0.5"], ["--bend", "1.0"], ["--lattice", str(lattice)]):
        out = tmp_path / "out.svg"
        assert main(["warp", src, "-o", str(out), *opt]) == 0
        assert read_svg(out).segment_count >= read_svg(src).segment_count
    out = tmp_path / "face.png"
    assert main(["warp", str(SAMPLES / "face_a.svg"), "-o", str(out), "--features",
                 str(SAMPLES / "faces.features.json")]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
    lattice.write_text('{"rows": 2}')
    assert main(["warp", src, "-o", str(tmp_path / "x.svg"), "--lattice", str(lattice)]) == 1
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "l.json" in err
    assert not (tmp_path / "x.svg").exists()


def test_cli_feature_errors_name_the_feature_file(tmp_path, capsys) -> None:
    f = tmp_path / "flat.json"
    f.write_text('{"points": [[[0,0],[0,0]],[[1,1],[1,1]],[[2,2],[2,2]]]}')  # collinear: no mesh
    args = [str(SAMPLES / "heart.svg"), str(SAMPLES / "star.svg"), "--features", str(f)]
    assert main(["frame", *args, "-o", str(tmp_path / "x.svg")]) == 1
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "flat.json" in err and "collinear" in err
    f = tmp_path / "folds.json"  # the centre pushed past the right edge: the mesh turns over
    f.write_text('{"points": [[[0,0],[0,0]], [[200,0],[200,0]], [[200,200],[200,200]], [[0,200],[0,200]],'
                 ' [[100,100],[300,100]]], "warp": "mesh"}')
    args[-1] = str(f)
    assert main(["frame", *args, "-o", str(tmp_path / "x.svg")]) == 1
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "folds.json" in err and "folds over" in err


def test_cli_morph_with_features(tmp_path) -> None:
    out = tmp_path / "mid.svg"
    args = [str(SAMPLES / "face_a.svg"), str(SAMPLES / "face_b.svg"), "--features", str(SAMPLES / "faces.features.json")]
    assert main(["frame", *args, "--t", "0.5", "-o", str(out)]) == 0
    assert len(read_svg(out).shapes) == 4
    assert main(["morph", *args, "-o", str(tmp_path / "frames"), "--frames", "3"]) == 0
    assert len(list((tmp_path / "frames").iterdir())) == 3
