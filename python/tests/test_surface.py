# lct.remesh_surface: CGAL::Polygon_mesh_processing::anisotropic_remeshing with the curvature
# metric, against lct_remesh_surface
import numpy as np
import pytest

import lct
from conftest import DATA, assert_same_report, read_off, run_tool

FERTILITY = DATA / "meshes" / "fertility_small.off"


@pytest.fixture(scope="module")
def fertility():
    return read_off(FERTILITY)


@pytest.fixture(scope="module")
def fertility_1500(fertility):
    P, F = fertility
    return lct.remesh_surface(P, F, vertices_target=1500)


def test_fertility_matches_lct_remesh_surface(fertility_1500, tmp_path):
    ref = run_tool("lct_remesh_surface", ["--reference", FERTILITY, "--vertices", 1500], tmp_path)
    assert_same_report(fertility_1500.report, ref, ("vertices", "triangles", "xi", "theta", "chi", "r6", "hausdorff",
                                                    "mesh_to_reference", "reference_to_mesh", "lct_energy"))
    assert fertility_1500.return_code == ref["return_code"]
    assert fertility_1500.feature_edges_in == ref["feature_edges_in"]


def test_fertility(fertility, fertility_1500):
    r = fertility_1500
    q = r.report
    assert abs(q["vertices"] - 1500) <= 0.06 * 1500
    assert r.points.shape == (q["vertices"], 3) and r.triangles.shape == (q["triangles"], 3)
    assert q["triangles"] == 2 * q["vertices"] + 4 * 4 - 4  # closed, genus 4: F = 2V + 4g - 4
    assert q["xi"]["min"] > 0.4 and q["xi"]["avg"] > 0.8
    assert 0 < q["hausdorff"] < 0.05
    assert r.tensors.shape == (q["vertices"], 3, 3) and np.allclose(r.tensors, r.tensors.transpose(0, 2, 1))
    assert r.kind == "surface"


def test_relaxation_only_and_initial(fertility):
    P, F = fertility
    r = lct.remesh_surface(P, F, relaxation_only=True, number_of_iterations=1)
    assert len(r.points) == len(P) and len(r.triangles) == len(F)
    same = lct.remesh_surface(P, F, initial=(P, F), relaxation_only=True, number_of_iterations=1)
    assert np.array_equal(r.points, same.points) and np.array_equal(r.triangles, same.triangles)


def test_feature_edges_of_a_box():
    P, F = lct.box_surface([0, 0, 0], [1, 2, 3], 3)
    r = lct.remesh_surface(P, F, relaxation_only=True, number_of_iterations=2)
    assert len(r.feature_edges) == r.feature_edges_in == 12 * 3
    # every vertex stays on the box's surface, the feature edges on its edges
    X = r.points
    on_face = np.isclose(X, 0) | np.isclose(X, [1, 2, 3])
    assert np.all(on_face.any(axis=1))
    E = X[r.feature_edges]
    assert np.all((np.isclose(E, 0) | np.isclose(E, [1, 2, 3])).sum(axis=2) >= 2)
    none = lct.remesh_surface(P, F, relaxation_only=True, number_of_iterations=1, feature_angle=0)
    assert len(none.feature_edges) == 0


def test_bad_surfaces(fertility):
    P, F = lct.box_surface([0, 0, 0], [1, 1, 1], 1)
    with pytest.raises(ValueError, match="non-manifold edge"):
        lct.remesh_surface(P, np.vstack([F, F[:1]]))
    flipped = F.copy()
    flipped[0] = flipped[0, ::-1]
    with pytest.raises(ValueError, match="reference surface"):
        lct.remesh_surface(P, flipped)
    with pytest.raises(ValueError, match="out of range"):
        lct.remesh_surface(P, np.vstack([F, [[0, 1, 99]]]))
    with pytest.raises(ValueError, match=r"expected an \(n, 3\) array"):
        lct.remesh_surface(P[:, :2], F)
    with pytest.raises(ValueError, match="geometric_tolerance must be >= 0"):
        lct.remesh_surface(P, F, tolerance=-1)
    with pytest.raises(TypeError, match="same option"):
        lct.remesh_surface(P, F, vertices_target=10, number_of_vertices=10)
    with pytest.raises(TypeError, match="unexpected keyword argument 'metric_scale'"):
        lct.remesh_surface(P, F, metric_scale=2)
    Q = P.copy()
    Q[3] = Q[0]
    with pytest.raises(ValueError):
        lct.remesh_surface(Q, F)
