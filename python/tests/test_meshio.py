# lct.to_meshio / from_meshio / write / read: every format meshio writes that holds the cells
import numpy as np
import pytest

import lct
from conftest import assert_same_report, read_off, DATA, run_tool

FORMATS = [("msh", None), ("msh", "gmsh"), ("vtu", None), ("xdmf", None), ("mesh", None), ("vtk", None)]


@pytest.fixture(scope="module")
def results():
    r2 = lct.mesh_2d(None, "ex1", metric_scale=1.0)
    P, F = read_off(DATA / "meshes" / "icosphere_2562.off")
    s = lct.remesh_surface(P, F, relaxation_only=True, number_of_iterations=1)
    v = lct.mesh_volume(None, None, "uniform", target_edge_length=0.3)
    sub = np.where(v.points[v.tetrahedra].mean(axis=1)[:, 0] < 0.5, 1, 2)
    v = lct.optimize_volume(v.points, v.tetrahedra, "uniform", subdomains=sub, relaxation_only=True,
                            number_of_iterations=1)
    return {"2d": r2, "surface": s, "volume": v}


@pytest.mark.parametrize("kind", ["2d", "surface", "volume"])
@pytest.mark.parametrize("ext, fmt", FORMATS)
def test_round_trip(results, kind, ext, fmt, tmp_path):
    r = results[kind]
    path = tmp_path / f"m.{ext}"
    lct.write(path, r, file_format=fmt)
    b = lct.read(path, file_format=fmt, dimension=3 if kind == "surface" else None)
    assert b.kind == kind
    assert b.points.shape == r.points.shape and np.allclose(b.points, r.points, rtol=1e-14, atol=1e-14)
    assert np.array_equal(b.cells, r.cells)
    if kind == "volume":
        assert np.array_equal(b.subdomains, r.subdomains)
        if fmt not in ("gmsh",):  # Gmsh 4: the main cells only
            assert np.array_equal(b.boundary_faces, r.boundary_faces)
            assert np.array_equal(b.boundary_patches, r.boundary_patches)
    if kind == "2d" and fmt != "gmsh":
        assert np.array_equal(b.boundary_edges, r.boundary_edges)
    if ext in ("vtu", "xdmf", "vtk") or fmt == "gmsh":
        assert np.allclose(b.tensors, r.tensors)


def test_meshio_objects(results):
    import meshio
    m = lct.to_meshio(results["volume"])
    assert isinstance(m, meshio.Mesh)
    assert [c.type for c in m.cells] == ["tetra", "triangle"]
    assert np.array_equal(m.cell_data["medit:ref"][0], results["volume"].subdomains)
    assert np.allclose(m.cell_data["min_dihedral"][0], results["volume"].report["tet_dihedral_min"])
    assert m.point_data["metric"].shape == (len(m.points), 9)
    m2 = lct.to_meshio(results["2d"], boundary=False, quality=False, metric=False, pad_points=False)
    assert m2.points.shape[1] == 2 and len(m2.cells) == 1 and set(m2.cell_data) <= {"medit:ref", "gmsh:physical",
                                                                                     "gmsh:geometrical"}
    # a plain meshio mesh (unused vertices are dropped)
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [9, 9, 9.0]])
    b = lct.from_meshio(meshio.Mesh(pts, [("tetra", np.array([[0, 1, 2, 3]]))]))
    assert b.kind == "volume" and len(b.points) == 4
    r = lct.optimize_volume(b.points, b.tetrahedra, "uniform", target_edge_length=0.3)
    assert r.report["vertices"] > 4
    with pytest.raises(ValueError, match="no triangle and no tetrahedron"):
        lct.from_meshio(meshio.Mesh(pts, [("line", np.array([[0, 1]]))]))


def test_written_mesh_evaluated_by_lct_mesh_2(results, tmp_path):
    # the Medit file lct.write makes is read by the C++ tool, which reports the same quality
    r = results["2d"]
    path = tmp_path / "ex1.mesh"
    lct.write(path, r)
    ref = run_tool("lct_mesh_2", ["--evaluate", path, "--metric", "ex1", "--metric-scale", 1.0], tmp_path)
    q = lct.quality_2d(r.points, r.triangles, "ex1", metric_scale=1.0)
    assert_same_report(q, ref, ("vertices", "triangles", "xi", "theta", "chi", "r6", "odt_error"))
    assert q["xi"]["avg"] == pytest.approx(r.report["xi"]["avg"], rel=1e-12)
