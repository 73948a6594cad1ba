# Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
# This file is part of the LCT_mesh_optimization package for CGAL.
# SPDX-License-Identifier: GPL-3.0-or-later
"""meshio conversions (pure Python): a :class:`lct.MeshResult` to and from a ``meshio.Mesh``, so that
meshes go to and from every format meshio writes (Gmsh .msh, VTU, XDMF, Medit .mesh, ...)."""

import numpy as np

_QUALITY_2 = (("xi", "triangle_xi"), ("theta", "triangle_theta"), ("chi", "triangle_chi"))
_QUALITY_3 = (("min_dihedral", "tet_dihedral_min"), ("radius_edge", "tet_radius_edge"))
_REF_KEYS = ("medit:ref", "gmsh:physical", "gmsh:geometrical", "cell_tags", "CellEntityIds")


def _meshio():
    try:
        import meshio
    except ImportError as e:  # pragma: no cover
        raise ImportError("lct.to_meshio/from_meshio need meshio (Debian: python3-meshio)") from e
    return meshio


def to_meshio(result, *, boundary=True, quality=True, metric=True, pad_points=True):
    """A ``meshio.Mesh`` of a :class:`lct.MeshResult`.

    Cells: the triangles or tetrahedra, and with ``boundary`` the boundary edges (2D), the feature
    edges (surfaces) or the boundary faces (volumes) as a second block. Cell data: ``medit:ref``,
    ``gmsh:physical`` and ``gmsh:geometrical`` (the subdomain of each tetrahedron, the patch + 1 of
    each boundary face, 0 for triangles, 1 for edges) and, with ``quality``, the per-element values of
    the report (``xi``, ``theta``, ``chi``; ``min_dihedral``, ``radius_edge``; NaN on the second
    block). Point data, with ``metric``: ``metric``, the tensors flattened to (n, d*d) rows.
    2D points get a zero z coordinate unless ``pad_points`` is False (VTU and Gmsh want 3D points;
    Medit writes ``Dimension 2`` for 2D points).
    """
    meshio = _meshio()
    points = np.asarray(result.points, dtype=float)
    if pad_points and points.shape[1] == 2:
        points = np.hstack([points, np.zeros((len(points), 1))])
    blocks, refs = [], []
    if "tetrahedra" in result:
        main = np.asarray(result.tetrahedra, dtype=np.int64)
        blocks.append(("tetra", main))
        sub = getattr(result, "subdomains", None)
        refs.append(np.asarray(sub, dtype=np.int64) if sub is not None and len(sub) == len(main)
                    else np.ones(len(main), dtype=np.int64))
        second = getattr(result, "boundary_faces", None) if boundary else None
        if second is not None and len(second):
            blocks.append(("triangle", np.asarray(second, dtype=np.int64)))
            patches = getattr(result, "boundary_patches", None)
            refs.append(np.asarray(patches, dtype=np.int64) + 1 if patches is not None and len(patches) == len(second)
                        else np.ones(len(second), dtype=np.int64))
        qual = _QUALITY_3
    else:
        main = np.asarray(result.triangles, dtype=np.int64)
        blocks.append(("triangle", main))
        refs.append(np.zeros(len(main), dtype=np.int64))
        key = "feature_edges" if getattr(result, "kind", "") == "surface" else "boundary_edges"
        second = getattr(result, key, None) if boundary else None
        if second is not None and len(second):
            blocks.append(("line", np.asarray(second, dtype=np.int64)))
            refs.append(np.ones(len(second), dtype=np.int64))
        qual = _QUALITY_2
    cell_data = {"medit:ref": refs, "gmsh:physical": refs, "gmsh:geometrical": refs}
    report = getattr(result, "report", None)
    if quality and report:
        for name, key in qual:
            if key in report and len(report[key]) == len(main):
                cell_data[name] = [np.asarray(report[key], dtype=float)] + \
                                  [np.full(len(b[1]), np.nan) for b in blocks[1:]]
    point_data = {}
    tensors = getattr(result, "tensors", None)
    if metric and tensors is not None and len(tensors) == len(points):
        t = np.asarray(tensors, dtype=float)
        if t.shape[1:] == (2, 2):  # m11 m12 m22 (Medit .sol order; XDMF has no 2x2 attribute)
            point_data["metric"] = np.stack([t[:, 0, 0], t[:, 0, 1], t[:, 1, 1]], axis=1)
        else:
            point_data["metric"] = t.reshape(len(t), -1)
    return meshio.Mesh(points, blocks, point_data=point_data, cell_data=cell_data)


def from_meshio(mesh, *, dimension=None):
    """A :class:`lct.MeshResult` (kind ``"2d"``, ``"surface"`` or ``"volume"``) from a ``meshio.Mesh``:
    the input of :func:`lct.optimize_2d`, :func:`lct.remesh_surface` or :func:`lct.optimize_volume`.

    Tetrahedra give a volume (``subdomains`` from ``medit:ref`` / ``gmsh:physical`` when present,
    ``boundary_faces`` from the triangles); otherwise triangles give a 2D mesh when ``dimension`` is 2,
    or when it is None and the points have 2 coordinates or a zero z, else a surface (``lines``:
    ``boundary_edges`` in 2D, ``feature_edges`` on surfaces). Blocks of one cell type are
    concatenated; vertices no cell uses are dropped (indices renumbered). A ``metric`` point data
    array of (n, d*d) values comes back as ``tensors``.
    """
    from . import MeshResult, InvalidInputError
    points = np.asarray(mesh.points, dtype=float)
    if points.ndim != 2 or points.shape[1] not in (2, 3):
        raise InvalidInputError(f"from_meshio: points of shape {points.shape}")
    cells, refs = {}, {}
    for k, block in enumerate(mesh.cells):
        cells.setdefault(block.type, []).append(np.asarray(block.data, dtype=np.int64))
        ref = None
        for key in _REF_KEYS:
            if key in mesh.cell_data and k < len(mesh.cell_data[key]):
                ref = np.asarray(mesh.cell_data[key][k]).astype(np.int64).ravel()
                break
        refs.setdefault(block.type, []).append(ref if ref is not None and len(ref) == len(block.data)
                                               else None)

    def cat(t):
        return np.concatenate(cells[t]) if t in cells else None

    def cat_refs(t):
        if t not in refs or any(r is None for r in refs[t]):
            return None
        return np.concatenate(refs[t])

    tets, tris, lines = cat("tetra"), cat("triangle"), cat("line")
    used = [c for c in (tets, tris, lines) if c is not None and len(c)]
    if not used or (tets is None and tris is None):
        raise InvalidInputError("from_meshio: the mesh has no triangle and no tetrahedron")
    # drop unused vertices (Gmsh files often carry geometry points)
    keep = np.unique(np.concatenate([c.ravel() for c in used]))
    if keep.min() < 0 or keep.max() >= len(points):
        raise InvalidInputError("from_meshio: a cell has a vertex index out of range")
    renumber = np.full(len(points), -1, dtype=np.int64)
    renumber[keep] = np.arange(len(keep))
    points = points[keep]
    tensors = None
    if "metric" in mesh.point_data:
        t = np.asarray(mesh.point_data["metric"], dtype=float)[keep]
        t = t.reshape(len(t), -1)
        if t.shape[1] == 3:  # 2D: m11 m12 m22
            tensors = np.stack([t[:, 0], t[:, 1], t[:, 1], t[:, 2]], axis=1).reshape(len(t), 2, 2)
        elif t.shape[1] in (4, 9):
            d = 2 if t.shape[1] == 4 else 3
            tensors = t.reshape(len(t), d, d)
    fields = {}
    if tets is not None:
        kind = "volume"
        fields["tetrahedra"] = renumber[tets]
        sub = cat_refs("tetra")
        if sub is not None:
            fields["subdomains"] = sub
        if tris is not None:
            fields["boundary_faces"] = renumber[tris]
            patches = cat_refs("triangle")
            if patches is not None:
                fields["boundary_patches"] = patches - 1
    else:
        flat = points.shape[1] == 2 or bool(np.all(points[:, 2] == 0))
        two_d = dimension == 2 or (dimension is None and flat)
        if dimension == 2 and not flat:
            raise InvalidInputError("from_meshio: dimension=2 but the points have a non-zero z")
        kind = "2d" if two_d else "surface"
        if two_d:
            points = points[:, :2]
        fields["triangles"] = renumber[tris]
        if lines is not None:
            fields["boundary_edges" if two_d else "feature_edges"] = renumber[lines]
    if points.shape[1] == 2 and tets is not None:
        raise InvalidInputError("from_meshio: tetrahedra need 3D points")
    if tensors is not None and tensors.shape[1] == points.shape[1]:
        fields["tensors"] = tensors
    return MeshResult(kind, points=np.ascontiguousarray(points), **fields)


_GMSH4 = ("gmsh", "gmsh4", "gmsh40", "gmsh41")


def _file_format(filename, file_format):
    if file_format is not None:
        return file_format
    name = str(filename).lower()
    if name.endswith(".msh"):
        return "gmsh22"  # meshio would pick ANSYS for .msh
    if name.endswith(".mesh") or name.endswith(".meshb"):
        return "medit"
    return None  # meshio decides from the extension


def write(filename, result, file_format=None, **kwargs):
    """Writes a :class:`lct.MeshResult` with ``meshio.write``.

    The format is ``file_format`` or meshio's for the extension, except ``.msh``: Gmsh 2.2
    (``"gmsh22"``, per-element physical tags: the subdomains and boundary patches survive; meshio
    would pick ANSYS; with a boundary block the per-element quality is left out, as meshio 7
    reads such Gmsh 2.2 element data back wrongly). With Gmsh 4 (``file_format="gmsh"``) only the main cells are written (meshio
    cannot write several cell types to Gmsh 4 without geometric entities). Medit keeps the
    references only (``medit:ref``). ``boundary``, ``quality``, ``metric`` and ``pad_points`` go to
    :func:`to_meshio`, the other keyword arguments to ``meshio.write``.
    """
    meshio = _meshio()
    mine = {k: kwargs.pop(k) for k in ("boundary", "quality", "metric", "pad_points") if k in kwargs}
    fmt = _file_format(filename, file_format)
    if fmt in _GMSH4:
        mine.setdefault("boundary", False)
    if fmt == "medit":
        mine.setdefault("pad_points", False)  # Dimension 2 for 2D meshes, as lct_mesh_2 reads them
    mesh = to_meshio(result, **mine)
    if fmt == "medit":
        mesh.cell_data = {"medit:ref": mesh.cell_data["medit:ref"]}
        mesh.point_data = {}
    elif fmt == "gmsh22" and len(mesh.cells) > 1:
        # meshio 7 reads Gmsh 2.2 ElementData back wrongly with several cell types: tags only
        mesh.cell_data = {k: mesh.cell_data[k] for k in ("gmsh:physical", "gmsh:geometrical")}
    meshio.write(filename, mesh, file_format=fmt, **kwargs)


def read(filename, file_format=None, dimension=None):
    """Reads a mesh with ``meshio.read`` into a :class:`lct.MeshResult` (see :func:`from_meshio`;
    ``.msh`` files are read as Gmsh)."""
    if file_format is None and str(filename).lower().endswith(".msh"):
        file_format = "gmsh"
    return from_meshio(_meshio().read(filename, file_format=file_format), dimension=dimension)
