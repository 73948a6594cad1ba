# lct.mesh_2d: CGAL::LCT::mesh_polygon_2, every metric form, against lct_mesh_2
import numpy as np
import pytest

import lct
from conftest import CountingMetric, assert_same_report, ex1_metric, run_tool

REPORT_KEYS = ("vertices", "triangles", "xi", "theta", "chi", "percent_theta_below_30", "r6", "lct_energy",
               "odt_error", "odt_error_max", "worst_triangle")


def test_example_1_matches_lct_mesh_2(tmp_path):
    r = lct.mesh_2d(None, "ex1", metric_scale=5.9)
    ref = run_tool("lct_mesh_2", ["--metric", "ex1", "--metric-scale", 5.9], tmp_path)
    assert_same_report(r.report, ref, REPORT_KEYS)
    assert r.report["vertices"] == ref["vertices"] == len(r.points)
    assert r.return_code == ref["return_code"]


def test_example_1(example_1_square):
    r = lct.mesh_2d([example_1_square], "ex1", metric_scale=5.9)
    q = r.report
    assert r.points.shape == (q["vertices"], 2) and r.triangles.shape == (q["triangles"], 3)
    assert r.points.dtype == np.float64 and r.triangles.dtype == np.int64
    assert 1800 < q["vertices"] < 2600  # the paper: 2200
    assert q["xi"]["min"] > 0.5 and q["xi"]["avg"] > 0.88 and q["theta"]["min"] > 25
    assert q["chi"]["avg"] == pytest.approx(1)
    assert "odt_error" in q  # a Hessian metric: the ODT error is reported
    for key in ("triangle_xi", "triangle_theta", "triangle_chi"):
        assert q[key].shape == (q["triangles"],)
    assert q["xi"]["min"] == pytest.approx(q["triangle_xi"].min())
    # the same input given as loops or from the metric's box
    r2 = lct.mesh_2d(None, "ex1", metric_scale=5.9)
    assert np.array_equal(r.points, r2.points) and np.array_equal(r.triangles, r2.triangles)
    # counter-clockwise triangles inside the square, boundary edges on its border
    P, T = r.points, r.triangles
    area = np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]])
    assert np.all(area > 0) and area.sum() / 2 == pytest.approx(121)
    B = P[r.boundary_edges]
    assert np.all(np.isclose(np.abs(B), 5.5).any(axis=2))
    assert r.tensors.shape == (len(P), 2, 2)
    assert np.allclose(r.tensors, lct.evaluate_metric("ex1", P, metric_scale=5.9))
    assert "\"vertices\": %d" % q["vertices"] in r.report_json


def test_hole_and_number_of_vertices():
    outer = np.array([[0, 0], [4, 0], [4, 4], [0, 4]], dtype=float)
    hole = np.array([[1, 1], [1, 3], [3, 3], [3, 1]], dtype=float)
    r = lct.mesh_2d([outer, hole], "uniform", number_of_vertices=400)
    assert abs(r.report["vertices"] - 400) <= 0.05 * 400
    P, T = r.points, r.triangles
    c = P[T].mean(axis=1)
    assert not np.any((c[:, 0] > 1) & (c[:, 0] < 3) & (c[:, 1] > 1) & (c[:, 1] < 3))
    area = np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]).sum() / 2
    assert area == pytest.approx(12)


def test_constant_tensor(square):
    M = np.array([[400.0, 0.0], [0.0, 25.0]])
    r = lct.mesh_2d([square], M)
    assert r.report["anisotropy"] == pytest.approx((4.0, 4.0))
    assert np.allclose(r.tensors, M)
    # edges are about unit long in the metric: many more edges across x than across y
    E = np.concatenate([r.triangles[:, [0, 1]], r.triangles[:, [1, 2]], r.triangles[:, [2, 0]]])
    d = r.points[E[:, 1]] - r.points[E[:, 0]]
    length = np.sqrt(np.einsum("ni,ij,nj->n", d, M, d))
    assert 0.7 < np.median(length) < 1.4
    # metric_scale multiplies it; loops None: the tensor's domain [0, 1]^2
    r4 = lct.mesh_2d(None, M / 4, metric_scale=4)
    assert np.array_equal(r4.points, r.points)


def test_background_arrays(example_1_square):
    # Example I's metric sampled on a 100 x 100 grid, as arrays and as a BackgroundMetric
    t = np.linspace(-5.5, 5.5, 101)
    X, Y = np.meshgrid(t, t, indexing="ij")
    P = np.stack([X.ravel(), Y.ravel()], axis=1)
    idx = np.arange(101 * 101).reshape(101, 101)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    S = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    T = lct.evaluate_metric("ex1", P, metric_scale=5.9)
    r = lct.mesh_2d([example_1_square], (P, S, T))
    named = lct.mesh_2d(None, "ex1", metric_scale=5.9)
    assert abs(r.report["vertices"] - named.report["vertices"]) < 0.05 * named.report["vertices"]
    assert r.report["xi"]["avg"] == pytest.approx(named.report["xi"]["avg"], abs=0.02)
    r2 = lct.mesh_2d([example_1_square], lct.BackgroundMetric(P, S, T / 2), metric_scale=2)
    assert np.allclose(r2.points, r.points)
    # the background's bounding box is the default domain
    lo, hi, _ = lct.metric_domain((P, S, T), 2)
    assert lo == pytest.approx((-5.5, -5.5)) and hi == pytest.approx((5.5, 5.5))


def test_callable_is_called_in_few_batches(example_1_square):
    f = CountingMetric(ex1_metric)
    r = lct.mesh_2d([example_1_square], f)
    # grid sampling, one re-sampling on the first result, the final sampling for the report
    assert len(f.sizes) == 3 == r.metric_evaluations
    assert f.sizes == r.metric_points
    assert min(f.sizes) > 1000
    named = lct.mesh_2d(None, "ex1", metric_scale=5.9)
    assert abs(r.report["vertices"] - named.report["vertices"]) < 0.05 * named.report["vertices"]
    assert r.report["xi"]["avg"] == pytest.approx(named.report["xi"]["avg"], abs=0.01)
    # the report is from the callable's exact values at the result's vertices
    assert np.allclose(r.tensors, ex1_metric(r.points))
    q = lct.quality_2d(r.points, r.triangles, "ex1", metric_scale=5.9)
    assert q["xi"]["avg"] == pytest.approx(r.report["xi"]["avg"], rel=1e-9)
    # metric_passes and metric_grid
    g = CountingMetric(ex1_metric)
    lct.mesh_2d([example_1_square], g, metric_passes=1, metric_grid=20)
    assert g.sizes[0] == 21 * 21 and len(g.sizes) == 2


def test_callback(square):
    seen = []
    r = lct.mesh_2d([square], "uniform", target_edge_length=0.1, callback=seen.append)
    assert seen and seen[-1]["vertices"] == r.report["vertices"]
    assert {"iteration", "splits", "collapses", "flips", "moves", "energy", "seconds", "seconds_left"} <= set(seen[0])
    assert seen[0]["seconds_left"] < 0  # no estimate at the first iteration
    assert all(x["seconds_left"] < 0 or x["seconds_left"] < 60 for x in seen)

    def stop(info):
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        lct.mesh_2d([square], "uniform", target_edge_length=0.1, callback=stop)


def test_options(square):
    r = lct.mesh_2d([square], "uniform", target_edge_length=0.1, number_of_iterations=1)
    assert r.return_code_name == "MAX_ITERATION_NUMBER_REACHED"
    r2 = lct.mesh_2d([square], "uniform", target_edge_length=0.1, max_iteration_number=1)
    assert np.array_equal(r.points, r2.points)
    # the defaults are the C++ defaults: passing them changes nothing
    base = lct.mesh_2d([square], "uniform", target_edge_length=0.1)
    same = lct.mesh_2d([square], "uniform", **dict(lct.OPTIONS_2D, target_edge_length=0.1))
    assert np.array_equal(base.points, same.points)
    assert base.report["vertices"] != r.report["vertices"] or not np.array_equal(base.points, r.points)
    with pytest.raises(TypeError, match="unexpected keyword argument 'frobnicate'"):
        lct.mesh_2d([square], "uniform", frobnicate=1)
    with pytest.raises(TypeError, match="same option"):
        lct.mesh_2d([square], "uniform", time_limit=1, maximum_running_time=1)
    with pytest.raises(TypeError):
        lct.mesh_2d([square], "uniform", relaxation_only="no")
    with pytest.raises(TypeError):
        lct.mesh_2d([square], "uniform", number_of_vertices=10.5)
    with pytest.raises(ValueError, match="edge_length_ratio must be > 1"):
        lct.mesh_2d([square], "uniform", edge_length_ratio=0.9)
    with pytest.raises(ValueError, match="number_of_vertices cannot be combined with relaxation_only"):
        lct.mesh_2d([square], "uniform", number_of_vertices=100, relaxation_only=True)


def test_threads_give_one_mesh_and_the_tools_mesh(tmp_path):
    # number_of_threads >= 2: the parallel schedule, the same mesh every time and the same as
    # lct_mesh_2 --threads 2; a negative count is refused
    a = lct.mesh_2d(None, "ex1", metric_scale=59, number_of_threads=2)
    b = lct.mesh_2d(None, "ex1", metric_scale=59, number_of_threads=2)
    assert np.array_equal(a.points, b.points) and np.array_equal(a.triangles, b.triangles)
    ref = run_tool("lct_mesh_2", ["--metric", "ex1", "--metric-scale", 59, "--threads", 2], tmp_path)
    assert a.report["vertices"] == ref["vertices"]
    assert a.report["xi"]["min"] == pytest.approx(ref["xi"]["min"], abs=1e-6)
    seq = lct.mesh_2d(None, "ex1", metric_scale=59)
    assert abs(a.report["vertices"] - seq.report["vertices"]) < 0.03 * seq.report["vertices"]
    assert a.report["xi"]["avg"] > seq.report["xi"]["avg"] - 0.01
    with pytest.raises(lct.InvalidInputError, match="number_of_threads must be >= 0"):
        lct.mesh_2d(None, "ex1", metric_scale=5.9, number_of_threads=-1)
