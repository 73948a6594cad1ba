# lct.mesh_volume and lct.optimize_volume: CGAL::LCT::mesh_volume_from_surface and
# CGAL::LCT::optimize_tetrahedral_mesh, against lct_mesh_3
import numpy as np
import pytest

import lct
from conftest import CountingMetric, assert_same_report, run_tool

KEYS = ("vertices", "tetrahedra", "dihedral_min", "radius_edge", "edge_length", "slivers", "inverted", "lct_energy")


def volumes(P, T):
    a, b, c, d = (P[T[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6


@pytest.mark.parametrize("args, call", [
    (["--metric", "uniform", "--target-edge-length", 0.2], dict(metric="uniform", target_edge_length=0.2)),
    (["--metric", "fig14", "--metric-scale", 0.3], dict(metric="fig14", metric_scale=0.3)),
])
def test_box_matches_lct_mesh_3(args, call, tmp_path):
    metric = call.pop("metric")
    r = lct.mesh_volume(None, None, metric, **call)
    ref = run_tool("lct_mesh_3", args, tmp_path)
    assert_same_report(r.report, ref, KEYS)
    assert list(r.report["dihedral_histogram"]) == ref["dihedral_histogram"]


def test_mesh_volume_of_a_box():
    P, F = lct.box_surface([0, 0, 0], [1, 1, 1], 2)
    r = lct.mesh_volume(P, F, "uniform", target_edge_length=0.25)
    q = r.report
    assert r.points.shape == (q["vertices"], 3) and r.tetrahedra.shape == (q["tetrahedra"], 4)
    V = volumes(r.points, r.tetrahedra)
    assert np.all(V > 0) and V.sum() == pytest.approx(1.0)
    assert q["inverted"] == 0 and q["slivers"] == 0 and q["dihedral_min"]["min"] > 15
    assert 0.7 < q["edge_length"]["avg"] / 0.25 < 1.3
    assert set(np.unique(r.subdomains)) == {1}
    assert len(r.boundary_faces) == len(r.boundary_patches) > 0
    assert set(np.unique(r.dimensions)) == {0, 1, 2, 3}
    assert np.sum(r.dimensions == 0) == 8  # the box's corners
    assert r.tensors.shape == (q["vertices"], 3, 3) and np.allclose(r.tensors, np.eye(3))
    assert r.statistics["outer_iterations"] > 0
    assert q["tet_dihedral_min"].shape == (q["tetrahedra"],)


def test_constant_and_background_metrics():
    M = np.diag([100.0, 4.0, 4.0])
    r = lct.mesh_volume(None, None, M)  # the tensor's domain: the unit cube
    assert r.report["edge_length"]["avg"] == pytest.approx(1.07, rel=0.25)
    E = r.tetrahedra[:, [0, 1]]
    d = np.abs(r.points[E[:, 1]] - r.points[E[:, 0]])
    assert np.median(d[:, 0]) < np.median(d[:, 1])  # short along x
    # the same tensors as a background mesh
    bg = (r.points, r.tetrahedra, np.tile(M, (len(r.points), 1, 1)))
    o = lct.optimize_volume(r.points, r.tetrahedra, bg, relaxation_only=True)
    assert len(o.points) == len(r.points)
    assert o.report["lct_energy"] <= r.report["lct_energy"] * 1.05


def test_callable_is_called_in_few_batches():
    def fig14(p):
        h = 0.0025 + 0.2 * (1 - np.exp(-np.abs(p[:, 0] - 0.6)))
        T = np.zeros((len(p), 3, 3))
        T[:, 0, 0], T[:, 1, 1], T[:, 2, 2] = 0.3 / h**2, 0.3 * 25, 0.3 * 25
        return T

    f = CountingMetric(fig14)
    P, F = lct.box_surface([0.1] * 3, [1.1] * 3, 2)
    r = lct.mesh_volume(P, F, f)
    assert len(f.sizes) == 3 == r.metric_evaluations and min(f.sizes) > 100
    assert f.sizes[0] == 17**3  # the background grid
    named = lct.mesh_volume(None, None, "fig14", metric_scale=0.3)
    assert abs(r.report["vertices"] - named.report["vertices"]) < 0.25 * named.report["vertices"]
    assert np.allclose(r.tensors, fig14(r.points))


def test_optimize_volume_with_subdomains():
    r = lct.mesh_volume(None, None, "uniform", target_edge_length=0.3)
    c = r.points[r.tetrahedra].mean(axis=1)
    sub = np.where(c[:, 0] < 0.5, 1, 2)
    o = lct.optimize_volume(r.points, r.tetrahedra, "uniform", subdomains=sub, target_edge_length=0.3,
                            relaxation_only=True)
    assert len(o.points) == len(r.points)
    V = volumes(o.points, o.tetrahedra)
    assert V.sum() == pytest.approx(1.0)
    for s in (1, 2):  # the interface is kept (its vertices slide on it): each subdomain keeps about its volume
        assert V[o.subdomains == s].sum() == pytest.approx(volumes(r.points, r.tetrahedra)[sub == s].sum(), rel=0.02)
    refined = lct.optimize_volume(o.points, o.tetrahedra, "uniform", subdomains=o.subdomains, target_edge_length=0.2)
    assert len(refined.points) > len(o.points)
    assert set(np.unique(refined.subdomains)) == {1, 2}


def test_make_mesh_3_ball_matches_lct_mesh_3(tmp_path):
    """a tetrahedral mesh as CGAL's make_mesh_3 makes them (data/3d/ball_make_mesh_3.mesh: the unit
    ball, 249 vertices, slivers), read with meshio and relaxed: the same result as
    lct_mesh_3 --initial ... --no-refine, and every sliver gone"""
    from conftest import DATA
    f = DATA / "3d" / "ball_make_mesh_3.mesh"
    m = lct.read(f)
    before = lct.quality_volume(m.points, m.tetrahedra, "uniform", metric_scale=8)
    r = lct.optimize_volume(m.points, m.tetrahedra, "uniform", metric_scale=8, subdomains=m.subdomains,
                            relaxation_only=True)
    assert len(r.points) == len(m.points)
    assert r.report["inverted"] == 0 and r.report["slivers"] == 0 < before["slivers"]
    assert r.report["dihedral_min"]["min"] > before["dihedral_min"]["min"] + 10
    # meshio reads a MeshVersionFormatted 1 file (as CGAL writes them) in single precision: the
    # tool gets the coordinates Python got, written in full precision
    g = tmp_path / "ball_as_read.mesh"
    with open(g, "w") as out:
        out.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(m.points))
        out.writelines("%r %r %r 0\n" % tuple(float(c) for c in x) for x in m.points)
        out.write("Tetrahedra\n%d\n" % len(m.tetrahedra))
        out.writelines("%d %d %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1, t[3] + 1, s) for t, s in zip(m.tetrahedra, m.subdomains))
        out.write("End\n")
    ref = run_tool("lct_mesh_3", ["--initial", g, "--metric", "uniform", "--metric-scale", 8, "--no-refine"], tmp_path)
    assert_same_report(r.report, ref, KEYS)


def test_bad_volumes():
    p = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    with pytest.raises(ValueError, match="inverted"):
        lct.optimize_volume(p, [[0, 2, 1, 3]], "uniform")
    with pytest.raises(ValueError, match="degenerate"):
        lct.optimize_volume(np.zeros((4, 3)), [[0, 1, 2, 3]], "uniform")
    with pytest.raises(ValueError, match="out of range"):
        lct.optimize_volume(p, [[0, 1, 2, 4]], "uniform")
    with pytest.raises(ValueError, match=r"expected an \(m, 4\) array"):
        lct.optimize_volume(p, [[0, 1, 2]], "uniform")
    with pytest.raises(ValueError, match="not finite"):
        lct.optimize_volume(p, [[0, 1, 2, 3]], np.full((3, 3), np.nan))
    with pytest.raises(ValueError, match="subdomains: 2 values for 1 tetrahedra"):
        lct.optimize_volume(p, [[0, 1, 2, 3]], "uniform", subdomains=[1, 2])
    with pytest.raises(ValueError, match="sliver_bound"):
        lct.optimize_volume(p, [[0, 1, 2, 3]], "uniform", sliver_bound=80)
    with pytest.raises(ValueError, match="open"):
        lct.mesh_volume(p, [[0, 2, 1], [0, 1, 3]], "uniform")
    with pytest.raises(ValueError, match="unit ball"):
        lct.mesh_volume(None, None, "fig16")
    with pytest.raises(TypeError, match="unexpected keyword argument 'valence_flip_tolerance'"):
        lct.mesh_volume(None, None, "uniform", valence_flip_tolerance=1)


def test_quality_volume():
    p = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1.0]])  # regular
    q = lct.quality_volume(p, [[0, 2, 1, 3]], np.eye(3))
    assert q["dihedral_min"]["min"] == pytest.approx(np.degrees(np.arccos(1 / 3)))
    assert q["radius_edge"]["min"] == pytest.approx(np.sqrt(6) / 4)
    assert q["slivers"] == 0 and q["inverted"] == 0
    assert lct.quality_volume(p, [[0, 1, 2, 3]], np.eye(3))["inverted"] == 1
