# Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
# This file is part of the LCT_mesh_optimization package for CGAL.
# SPDX-License-Identifier: GPL-3.0-or-later
"""lct: anisotropic simplicial meshing by locally convex triangulation (Fu, Liu, Snyder, Guo 2014).

The Python face of the header-only C++ package ``CGAL::LCT`` (LCT_mesh_optimization): the functions
below bind its public entry points (no algorithm is re-implemented here) and take and return numpy
arrays. Indices are 0-based.

Entry points
------------
``mesh_2d(loops, metric, **options)``
    ``CGAL::LCT::mesh_polygon_2``: a polygonal domain (outer loop, then holes) meshed from its boundary.
``optimize_2d(points, triangles, metric, **options)``
    ``CGAL::LCT::optimize_triangle_mesh_2``: an existing triangle mesh refined/relaxed.
``remesh_surface(vertices, faces, **options)``
    ``CGAL::Polygon_mesh_processing::anisotropic_remeshing`` with the curvature metric of the surface
    (``CGAL::LCT::Curvature_metric_field_3``), as the tool ``lct_remesh_surface`` does.
``mesh_volume(surface_vertices, surface_faces, metric, **options)``
    ``CGAL::LCT::mesh_volume_from_surface``: TetGen start mesh of a closed surface, then LCT.
``optimize_volume(points, tetrahedra, metric, **options)``
    ``CGAL::LCT::optimize_tetrahedral_mesh``.
``quality_2d``, ``quality_volume``, ``evaluate_metric``, ``box_surface``, ``metric_domain``
    The quality reports, metric evaluation, the box surface and the named metrics' domains.
``recover_hessians``, ``hessian_metrics``, ``intersect_metrics``, ``bound_metrics``, ``grade_metrics``,
``metric_complexity``, ``scale_metrics_to_complexity``, ``transfer_field``, ``transfer_metrics``
    Metrics from a solution (``CGAL/LCT/Hessian_recovery.h``, ``CGAL/LCT/Metric_operations.h``): the
    Hessians of a P1 field, the metric for a complexity or an error, metric intersection, bounds,
    gradation and complexity, and the transfer of fields and metrics to other points, for an adaptive
    loop (the metric then goes to a mesher as per-vertex tensors on the mesh). Arrays in and out,
    2D or 3D read from the shapes.
``to_meshio``, ``from_meshio``, ``read``, ``write``
    Conversion to and from ``meshio.Mesh`` (every format meshio writes: Gmsh .msh, VTU, XDMF, Medit...).

Each entry point returns a :class:`MeshResult` (arrays, ``report``: the quality report of the C++
package as a dict, ``return_code``).

Metrics
-------
``metric`` is one of

* a string: a metric of the paper, ``CGAL::LCT::paper::named_metric_2`` (``"ex1"``, ``"ex2a"``,
  ``"ex2b"``, ``"ex3"``, ``"ex4"``, ``"uniform"``) or ``named_metric_3`` (``"fig14"``, ``"fig15"``,
  ``"fig16"``, ``"fig1r"``, ``"uniform"``), times ``metric_scale``;
* a constant tensor: a (d, d) array (``CGAL::LCT::Uniform_metric_field<d>``), times ``metric_scale``;
* per-vertex tensors on a background mesh: ``(points (n, d), simplices (m, d+1), tensors (n, d, d))``
  or a :class:`BackgroundMetric` (``CGAL::LCT::Interpolated_metric_field<d>``: linear interpolation,
  the closest point's tensor outside), times ``metric_scale``;
* a Python callable ``f(points) -> tensors`` taking an (n, d) array and returning (n, d, d) tensors,
  times ``metric_scale``. The C++ core evaluates the metric at single trial points of its line
  searches (millions of queries), so the callable is never called per point: it is sampled in
  batches and the mesher runs on the interpolated samples, in ``metric_passes`` passes (default 2),
  the adaptive loop MMG users run:

  1. ``f`` is called once on the vertices of a background grid over the bounding box of the domain
     (``metric_grid`` cells along its longest side: 64 in 2D, 16 in 3D; triangles split from squares,
     tetrahedra from cubes, Kuhn's six per cube), the mesher runs with the interpolated metric
     (``mesh_2d``: ``mesh_polygon_2``; ``optimize_*``: on the input mesh; ``mesh_volume``:
     ``mesh_volume_from_surface``);
  2. each further pass calls ``f`` once on the vertices of the result, and optimises the result
     (``optimize_triangle_mesh_2`` / ``optimize_tetrahedral_mesh``, same options) with the metric
     interpolated on the result itself;
  3. finally ``f`` is called once on the vertices of the last result: the returned ``tensors`` and
     the ``report`` are from these exact values.

  So ``f`` is called ``metric_passes + 1`` times, each time with a whole array of points.
  Every batch is checked like any metric (``CGAL::LCT::internal::check_spd``): a wrong shape, a
  NaN or a non symmetric positive definite tensor raises ``ValueError`` naming the point.
  ``time_limit`` applies to each pass. In 3D the passes after the first slide the boundary
  vertices on the previous result's boundary (within ``geometric_tolerance``).

Errors
------
Bad input (array shapes, indices, inverted or degenerate elements, non-SPD or NaN metric tensors,
bad option values, open or self-intersecting boundaries) raises :class:`InvalidInputError`, a
``ValueError`` carrying the C++ message (``CGAL::LCT::Invalid_input_error``; ``FileFormatError`` for
``File_format_error``); an unknown keyword raises ``TypeError``; an internal failure of the C++ code
raises ``RuntimeError``. Ctrl-C stops a run between two outer iterations (``KeyboardInterrupt``).
"""

import math
import numbers

import numpy as np

from . import _lct
from ._lct import InvalidInputError, FileFormatError

__version__ = _lct.__version__
cgal_version = _lct.cgal_version

__all__ = [
    "mesh_2d", "optimize_2d", "remesh_surface", "mesh_volume", "optimize_volume",
    "quality_2d", "quality_volume", "evaluate_metric", "metric_domain", "box_surface",
    "recover_hessians", "hessian_metrics", "intersect_metrics", "bound_metrics", "grade_metrics",
    "metric_complexity", "scale_metrics_to_complexity", "transfer_field", "transfer_metrics",
    "to_meshio", "from_meshio", "read", "write",
    "MeshResult", "BackgroundMetric", "InvalidInputError", "FileFormatError",
    "OPTIONS_2D", "OPTIONS_SURFACE", "OPTIONS_VOLUME",
]

# ---------------------------------------------------------------------------------------------
# options: the C++ named parameters with the C++ defaults (options_from_np in
# lct_optimize_mesh_2.h, remesh_surface_impl in anisotropic_remeshing.h, volume_options_from_np
# in lct_optimize_mesh_3.h)

_COMMON = {
    "time_limit": 0.0,             # maximum_running_time, seconds, 0 = none
    "number_of_iterations": 0,     # max_iteration_number, outer iterations, 0 = automatic
    "convergence": 0.02,           # relaxation stops when the largest metric moves average below it
    "freeze_bound": 0.01,          # a vertex whose metric move is below it is frozen
    "do_freeze": True,
    "target_edge_length": 1.0,     # L, metric units
    "edge_length_ratio": 1.3,      # beta: split above beta L, collapse below L / beta
    "relaxation_only": False,      # no split or collapse: the vertex count is kept
    "quality_guard": 0.3,          # smallest metric quality xi a move may create (0: plain descent)
    "flip_area_floor": 1e-8,       # relative to the bounding box
    "number_of_vertices": 0,       # > 0: the metric is scaled to get about this many vertices
}

#: keyword options of ``mesh_2d`` and ``optimize_2d`` and their defaults
OPTIONS_2D = dict(_COMMON, valence_flip_tolerance=1.0, min_quality_target=0.7,
                  number_of_threads=1)  # 1: sequential; >= 2 (0: every core): the parallel schedule
#: keyword options of ``remesh_surface`` and their defaults (``geometric_tolerance`` None: 1e-4,
#: or 0 with ``number_of_vertices``, as ``lct_remesh_surface``)
OPTIONS_SURFACE = dict(OPTIONS_2D, feature_angle=60.0, geometric_tolerance=None, smoothing=2)
#: keyword options of ``mesh_volume`` and ``optimize_volume`` and their defaults
OPTIONS_VOLUME = dict(_COMMON, target_edge_length=1.07, edge_length_ratio=1.5, quality_guard=0.1,
                      sliver_bound=15.0, feature_angle=60.0, geometric_tolerance=3e-3)

# other spellings: CGAL's names and the command-line tools'
_ALIASES = {
    "maximum_running_time": "time_limit",
    "max_iteration_number": "number_of_iterations",
    "iterations": "number_of_iterations",
    "vertices_target": "number_of_vertices",
    "tolerance": "geometric_tolerance",
}

# options of the Python layer, for the functions that take a metric
_METRIC_OPTIONS = {"metric_scale": 1.0, "metric_passes": 2, "metric_grid": None, "callback": None}


def _resolve_options(func, table, options, extra=None):
    """the complete option dict: defaults overridden by `options`; TypeError on unknown keywords"""
    allowed = dict(table)
    if extra:
        allowed.update(extra)
    out = dict(allowed)
    given = {}
    for key, value in options.items():
        name = _ALIASES.get(key, key)
        if name not in allowed:
            raise TypeError(f"{func}() got an unexpected keyword argument '{key}'")
        if name in given:
            raise TypeError(f"{func}() got '{given[name]}' and '{key}' for the same option '{name}'")
        given[name] = key
        default = allowed[name]
        out[name] = _convert_option(func, key, value, default)
    return out


_NONE_DEFAULT_TYPES = {"metric_grid": int, "geometric_tolerance": float}


def _convert_option(func, key, value, default):
    if key == "callback":
        if value is not None and not callable(value):
            raise TypeError(f"{func}(): callback must be callable or None")
        return value
    kind = type(default) if default is not None else _NONE_DEFAULT_TYPES[_ALIASES.get(key, key)]
    if value is None:
        if default is None:
            return None
        raise TypeError(f"{func}(): {key} cannot be None")
    if kind is bool:
        if not isinstance(value, (bool, np.bool_)):
            raise TypeError(f"{func}(): {key} must be a bool, got {value!r}")
        return bool(value)
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{func}(): {key} must be a number, got {value!r}")
    if kind is int:
        if not float(value).is_integer():
            raise TypeError(f"{func}(): {key} must be an integer, got {value!r}")
        return int(value)
    return float(value)


def _cxx_options(opts, table):
    """the options the C++ binding reads (the table's keys)"""
    return {k: opts[k] for k in table}


# ---------------------------------------------------------------------------------------------
# results


class MeshResult:
    """The result of an entry point (or of :func:`from_meshio`).

    Attributes (those that apply): ``points`` (n, d); ``triangles`` (m, 3) or ``tetrahedra`` (m, 4);
    ``boundary_edges`` (2D: the boundary and constrained edges), ``feature_edges`` (surfaces),
    ``boundary_faces``, ``boundary_patches``, ``subdomains``, ``dimensions`` (volumes);
    ``tensors`` (n, d, d): the metric at the vertices; ``report``: the C++ quality report
    (``Quality_report_2``, ``Quality_report_surface`` or ``Quality_report_3``) as a dict, per-element
    values as arrays (``triangle_xi``, ``triangle_theta``, ``triangle_chi``; ``tet_dihedral_min``,
    ``tet_radius_edge``); ``report_json``: the C++ ``to_json()`` text; ``return_code`` and
    ``return_code_name`` (``CGAL::Mesh_optimization_return_code``); ``seconds``; for a callable
    metric ``metric_evaluations`` (calls of the callable) and ``metric_points`` (points per call).
    Also readable as ``result["points"]``.
    """

    def __init__(self, kind, **fields):
        self.kind = kind  # "2d", "surface" or "volume"
        self.__dict__.update(fields)

    def __getitem__(self, key):
        try:
            return self.__dict__[key]
        except KeyError:
            raise KeyError(key) from None

    def __contains__(self, key):
        return key in self.__dict__

    def keys(self):
        return [k for k in self.__dict__]

    @property
    def cells(self):
        """the main cells: triangles or tetrahedra"""
        return self.tetrahedra if "tetrahedra" in self.__dict__ else self.triangles

    def __repr__(self):
        parts = [f"kind={self.kind!r}", f"points={getattr(self, 'points', np.empty((0, 0))).shape}"]
        for k in ("triangles", "tetrahedra"):
            if k in self.__dict__:
                parts.append(f"{k}={self.__dict__[k].shape}")
        if "return_code_name" in self.__dict__:
            parts.append(f"return_code={self.return_code_name}")
        return "MeshResult(" + ", ".join(parts) + ")"


class BackgroundMetric:
    """Per-vertex tensors on a background mesh (``CGAL::LCT::Interpolated_metric_field<d>``):
    ``points`` (n, d), ``simplices`` (m, d+1) triangles or tetrahedra, ``tensors`` (n, d, d)."""

    def __init__(self, points, simplices, tensors):
        self.points = points
        self.simplices = simplices
        self.tensors = tensors

    def __iter__(self):
        return iter((self.points, self.simplices, self.tensors))


# ---------------------------------------------------------------------------------------------
# arrays


def _float_array(a, name, cols=None):
    try:
        arr = np.array(a, dtype=float, copy=True)
    except (TypeError, ValueError) as e:
        raise InvalidInputError(f"{name}: not an array of numbers ({e})") from None
    if cols is not None and (arr.ndim != 2 or arr.shape[1] != cols):
        raise InvalidInputError(f"{name}: expected an (n, {cols}) array, got shape {arr.shape}")
    return np.ascontiguousarray(arr)


def _index_array(a, name, cols, allow_none=False):
    if a is None:
        if allow_none:
            return None
        raise InvalidInputError(f"{name}: missing")
    try:
        arr = np.asarray(a)
    except (TypeError, ValueError) as e:
        raise InvalidInputError(f"{name}: not an array of indices ({e})") from None
    if arr.size == 0 and cols is not None:
        return np.zeros((0, cols), dtype=np.int64)
    if arr.dtype.kind == "f":
        if not np.all(np.isfinite(arr)) or not np.all(arr == np.round(arr)):
            raise InvalidInputError(f"{name}: indices must be integers")
    elif arr.dtype.kind not in "iu":
        raise InvalidInputError(f"{name}: indices must be integers, got dtype {arr.dtype}")
    arr = np.ascontiguousarray(arr, dtype=np.int64)
    if cols is not None and (arr.ndim != 2 or arr.shape[1] != cols):
        raise InvalidInputError(f"{name}: expected an (m, {cols}) array, got shape {arr.shape}")
    if cols is None and arr.ndim != 1:
        raise InvalidInputError(f"{name}: expected a 1D array, got shape {arr.shape}")
    return arr


def _tensor_array(a, name, d):
    arr = _float_array(a, name)
    if arr.ndim != 3 or arr.shape[1:] != (d, d):
        raise InvalidInputError(f"{name}: expected an (n, {d}, {d}) array, got shape {arr.shape}")
    return arr


# ---------------------------------------------------------------------------------------------
# metrics


def _metric_spec(metric, d):
    """("named", name) | ("tensor", M) | ("background", P, S, T) | ("callable", f)"""
    if isinstance(metric, str):
        return ("named", metric)
    if isinstance(metric, BackgroundMetric):
        metric = tuple(metric)
    if callable(metric) and not isinstance(metric, np.ndarray):
        return ("callable", metric)
    if isinstance(metric, (tuple, list)) and len(metric) == 3:
        try:
            M = np.asarray(metric, dtype=float)
        except (TypeError, ValueError):
            M = None
        if M is None or M.shape != (d, d):
            P = _float_array(metric[0], "metric points", d)
            S = _index_array(metric[1], "metric simplices", d + 1)
            T = _tensor_array(metric[2], "metric tensors", d)
            return ("background", P, S, T)
    try:
        M = np.asarray(metric, dtype=float)
    except (TypeError, ValueError):
        M = None
    if M is None or M.dtype == object:
        raise TypeError("metric: expected a name, a (d, d) tensor, (points, simplices, tensors) or a callable, "
                        f"got {type(metric).__name__}")
    if M.shape != (d, d):
        raise InvalidInputError(f"metric: a constant tensor must be a ({d}, {d}) array, got shape {M.shape}")
    return ("tensor", np.ascontiguousarray(M))


def _check_scale(scale):
    if not (isinstance(scale, numbers.Real) and math.isfinite(scale) and scale > 0):
        raise InvalidInputError(f"metric_scale must be positive and finite, got {scale!r}")
    return float(scale)


class _Sampler:
    """a Python metric callable, called in batches and checked as the C++ package checks metrics"""

    def __init__(self, f, d):
        self.f = f
        self.d = d
        self.calls = 0
        self.points = []

    def __call__(self, points):
        pts = np.ascontiguousarray(points, dtype=float)
        n, d = pts.shape[0], self.d
        self.calls += 1
        self.points.append(n)
        out = self.f(pts.copy())
        try:
            T = np.asarray(out, dtype=float)
        except (TypeError, ValueError) as e:
            raise InvalidInputError(f"metric callable: its value is not an array of numbers ({e})") from None
        if T.shape != (n, d, d):
            raise InvalidInputError(f"metric callable: returned an array of shape {T.shape} for {n} points, "
                                    f"expected ({n}, {d}, {d})")
        T = np.ascontiguousarray(T)
        (_lct.check_tensors_2 if d == 2 else _lct.check_tensors_3)(pts, T, "metric callable")
        return T


def _grid(lo, hi, cells, d):
    """a structured simplicial mesh of the box [lo, hi]: `cells` cells along the longest side"""
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    ext = hi - lo
    if not np.all(np.isfinite(ext)) or not np.all(ext > 0):
        # a flat box (degenerate domain): let the C++ entry point report it; pad to sample anyway
        ext = np.where(ext > 0, ext, max(float(np.max(ext)), 1.0))
        hi = lo + ext
    n = [max(1, int(round(cells * e / float(np.max(ext))))) for e in ext]
    axes = [np.linspace(lo[k], hi[k], n[k] + 1) for k in range(d)]
    mesh = np.meshgrid(*axes, indexing="ij")
    pts = np.stack([m.ravel(order="F") for m in mesh], axis=1)  # x fastest

    def vid(*ijk):
        i = ijk[0]
        stride = 1
        idx = np.zeros_like(i)
        for k in range(d):
            idx = idx + ijk[k] * stride
            stride *= n[k] + 1
        return idx

    if d == 2:
        i, j = np.meshgrid(np.arange(n[0]), np.arange(n[1]), indexing="ij")
        i, j = i.ravel(), j.ravel()
        a, b, c, e = vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)
        simp = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, e], 1)])
    else:
        i, j, k = np.meshgrid(np.arange(n[0]), np.arange(n[1]), np.arange(n[2]), indexing="ij")
        base = np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1)
        unit = np.eye(3, dtype=np.int64)
        tets = []
        for perm in ((0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)):
            c0 = base
            c1 = c0 + unit[perm[0]]
            c2 = c1 + unit[perm[1]]
            c3 = c2 + unit[perm[2]]
            tets.append(np.stack([vid(*c.T) for c in (c0, c1, c2, c3)], axis=1))
        simp = np.concatenate(tets)
    return np.ascontiguousarray(pts), np.ascontiguousarray(simp, dtype=np.int64)


def _prepare_metric(metric, d, opts):
    """(spec, scale, sampler or None)"""
    scale = _check_scale(opts["metric_scale"])
    spec = _metric_spec(metric, d)
    passes = opts["metric_passes"]
    if passes < 1:
        raise InvalidInputError("metric_passes must be >= 1")
    grid = opts["metric_grid"]
    if grid is not None and grid < 1:
        raise InvalidInputError("metric_grid must be >= 1")
    if spec[0] == "callable":
        return spec, scale, _Sampler(spec[1], d)
    return spec, scale, None


def _bbox(points):
    p = np.asarray(points, dtype=float)
    if p.size == 0 or not np.all(np.isfinite(p)):
        raise InvalidInputError("the domain has no finite vertex")
    return p.min(axis=0), p.max(axis=0)


def _background_from_grid(sampler, lo, hi, d, grid):
    cells = grid if grid is not None else (64 if d == 2 else 16)
    P, S = _grid(lo, hi, cells, d)
    return ("background", P, S, sampler(P))


def _finish_callable(res, sampler, scale, d, quality):
    """the last batch: tensors and report from the callable's exact values at the result's vertices"""
    cells = res.triangles if d == 2 else res.tetrahedra
    T = sampler(res.points)
    spec = ("background", res.points, cells, T)
    res.report = quality(spec)
    res.tensors = scale * T
    res.metric_evaluations = sampler.calls
    res.metric_points = list(sampler.points)
    return res


# ---------------------------------------------------------------------------------------------
# 2D


def _result_2d(d, tensors):
    r = MeshResult("2d", **d)
    r.tensors = tensors
    return r


def _loops(loops, spec, scale):
    if loops is None:
        if spec[0] == "callable":
            raise InvalidInputError("mesh_2d: give the boundary loops (a callable metric has no domain)")
        lo, hi, _ = _lct.metric_domain_2(spec, scale)
        return [np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])]
    if isinstance(loops, np.ndarray) and loops.ndim == 2:
        loops = [loops]
    if not isinstance(loops, (list, tuple)) or len(loops) == 0:
        raise InvalidInputError("loops: expected a list of (n, 2) arrays (outer boundary first, then holes)")
    try:
        arr = np.asarray(loops, dtype=float)
        if arr.ndim == 2 and arr.shape[1] == 2:  # a single loop given as a list of points
            loops = [arr]
    except (TypeError, ValueError):
        pass
    return [_float_array(l, f"loop {k}", 2) for k, l in enumerate(loops)]


def mesh_2d(loops, metric, **options):
    """Meshes a polygonal domain for ``metric`` (``CGAL::LCT::mesh_polygon_2``).

    ``loops``: a list of (n, 2) arrays, the outer boundary first, then the holes (any orientation);
    ``None`` for a named or constant metric: its domain (``"ex1"``: [-5.5, 5.5]^2, a tensor: [0, 1]^2),
    as ``lct_mesh_2`` without ``--box``. The boundary segments are split to metric length about the
    target edge length, their vertices triangulated (constrained Delaunay), then the LCT loop
    refines and relaxes the mesh. ``metric``: see the module documentation.

    Options (C++ named parameters, with the C++ defaults, ``OPTIONS_2D``): ``time_limit`` (0, alias
    ``maximum_running_time``), ``number_of_iterations`` (0, alias ``max_iteration_number``),
    ``convergence`` (0.02), ``freeze_bound`` (0.01), ``do_freeze`` (True), ``target_edge_length`` (1),
    ``edge_length_ratio`` (1.3), ``relaxation_only`` (False), ``quality_guard`` (0.3),
    ``flip_area_floor`` (1e-8), ``number_of_vertices`` (0), ``valence_flip_tolerance`` (1),
    ``min_quality_target`` (0.7), ``number_of_threads`` (1; 2 or more, or 0 for every core: the
    parallel schedule, one mesh for any thread count); and ``metric_scale`` (1), ``metric_passes`` (2) and
    ``metric_grid`` (64) for callables, ``callback`` (called with a dict after each outer iteration).

    Returns a :class:`MeshResult`: ``points`` (n, 2), ``triangles`` (m, 3, counter-clockwise),
    ``boundary_edges`` (k, 2), ``tensors`` (n, 2, 2), ``report`` (``Quality_report_2``: ``xi``,
    ``theta``, ``chi`` statistics, ``r6``, ``lct_energy``, ``odt_error`` for a Hessian metric...).
    """
    opts = _resolve_options("mesh_2d", OPTIONS_2D, options, _METRIC_OPTIONS)
    spec, scale, sampler = _prepare_metric(metric, 2, opts)
    loops = _loops(loops, spec, scale)
    cxx = _cxx_options(opts, OPTIONS_2D)
    cb = opts["callback"]
    if sampler is None:
        d = _lct.mesh_2d(loops, spec, scale, cxx, cb)
        return _result_2d(d, _lct.evaluate_metric_2(spec, scale, d["points"]))
    lo, hi = _bbox(np.concatenate(loops))
    d = _lct.mesh_2d(loops, _background_from_grid(sampler, lo, hi, 2, opts["metric_grid"]), scale, cxx, cb)
    for _ in range(opts["metric_passes"] - 1):
        bg = ("background", d["points"], d["triangles"], sampler(d["points"]))
        d = _lct.optimize_2d(d["points"], d["triangles"], d["boundary_edges"], None, bg, scale, cxx, cb)
    res = _result_2d(d, None)
    return _finish_callable(res, sampler, scale, 2, lambda s: _lct.quality_2d(res.points, res.triangles, s, scale))


def optimize_2d(points, triangles, metric, *, constrained_edges=None, corners=None, **options):
    """Optimises a triangle mesh for ``metric`` (``CGAL::LCT::optimize_triangle_mesh_2``).

    ``points`` (n, 2), ``triangles`` (m, 3) of either consistent orientation. Boundary edges and
    ``constrained_edges`` (k, 2) are kept; vertices on a straight chain of them slide along it, the
    others and ``corners`` (vertex indices) are fixed. With ``relaxation_only=True`` the vertex count
    is kept (pure relaxation). Options and result: as :func:`mesh_2d` (``boundary_edges``: the
    boundary and constrained edges of the result). Inverted or degenerate triangles, non-manifold
    vertices, unused vertices and indices out of range raise ``ValueError``.
    """
    opts = _resolve_options("optimize_2d", OPTIONS_2D, options, _METRIC_OPTIONS)
    spec, scale, sampler = _prepare_metric(metric, 2, opts)
    P = _float_array(points, "points", 2)
    T = _index_array(triangles, "triangles", 3)
    C = _index_array(constrained_edges, "constrained_edges", 2, allow_none=True)
    K = _index_array(corners, "corners", None, allow_none=True)
    cxx = _cxx_options(opts, OPTIONS_2D)
    cb = opts["callback"]
    if sampler is None:
        d = _lct.optimize_2d(P, T, C, K, spec, scale, cxx, cb)
        return _result_2d(d, _lct.evaluate_metric_2(spec, scale, d["points"]))
    lo, hi = _bbox(P)
    d = _lct.optimize_2d(P, T, C, K, _background_from_grid(sampler, lo, hi, 2, opts["metric_grid"]), scale, cxx, cb)
    for _ in range(opts["metric_passes"] - 1):
        bg = ("background", d["points"], d["triangles"], sampler(d["points"]))
        d = _lct.optimize_2d(d["points"], d["triangles"], d["boundary_edges"], None, bg, scale, cxx, cb)
    res = _result_2d(d, None)
    return _finish_callable(res, sampler, scale, 2, lambda s: _lct.quality_2d(res.points, res.triangles, s, scale))


def quality_2d(points, triangles, metric, *, metric_scale=1.0):
    """The quality report of a triangle mesh under ``metric`` (``CGAL::LCT::compute_quality_report_2``,
    as ``lct_mesh_2 --evaluate``; with a Hessian paper metric, the ODT error too). A callable is
    called once, at the vertices."""
    scale = _check_scale(metric_scale)
    spec = _metric_spec(metric, 2)
    P = _float_array(points, "points", 2)
    T = _index_array(triangles, "triangles", 3)
    if spec[0] == "callable":
        spec = ("background", P, T, _Sampler(spec[1], 2)(P))
    return _lct.quality_2d(P, T, spec, scale)


# ---------------------------------------------------------------------------------------------
# surfaces


def remesh_surface(vertices, faces, *, initial=None, **options):
    """Anisotropic remeshing of a triangle surface (``CGAL::Polygon_mesh_processing::anisotropic_remeshing``)
    with the curvature metric of the surface (``CGAL::LCT::Curvature_metric_field_3``: Rusinkiewicz
    tensors, ``smoothing`` one-ring passes, floored at 1e-4), what ``lct_remesh_surface --reference``
    does: feature edges (dihedral angle at least ``feature_angle`` degrees, and the border) are kept
    as chains along which vertices slide, every vertex is projected onto the input surface.

    ``vertices`` (n, 3), ``faces`` (m, 3): a consistently oriented triangle surface, the reference
    (and the start mesh unless ``initial=(vertices, faces)`` is given).
    Options (``OPTIONS_SURFACE``): ``number_of_vertices`` (0, alias ``vertices_target``: below the
    start mesh's count it is simplified first, above it the metric is scaled), ``feature_angle`` (60;
    0: none), ``geometric_tolerance`` (alias ``tolerance``, relative to the bounding-box diagonal;
    default 1e-4, or 0 = none with ``number_of_vertices``), ``smoothing`` (2), and those of
    :func:`mesh_2d` except the metric ones (``callback`` too).

    Returns a :class:`MeshResult`: ``points``, ``triangles``, ``feature_edges`` (k, 2), ``tensors``
    (the curvature metric at the vertices), ``report`` (``Quality_report_surface``: ``xi``, ``theta``,
    ``chi``, ``r6``, ``hausdorff`` relative to the diagonal...).
    """
    opts = _resolve_options("remesh_surface", OPTIONS_SURFACE, options, {"callback": None})
    if opts["geometric_tolerance"] is None:
        opts["geometric_tolerance"] = 0.0 if opts["number_of_vertices"] > 0 else 1e-4
    P = _float_array(vertices, "vertices", 3)
    F = _index_array(faces, "faces", 3)
    IP = IF = None
    if initial is not None:
        if not isinstance(initial, (tuple, list)) or len(initial) != 2:
            raise InvalidInputError("initial: expected (vertices, faces)")
        IP = _float_array(initial[0], "initial vertices", 3)
        IF = _index_array(initial[1], "initial faces", 3)
    d = _lct.remesh_surface(P, F, IP, IF, _cxx_options(opts, OPTIONS_SURFACE), opts["callback"])
    return MeshResult("surface", **d)


# ---------------------------------------------------------------------------------------------
# volumes


def _result_3d(d):
    return MeshResult("volume", **d)


def box_surface(lo, hi, n=2):
    """The surface of the box [lo, hi] (3 coordinates each), ``n`` segments per box edge, oriented
    outwards (``CGAL::LCT::box_surface``; the domain of ``lct_mesh_3 --box``). Returns (vertices, faces)."""
    return _lct.box_surface(_float_array(lo, "lo").ravel(), _float_array(hi, "hi").ravel(), int(n))


def metric_domain(metric, dimension, *, metric_scale=1.0):
    """(lo, hi, is_ball) of a metric's domain: a named metric's box (the paper's; ``"fig16"``: the
    unit ball), [0, 1]^d for a constant tensor, the background mesh's bounding box."""
    spec = _metric_spec(metric, dimension)
    if spec[0] == "callable":
        raise InvalidInputError("a callable metric has no domain")
    scale = _check_scale(metric_scale)
    return (_lct.metric_domain_2 if dimension == 2 else _lct.metric_domain_3)(spec, scale)


def mesh_volume(surface_vertices, surface_faces, metric, **options):
    """Meshes the volume bounded by a closed, consistently oriented triangle surface
    (``CGAL::LCT::mesh_volume_from_surface``): TetGen tetrahedralises it with its vertices only,
    then the mesh is refined and relaxed, then the sliver pass. With ``surface_vertices`` and
    ``surface_faces`` None and a named or constant metric, the surface of its box (``box_surface``
    with 2 segments per edge, as ``lct_mesh_3`` without ``--surface``).

    Options (``OPTIONS_VOLUME``, the C++ defaults): ``time_limit``, ``number_of_iterations``,
    ``convergence``, ``freeze_bound``, ``do_freeze``, ``target_edge_length`` (1.07),
    ``edge_length_ratio`` (1.5), ``relaxation_only`` (False), ``quality_guard`` (0.1),
    ``flip_area_floor``, ``number_of_vertices`` (0), ``sliver_bound`` (15 degrees, 0: no sliver pass),
    ``feature_angle`` (60), ``geometric_tolerance`` (3e-3, alias ``tolerance``); ``metric_scale``,
    ``metric_passes`` and ``metric_grid`` (16) for callables, ``callback``.

    Returns a :class:`MeshResult`: ``points`` (n, 3), ``tetrahedra`` (m, 4), ``subdomains`` (m,),
    ``boundary_faces`` (outwards), ``boundary_patches``, ``tensors``, ``dimensions`` (3 interior, 2 on
    the boundary, 1 on a feature curve, 0 corner), ``report`` (``Quality_report_3``: metric dihedral
    angles, radius-edge ratios, slivers, edge lengths), ``statistics``.
    """
    opts = _resolve_options("mesh_volume", OPTIONS_VOLUME, options, _METRIC_OPTIONS)
    spec, scale, sampler = _prepare_metric(metric, 3, opts)
    if surface_vertices is None and surface_faces is None:
        if sampler is not None:
            raise InvalidInputError("mesh_volume: give the surface (a callable metric has no domain)")
        lo, hi, ball = _lct.metric_domain_3(spec, scale)
        if ball:
            raise InvalidInputError(f"metric {spec[1]} is defined on the unit ball: give its surface")
        surface_vertices, surface_faces = _lct.box_surface(np.array(lo), np.array(hi), 2)
    P = _float_array(surface_vertices, "surface_vertices", 3)
    F = _index_array(surface_faces, "surface_faces", 3)
    cxx = _cxx_options(opts, OPTIONS_VOLUME)
    cb = opts["callback"]
    sb = opts["sliver_bound"] if opts["sliver_bound"] > 0 else 15.0
    if sampler is None:
        return _result_3d(_lct.mesh_volume(P, F, spec, scale, cxx, cb))
    lo, hi = _bbox(P)
    d = _lct.mesh_volume(P, F, _background_from_grid(sampler, lo, hi, 3, opts["metric_grid"]), scale, cxx, cb)
    for _ in range(opts["metric_passes"] - 1):
        bg = ("background", d["points"], d["tetrahedra"], sampler(d["points"]))
        d = _lct.optimize_volume(d["points"], d["tetrahedra"], d["subdomains"], bg, scale, cxx, cb)
    res = _result_3d(d)
    return _finish_callable(res, sampler, scale, 3, lambda s: _lct.quality_3d(res.points, res.tetrahedra, s, scale, sb))


def optimize_volume(points, tetrahedra, metric, *, subdomains=None, **options):
    """Optimises a tetrahedral mesh (``CGAL::LCT::optimize_tetrahedral_mesh``): boundary vertices slide
    on the mesh's boundary, vertices on its sharp edges along them, corners are fixed; with several
    ``subdomains`` (one integer per tetrahedron) the interfaces are kept. ``relaxation_only=True``
    keeps the vertex count (the paper's "MMG3D-LCT" mode). Options and result: as :func:`mesh_volume`.
    Inverted or degenerate tetrahedra, non-manifold faces and indices out of range raise ``ValueError``.
    """
    opts = _resolve_options("optimize_volume", OPTIONS_VOLUME, options, _METRIC_OPTIONS)
    spec, scale, sampler = _prepare_metric(metric, 3, opts)
    P = _float_array(points, "points", 3)
    T = _index_array(tetrahedra, "tetrahedra", 4)
    S = _index_array(subdomains, "subdomains", None, allow_none=True)
    cxx = _cxx_options(opts, OPTIONS_VOLUME)
    cb = opts["callback"]
    sb = opts["sliver_bound"] if opts["sliver_bound"] > 0 else 15.0
    if sampler is None:
        return _result_3d(_lct.optimize_volume(P, T, S, spec, scale, cxx, cb))
    lo, hi = _bbox(P)
    d = _lct.optimize_volume(P, T, S, _background_from_grid(sampler, lo, hi, 3, opts["metric_grid"]), scale, cxx, cb)
    for _ in range(opts["metric_passes"] - 1):
        bg = ("background", d["points"], d["tetrahedra"], sampler(d["points"]))
        d = _lct.optimize_volume(d["points"], d["tetrahedra"], d["subdomains"], bg, scale, cxx, cb)
    res = _result_3d(d)
    return _finish_callable(res, sampler, scale, 3, lambda s: _lct.quality_3d(res.points, res.tetrahedra, s, scale, sb))


def quality_volume(points, tetrahedra, metric, *, metric_scale=1.0, sliver_bound=15.0):
    """The quality report of a tetrahedral mesh under ``metric`` (``CGAL::LCT::compute_quality_report_3``).
    A callable is called once, at the vertices."""
    scale = _check_scale(metric_scale)
    spec = _metric_spec(metric, 3)
    P = _float_array(points, "points", 3)
    T = _index_array(tetrahedra, "tetrahedra", 4)
    if spec[0] == "callable":
        spec = ("background", P, T, _Sampler(spec[1], 3)(P))
    return _lct.quality_3d(P, T, spec, scale, float(sliver_bound))


def evaluate_metric(metric, points, *, metric_scale=1.0):
    """The tensors (n, d, d) of ``metric`` at ``points`` (n, d), d = 2 or 3, times ``metric_scale``
    (a callable: called once, checked)."""
    P = _float_array(points, "points")
    if P.ndim != 2 or P.shape[1] not in (2, 3):
        raise InvalidInputError(f"points: expected an (n, 2) or (n, 3) array, got shape {P.shape}")
    d = P.shape[1]
    scale = _check_scale(metric_scale)
    spec = _metric_spec(metric, d)
    if spec[0] == "callable":
        return scale * _Sampler(spec[1], d)(P)
    return (_lct.evaluate_metric_2 if d == 2 else _lct.evaluate_metric_3)(spec, scale, P)


# ---------------------------------------------------------------------------------------------
# metrics from a solution (CGAL/LCT/Hessian_recovery.h, CGAL/LCT/Metric_operations.h): the
# dimension is read from the shapes, 2D (points (n, 2), triangles), 3D (points (n, 3),
# tetrahedra) and, for the Hessians and their metrics, triangle surfaces (points (n, 3), triangles)


def _simplex_array(a, name):
    """an (m, k) array of vertex indices, k read from the array"""
    if a is None:
        raise InvalidInputError(f"{name}: missing")
    try:
        arr = np.asarray(a)
    except (TypeError, ValueError) as e:
        raise InvalidInputError(f"{name}: not an array of indices ({e})") from None
    if arr.ndim != 2:
        raise InvalidInputError(f"{name}: expected an (m, 3) or (m, 4) array of vertex indices, got shape {arr.shape}")
    return _index_array(arr, name, arr.shape[1])


def _mesh(func, points, simplices, surface=False):
    """(points, simplices, kind): kind 2, 3 or "surface" (only where `surface`), from the shapes"""
    P = _float_array(points, "points")
    S = _simplex_array(simplices, "simplices")
    if P.ndim == 2:
        if P.shape[1] == 2 and S.shape[1] == 3:
            return P, S, 2
        if P.shape[1] == 3 and S.shape[1] == 4:
            return P, S, 3
        if P.shape[1] == 3 and S.shape[1] == 3 and surface:
            return P, S, "surface"
    expected = "points (n, 2) with triangles (m, 3), or points (n, 3) with tetrahedra (m, 4)"
    if surface:
        expected += " or with surface triangles (m, 3)"
    elif P.ndim == 2 and P.shape[1] == 3 and S.shape[1] == 3:
        expected += f" ({func} has no triangle-surface form)"
    raise InvalidInputError(f"{func}: points of shape {P.shape} and simplices of shape {S.shape} do not match: "
                            f"expected {expected}")


def _value_array(a, name):
    arr = _float_array(a, name)
    if arr.ndim != 1:
        raise InvalidInputError(f"{name}: expected an (n,) array, got shape {arr.shape}")
    return arr


def _metric_stack(a, name):
    """(tensors (n, d, d), given as a single (d, d) tensor), d = 2 or 3"""
    arr = _float_array(a, name)
    single = arr.ndim == 2
    T = arr[None] if single else arr
    if T.ndim != 3 or T.shape[1] != T.shape[2] or T.shape[1] not in (2, 3):
        raise InvalidInputError(f"{name}: expected a (d, d) tensor or an (n, d, d) array, d = 2 or 3, "
                                f"got shape {arr.shape}")
    return np.ascontiguousarray(T), single


def _number(func, key, value, allow_none=True):
    """a float, or None where allowed (not given); TypeError otherwise"""
    if value is None and allow_none:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{func}(): {key} must be a number{' or None' if allow_none else ''}, got {value!r}")
    return float(value)


def _bounds(func, hmin, hmax, max_anisotropy, gradation):
    """the size bounds and the gradation, None where not given (the C++ defaults then apply)"""
    return {"hmin": _number(func, "hmin", hmin), "hmax": _number(func, "hmax", hmax),
            "max_anisotropy": _number(func, "max_anisotropy", max_anisotropy),
            "gradation": _number(func, "gradation", gradation)}


def _pick(kind, two, three, surface=None):
    return {2: two, 3: three, "surface": surface}[kind]


def recover_hessians(points, simplices, values):
    """The Hessian of a P1 field at every vertex (``CGAL::LCT::recover_hessians<d>``): least-squares
    cubic fits on vertex patches, exact on quadratics, second order on smooth fields.

    ``points`` (n, 2) with triangles (m, 3), or (n, 3) with tetrahedra (m, 4); ``values`` (n,), one per
    vertex. Returns (n, d, d) symmetric tensors (0 at vertices in no simplex). On a triangle surface
    (points (n, 3) with triangles (m, 3)): ``CGAL::LCT::recover_surface_hessians``, the (n, 3, 3)
    tangential Hessians, zero along the vertex normals.

    Raises ``ValueError`` on mismatched shapes, an empty mesh, an index out of range, a NaN or
    infinite point or value, or a vertex patch too degenerate to determine a quadratic.
    """
    P, S, kind = _mesh("recover_hessians", points, simplices, surface=True)
    u = _value_array(values, "values")
    return _pick(kind, _lct.recover_hessians_2, _lct.recover_hessians_3, _lct.recover_surface_hessians)(P, S, u)


def hessian_metrics(points, simplices, hessians, *, complexity=None, error=None, norm=2, hmin=None, hmax=None,
                    max_anisotropy=None, gradation=None):
    """The metric (n, d, d) at the vertices from recovered Hessians (``CGAL::LCT::hessian_metrics<d>``;
    on a triangle surface ``surface_hessian_metrics``, tensors zero along the normals).

    ``complexity=N`` (``target_complexity``): the L^p-optimal metric ``s det|H|^(-1/(2p+d)) |H|``, ``s`` such
    that :func:`metric_complexity` of the final metric is ``N`` (within 0.1%); or ``error=eps``
    (``interpolation_error``): the L^inf metric ``(c_d / eps) |H|`` (c_2 = 2/9, c_3 = 9/32). Exactly one of
    the two. ``norm`` (``norm_exponent``, 2): p. ``hmin`` / ``hmax`` (``minimum_size`` / ``maximum_size``,
    default none / the bounding-box diagonal), ``max_anisotropy`` (``maximum_anisotropy``, none),
    ``gradation`` (the ratio of :func:`grade_metrics`, none): applied before the complexity is matched;
    None means not given (the C++ default).

    Raises ``ValueError`` on mismatched shapes, a NaN Hessian, an index out of range, both or neither
    of ``complexity`` and ``error``, bad bounds, or a complexity the bounds cannot reach.
    """
    func = "hessian_metrics"
    P, S, kind = _mesh(func, points, simplices, surface=True)
    H = _tensor_array(hessians, "hessians", 3 if kind == "surface" else kind)
    opts = _bounds(func, hmin, hmax, max_anisotropy, gradation)
    opts.update(complexity=_number(func, "complexity", complexity), error=_number(func, "error", error),
                norm=_number(func, "norm", norm, allow_none=False))
    if (opts["complexity"] is None) == (opts["error"] is None):
        which = "both given" if opts["complexity"] is not None else "neither given"
        raise InvalidInputError(f"{func}: give exactly one of complexity and error ({which})")
    return _pick(kind, _lct.hessian_metrics_2, _lct.hessian_metrics_3, _lct.surface_hessian_metrics)(P, S, H, opts)


def intersect_metrics(M1, M2):
    """The intersection of metrics, element-wise (``CGAL::LCT::intersect_metrics<d>``, simultaneous
    reduction): its unit ball lies inside both unit balls, and it is the larger metric when one
    contains the other.

    ``M1``, ``M2``: (n, d, d) arrays, or (d, d) tensors (a single one is paired with every tensor of the
    other). Returns (n, d, d), or (d, d) for two single tensors. Raises ``ValueError`` on mismatched
    shapes or a tensor that is not symmetric positive definite (or not finite).
    """
    A, sa = _metric_stack(M1, "M1")
    B, sb = _metric_stack(M2, "M2")
    if A.shape[1] != B.shape[1]:
        raise InvalidInputError(f"intersect_metrics: M1 has {A.shape[1:]} tensors and M2 {B.shape[1:]} ones")
    if sa and not sb:
        A = np.ascontiguousarray(np.broadcast_to(A, B.shape))
    elif sb and not sa:
        B = np.ascontiguousarray(np.broadcast_to(B, A.shape))
    elif A.shape[0] != B.shape[0]:
        raise InvalidInputError(f"intersect_metrics: {A.shape[0]} metrics in M1 and {B.shape[0]} in M2")
    R = (_lct.intersect_metrics_2 if A.shape[1] == 2 else _lct.intersect_metrics_3)(A, B)
    return R[0] if sa and sb else R


def bound_metrics(M, *, hmin=0.0, hmax=math.inf, max_anisotropy=math.inf):
    """Metrics with bounded sizes, element-wise (``CGAL::LCT::bound_metric<d>``): the sizes
    ``1/sqrt(lambda)`` along the eigenvectors clamped to [``hmin``, ``hmax``], then the largest-to-smallest
    size ratio to ``max_anisotropy`` (the smallest eigenvalues grown). ``hmin`` 0, ``hmax`` or
    ``max_anisotropy`` infinite: no bound.

    ``M``: (n, d, d) or (d, d); returns the same shape. Raises ``ValueError`` on a bad shape, bounds
    not satisfying 0 <= hmin <= hmax (hmin finite, hmax > 0), ``max_anisotropy`` < 1, or a tensor that is
    not symmetric positive definite.
    """
    T, single = _metric_stack(M, "M")
    func = "bound_metrics"
    args = (_number(func, "hmin", hmin, False), _number(func, "hmax", hmax, False),
            _number(func, "max_anisotropy", max_anisotropy, False))
    R = (_lct.bound_metrics_2 if T.shape[1] == 2 else _lct.bound_metrics_3)(T, *args)
    return R[0] if single else R


def grade_metrics(points, simplices, metrics, ratio):
    """Gradation of a metric at the vertices of a mesh, in metric space (``CGAL::LCT::grade_metrics``,
    Alauzet 2010; ``ratio`` is MMG's ``-hgrad``, > 1): along every edge pq the metric of p spans to q as
    ``M_p / (1 + l_Mp(pq) ln ratio)^2`` and ``M_q`` is intersected with it, in sweeps until nothing
    changes. The metric only grows (it only refines) and keeps its anisotropy; afterwards the size at q
    is at most ``1 + l ln(ratio)`` times that at p.

    ``points`` (n, 2) with triangles (m, 3) or (n, 3) with tetrahedra (m, 4), ``metrics`` (n, d, d) SPD.
    Returns ``(graded metrics (n, d, d), number of sweeps)``; the input is not modified. Raises
    ``ValueError`` on mismatched shapes, an index out of range, a non-SPD metric, or ``ratio`` <= 1.
    """
    P, S, d = _mesh("grade_metrics", points, simplices)
    M = _tensor_array(metrics, "metrics", d)
    r = _number("grade_metrics", "ratio", ratio, allow_none=False)
    G, sweeps = (_lct.grade_metrics_2 if d == 2 else _lct.grade_metrics_3)(P, S, M, r)
    return G, int(sweeps)


def metric_complexity(points, simplices, metrics):
    """The complexity ``integral of sqrt(det M)`` of a metric given at the vertices
    (``CGAL::LCT::metric_complexity<d>``, ``sqrt(det M)`` linear on each simplex). A mesh with unit edges in
    M has about 1.15 times as many vertices in 2D, 1.6 times in 3D.

    ``points`` (n, 2) with triangles (m, 3) or (n, 3) with tetrahedra (m, 4), ``metrics`` (n, d, d) SPD.
    Returns a float. Raises ``ValueError`` on mismatched shapes, an index out of range, a non-SPD metric.
    """
    P, S, d = _mesh("metric_complexity", points, simplices)
    M = _tensor_array(metrics, "metrics", d)
    return float((_lct.metric_complexity_2 if d == 2 else _lct.metric_complexity_3)(P, S, M))


def scale_metrics_to_complexity(points, simplices, metrics, complexity, *, hmin=None, hmax=None, max_anisotropy=None,
                                gradation=None):
    """``s M`` bounded (and graded), ``s`` such that its :func:`metric_complexity` is ``complexity`` within
    0.1% (``CGAL::LCT::scale_metrics_to_complexity<d>``), for instance after :func:`intersect_metrics` of
    the metrics of several fields. Options as :func:`hessian_metrics` (None: not given).

    ``points`` (n, 2) with triangles (m, 3) or (n, 3) with tetrahedra (m, 4), ``metrics`` (n, d, d) SPD;
    returns (n, d, d). Raises ``ValueError`` on mismatched shapes, an index out of range, a non-SPD
    metric, bad bounds, or a complexity the bounds cannot reach.
    """
    func = "scale_metrics_to_complexity"
    P, S, d = _mesh(func, points, simplices)
    M = _tensor_array(metrics, "metrics", d)
    N = _number(func, "complexity", complexity, allow_none=False)
    opts = _bounds(func, hmin, hmax, max_anisotropy, gradation)
    return (_lct.scale_metrics_to_complexity_2 if d == 2 else _lct.scale_metrics_to_complexity_3)(P, S, M, N, opts)


def transfer_field(points, simplices, values, targets):
    """A P1 field carried to other points (``CGAL::LCT::transfer_field<d>``): linear interpolation in the
    simplex containing each target, the value at the closest point of the mesh for a target outside.

    ``points`` (n, 2) with triangles (m, 3) or (n, 3) with tetrahedra (m, 4), ``values`` (n,), ``targets``
    (k, d). Returns (k,). Raises ``ValueError`` on mismatched shapes, an index out of range, a degenerate
    simplex, or a NaN point, value or target.
    """
    P, S, d = _mesh("transfer_field", points, simplices)
    u = _value_array(values, "values")
    Q = _float_array(targets, "targets", d)
    return (_lct.transfer_field_2 if d == 2 else _lct.transfer_field_3)(P, S, u, Q)


def transfer_metrics(points, simplices, metrics, targets):
    """A metric carried to other points (``CGAL::LCT::transfer_metrics<d>``): log-Euclidean interpolation
    with the barycentric coordinates, the closest point of the mesh for a target outside; for the next
    step of an adaptive loop.

    ``points`` (n, 2) with triangles (m, 3) or (n, 3) with tetrahedra (m, 4), ``metrics`` (n, d, d) SPD,
    ``targets`` (k, d). Returns (k, d, d). Raises ``ValueError`` on mismatched shapes, an index out of
    range, a degenerate simplex, a non-SPD metric or a NaN target.
    """
    P, S, d = _mesh("transfer_metrics", points, simplices)
    M = _tensor_array(metrics, "metrics", d)
    Q = _float_array(targets, "targets", d)
    return (_lct.transfer_metrics_2 if d == 2 else _lct.transfer_metrics_3)(P, S, M, Q)


# ---------------------------------------------------------------------------------------------
# meshio

from ._meshio import to_meshio, from_meshio, read, write  # noqa: E402
