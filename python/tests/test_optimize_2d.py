# lct.optimize_2d: CGAL::LCT::optimize_triangle_mesh_2, against lct_mesh_2 --initial
import numpy as np
import pytest

import lct
from conftest import DATA, CountingMetric, assert_same_report, ex1_metric, grid_mesh_2, run_tool


def test_relaxation_of_ex2a_matches_lct_mesh_2(tmp_path):
    path = DATA / "2d" / "ex2a_bamg_1284.mesh"
    m = lct.read(path)
    assert m.kind == "2d" and m.points.shape == (1284, 2)
    r = lct.optimize_2d(m.points, m.triangles, "ex2a", metric_scale=2.7, relaxation_only=True,
                        constrained_edges=m.boundary_edges)
    assert r.report["vertices"] == 1284
    ref = run_tool("lct_mesh_2", ["--initial", path, "--no-refine", "--metric", "ex2a", "--metric-scale", 2.7], tmp_path)
    assert_same_report(r.report, ref, ("vertices", "triangles", "xi", "theta", "chi", "r6", "lct_energy", "odt_error"))


def test_relaxation_improves_a_grid():
    P, T = grid_mesh_2(12)
    M = np.array([[100.0, 0.0], [0.0, 400.0]])
    before = lct.quality_2d(P, T, M)
    r = lct.optimize_2d(P, T, M, relaxation_only=True)
    assert len(r.points) == len(P)
    assert r.report["xi"]["avg"] > before["xi"]["avg"]
    # the boundary stays: the corners are fixed, the border vertices on the border
    for c in ([0, 0], [1, 0], [1, 1], [0, 1]):
        assert np.min(np.linalg.norm(r.points - c, axis=1)) < 1e-12
    def border(X):
        return (np.isclose(X, 0) | np.isclose(X, 1)).any(axis=1).sum()

    assert border(r.points) == border(P) == 48
    # either orientation of the input is accepted; output triangles are counter-clockwise
    r2 = lct.optimize_2d(P, T[:, ::-1], M, relaxation_only=True)
    assert len(r2.points) == len(P) and r2.report["xi"]["avg"] > before["xi"]["avg"]
    Q, F = r.points, r.triangles
    assert np.all(np.cross(Q[F[:, 1]] - Q[F[:, 0]], Q[F[:, 2]] - Q[F[:, 0]]) > 0)


def test_refinement_constraints_and_corners():
    P, T = grid_mesh_2(4)
    # the middle vertical grid line is a constraint: it stays a chain of edges at x = 0.5
    mid = np.where(np.isclose(P[:, 0], 0.5))[0]
    mid = mid[np.argsort(P[mid, 1])]
    cons = np.stack([mid[:-1], mid[1:]], axis=1)
    r = lct.optimize_2d(P, T, "uniform", metric_scale=400, constrained_edges=cons, corners=[mid[2]])
    assert r.report["vertices"] > 3 * len(P)
    E = r.points[r.boundary_edges]
    vertical = np.isclose(E[:, 0, 0], 0.5) & np.isclose(E[:, 1, 0], 0.5)
    assert vertical.sum() >= len(cons)
    assert np.min(np.linalg.norm(r.points - P[mid[2]], axis=1)) < 1e-12  # the corner stays


def test_callable_and_background():
    P, T = grid_mesh_2(10, -5.5, 5.5)
    f = CountingMetric(ex1_metric)
    r = lct.optimize_2d(P, T, f, metric_passes=2)
    assert len(f.sizes) == 3 and min(f.sizes) >= len(P)
    named = lct.optimize_2d(P, T, "ex1", metric_scale=5.9)
    assert abs(r.report["vertices"] - named.report["vertices"]) < 0.06 * named.report["vertices"]
    bg = lct.optimize_2d(P, T, (P, T, ex1_metric(P)))
    assert bg.report["vertices"] > len(P)


def test_bad_meshes():
    P = np.array([[0, 0], [1, 0], [0, 1], [1, 1]], dtype=float)
    T = np.array([[0, 1, 2], [1, 3, 2]])
    with pytest.raises(ValueError, match="inverted"):
        lct.optimize_2d(P, np.array([[0, 1, 2], [1, 2, 3]]), "uniform")
    with pytest.raises(ValueError, match="degenerate"):
        lct.optimize_2d(np.array([[0, 0], [1, 0], [2, 0], [1, 1.0]]), np.array([[0, 1, 2], [0, 1, 3]]), "uniform")
    with pytest.raises(ValueError, match="out of range"):
        lct.optimize_2d(P, np.array([[0, 1, 2], [1, 3, 9]]), "uniform")
    with pytest.raises(ValueError, match="not used by any triangle"):
        lct.optimize_2d(np.vstack([P, [[5, 5]]]), T, "uniform")
    with pytest.raises(ValueError, match=r"expected an \(m, 3\) array"):
        lct.optimize_2d(P, T[:, :2], "uniform")
    with pytest.raises(ValueError, match=r"expected an \(n, 2\) array"):
        lct.optimize_2d(np.hstack([P, P]), T, "uniform")
    with pytest.raises(ValueError, match="integers"):
        lct.optimize_2d(P, T + 0.5, "uniform")
    with pytest.raises(ValueError, match="non-finite"):
        lct.optimize_2d(np.where(P == 1, np.nan, P), T, "uniform")
    with pytest.raises(ValueError, match="constrained edge 1"):
        lct.optimize_2d(P, T, "uniform", constrained_edges=[[0, 3]])
    with pytest.raises(ValueError, match="corners"):
        lct.optimize_2d(P, T, "uniform", corners=[7])
    with pytest.raises(TypeError, match="unexpected keyword argument 'sliver_bound'"):
        lct.optimize_2d(P, T, "uniform", sliver_bound=10)


def test_quality_2d(square):
    P, T = grid_mesh_2(3)
    q = lct.quality_2d(P, T, np.eye(2))
    assert q["vertices"] == 16 and q["triangles"] == 18
    # right isosceles triangles: smallest angle 45 degrees, xi = 4 sqrt(3) a / (p h)
    assert q["theta"]["min"] == pytest.approx(45) and q["theta"]["max"] == pytest.approx(45)
    a, p, h = 0.5, 2 + np.sqrt(2), np.sqrt(2)
    assert q["xi"]["avg"] == pytest.approx(4 * np.sqrt(3) * a / (p * h))
    assert q["chi"]["dev"] == pytest.approx(0, abs=1e-12)
    assert "odt_error" not in q
    assert "odt_error" in lct.quality_2d(P * 11 - 5.5, T, "ex1")
    f = CountingMetric(lambda x: np.tile(np.eye(2), (len(x), 1, 1)))
    assert lct.quality_2d(P, T, f)["xi"]["avg"] == pytest.approx(q["xi"]["avg"])
    assert f.sizes == [16]
