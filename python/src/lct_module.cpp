// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// _lct: the pybind11 binding of the package's public C++ API (one translation unit: the CGAL
// headers are heavy). The Python package lct (python/lct/__init__.py) wraps it: keyword options,
// metric forms (a Python callable is sampled there in batches and comes here as per-vertex
// tensors on a background mesh), result objects, meshio conversion.
//
// Metric specifications, as built by lct/__init__.py:
//   ("named", name)                                  CGAL::LCT::paper::named_metric_2/3
//   ("tensor", (d,d) array)                          CGAL::LCT::Uniform_metric_field<d>
//   ("background", points, simplices, tensors)       CGAL::LCT::Interpolated_metric_field<d>
// all times `metric_scale` (a named metric: its own scale argument), as the command-line tools do.
//
// Metrics from a solution (Hessian_recovery.h, Metric_operations.h): recover_hessians_2/3,
// recover_surface_hessians, hessian_metrics_2/3, surface_hessian_metrics, intersect_metrics_2/3,
// bound_metrics_2/3, grade_metrics_2/3, metric_complexity_2/3, scale_metrics_to_complexity_2/3,
// transfer_field_2/3, transfer_metrics_2/3; lct/__init__.py picks the dimension from the shapes.
// Every form goes through the tools' type-erased CGAL::LCT::paper::Any_metric_field_2/3, so the
// results are those of lct_mesh_2 / lct_mesh_3 on the same input.

#include <pybind11/pybind11.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/LCT/mesh_volume_3.h>
#include <CGAL/LCT/internal/return_code_name.h>
#include <CGAL/Polygon_mesh_processing/anisotropic_remeshing.h>
#include <CGAL/LCT/Curvature_metric_field_3.h>
#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/Hessian_recovery.h>
#include <CGAL/LCT/Interpolated_metric_field.h>
#include <CGAL/LCT/Metric_operations.h>
#include <CGAL/LCT/Paper_metric_fields_2.h>
#include <CGAL/LCT/Paper_metric_fields_3.h>
#include <CGAL/LCT/Quality_report_2.h>
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/LCT/Quality_report_surface.h>
#include <CGAL/LCT/Uniform_metric_field.h>
#include <CGAL/LCT/IO/Surface_mesh_input.h>
#include <CGAL/LCT/version.h>
#include <CGAL/version.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace py = pybind11;
namespace lctp = CGAL::LCT::parameters;
using CGAL::LCT::Invalid_input_error;

namespace {

typedef py::array_t<double, py::array::c_style | py::array::forcecast> Darray;
typedef py::array_t<long long, py::array::c_style | py::array::forcecast> Iarray;

std::string shape_of(const py::array& a)
{
  std::ostringstream os;
  os << "(";
  for(py::ssize_t k = 0; k < a.ndim(); ++k) os << (k ? ", " : "") << a.shape(k);
  if(a.ndim() == 1) os << ",";
  os << ")";
  return os.str();
}

Darray as_darray(const py::handle& h, const std::string& name)
{
  Darray a = Darray::ensure(h);
  if(!a) {
    PyErr_Clear();
    throw Invalid_input_error(name + ": not an array of numbers");
  }
  return a;
}

/// an (n, D) array of finite coordinates
template <int D>
std::vector<Eigen::Matrix<double, D, 1>> to_points(const py::handle& h, const std::string& name)
{
  const Darray a = as_darray(h, name);
  if(a.ndim() != 2 || a.shape(1) != D)
    throw Invalid_input_error(name + ": expected an (n, " + std::to_string(D) + ") array, got shape " + shape_of(a));
  const auto r = a.unchecked<2>();
  std::vector<Eigen::Matrix<double, D, 1>> p(std::size_t(a.shape(0)));
  for(py::ssize_t i = 0; i < a.shape(0); ++i)
    for(int k = 0; k < D; ++k) p[std::size_t(i)][k] = r(i, k);
  return p;
}

/// an (m, K) array of integer indices (range checked by the C++ entry points)
template <int K>
std::vector<std::array<int, K>> to_indices(const py::handle& h, const std::string& name)
{
  if(h.is_none()) return {};
  Iarray a = Iarray::ensure(h);
  if(!a) {
    PyErr_Clear();
    throw Invalid_input_error(name + ": not an array of integers");
  }
  if(a.ndim() == 1 && a.shape(0) == 0) return {};
  if(a.ndim() != 2 || a.shape(1) != K)
    throw Invalid_input_error(name + ": expected an (m, " + std::to_string(K) + ") array, got shape " + shape_of(a));
  const auto r = a.unchecked<2>();
  std::vector<std::array<int, K>> s(std::size_t(a.shape(0)));
  for(py::ssize_t i = 0; i < a.shape(0); ++i)
    for(int k = 0; k < K; ++k) {
      const long long v = r(i, k);
      if(v < (long long)(std::numeric_limits<int>::min()) || v > (long long)(std::numeric_limits<int>::max()))
        throw Invalid_input_error(name + ": row " + std::to_string(i) + " has a vertex index out of range");
      s[std::size_t(i)][k] = int(v);
    }
  return s;
}

std::vector<int> to_int_vector(const py::handle& h, const std::string& name)
{
  if(h.is_none()) return {};
  Iarray a = Iarray::ensure(h);
  if(!a) {
    PyErr_Clear();
    throw Invalid_input_error(name + ": not an array of integers");
  }
  if(a.ndim() != 1) throw Invalid_input_error(name + ": expected a 1D array, got shape " + shape_of(a));
  const auto r = a.unchecked<1>();
  std::vector<int> v(std::size_t(a.shape(0)));
  for(py::ssize_t i = 0; i < a.shape(0); ++i) v[std::size_t(i)] = int(r(i));
  return v;
}

/// an (n, D, D) array of tensors
template <int D>
std::vector<Eigen::Matrix<double, D, D>> to_tensors(const py::handle& h, const std::string& name)
{
  const Darray a = as_darray(h, name);
  if(a.ndim() != 3 || a.shape(1) != D || a.shape(2) != D)
    throw Invalid_input_error(name + ": expected an (n, " + std::to_string(D) + ", " + std::to_string(D) +
                              ") array, got shape " + shape_of(a));
  const auto r = a.unchecked<3>();
  std::vector<Eigen::Matrix<double, D, D>> T(std::size_t(a.shape(0)));
  for(py::ssize_t i = 0; i < a.shape(0); ++i)
    for(int j = 0; j < D; ++j)
      for(int k = 0; k < D; ++k) T[std::size_t(i)](j, k) = r(i, j, k);
  return T;
}

template <int D>
Eigen::Matrix<double, D, D> to_tensor(const py::handle& h, const std::string& name)
{
  const Darray a = as_darray(h, name);
  if(a.ndim() != 2 || a.shape(0) != D || a.shape(1) != D)
    throw Invalid_input_error(name + ": expected a (" + std::to_string(D) + ", " + std::to_string(D) +
                              ") array, got shape " + shape_of(a));
  const auto r = a.unchecked<2>();
  Eigen::Matrix<double, D, D> M;
  for(int j = 0; j < D; ++j)
    for(int k = 0; k < D; ++k) M(j, k) = r(j, k);
  return M;
}

// ---- numpy output ----

template <int D>
py::array_t<double> points_out(const std::vector<Eigen::Matrix<double, D, 1>>& p)
{
  py::array_t<double> a({py::ssize_t(p.size()), py::ssize_t(D)});
  auto w = a.mutable_unchecked<2>();
  for(std::size_t i = 0; i < p.size(); ++i)
    for(int k = 0; k < D; ++k) w(py::ssize_t(i), k) = p[i][k];
  return a;
}

template <int K, typename Container>
py::array_t<long long> indices_out(const Container& s)
{
  py::array_t<long long> a({py::ssize_t(s.size()), py::ssize_t(K)});
  auto w = a.mutable_unchecked<2>();
  py::ssize_t i = 0;
  for(const auto& t : s) {
    for(int k = 0; k < K; ++k) w(i, k) = t[std::size_t(k)];
    ++i;
  }
  return a;
}

py::array_t<long long> pairs_out(const std::vector<std::pair<int, int>>& s)
{
  py::array_t<long long> a({py::ssize_t(s.size()), py::ssize_t(2)});
  auto w = a.mutable_unchecked<2>();
  for(std::size_t i = 0; i < s.size(); ++i) { w(py::ssize_t(i), 0) = s[i].first; w(py::ssize_t(i), 1) = s[i].second; }
  return a;
}

template <int D>
py::array_t<double> tensors_out(const std::vector<Eigen::Matrix<double, D, D>>& T)
{
  py::array_t<double> a({py::ssize_t(T.size()), py::ssize_t(D), py::ssize_t(D)});
  auto w = a.mutable_unchecked<3>();
  for(std::size_t i = 0; i < T.size(); ++i)
    for(int j = 0; j < D; ++j)
      for(int k = 0; k < D; ++k) w(py::ssize_t(i), j, k) = T[i](j, k);
  return a;
}

template <typename T>
py::array_t<T> vector_out(const std::vector<T>& v)
{
  py::array_t<T> a(py::ssize_t(v.size()));
  auto w = a.template mutable_unchecked<1>();
  for(std::size_t i = 0; i < v.size(); ++i) w(py::ssize_t(i)) = v[i];
  return a;
}

py::array_t<long long> int_vector_out(const std::vector<int>& v)
{
  py::array_t<long long> a(py::ssize_t(v.size()));
  auto w = a.mutable_unchecked<1>();
  for(std::size_t i = 0; i < v.size(); ++i) w(py::ssize_t(i)) = v[i];
  return a;
}

// ---- the quality reports as dicts, from the struct fields ----

py::dict statistics_dict(const CGAL::LCT::Quality_statistics& s)
{
  py::dict d;
  d["min"] = s.min; d["avg"] = s.avg; d["dev"] = s.dev; d["max"] = s.max;
  return d;
}

py::dict report_dict(const CGAL::LCT::Quality_report_2& r)
{
  py::dict d;
  d["vertices"] = r.vertices;
  d["triangles"] = r.triangles;
  d["xi"] = statistics_dict(r.xi);
  d["theta"] = statistics_dict(r.theta);
  d["chi"] = statistics_dict(r.chi);
  d["percent_theta_below_30"] = r.percent_theta_below_30;
  d["r6"] = r.r6;
  d["lct_energy"] = r.lct_energy;
  d["anisotropy"] = py::make_tuple(r.anisotropy_min, r.anisotropy_max);
  if(r.has_odt_error) { d["odt_error"] = r.odt_error; d["odt_error_max"] = r.odt_error_max; }
  d["worst_triangle"] = r.worst_triangle;
  d["triangle_xi"] = vector_out(r.triangle_xi);
  d["triangle_theta"] = vector_out(r.triangle_theta);
  d["triangle_chi"] = vector_out(r.triangle_chi);
  return d;
}

py::dict report_dict(const CGAL::LCT::Quality_report_surface& r)
{
  py::dict d = report_dict(static_cast<const CGAL::LCT::Quality_report_2&>(r));
  if(r.has_hausdorff) {
    d["hausdorff"] = r.hausdorff;
    d["mesh_to_reference"] = r.mesh_to_reference;
    d["reference_to_mesh"] = r.reference_to_mesh;
    d["hausdorff_location"] = py::make_tuple(r.hausdorff_location[0], r.hausdorff_location[1], r.hausdorff_location[2]);
  }
  return d;
}

py::dict report_dict(const CGAL::LCT::Quality_report_3& r)
{
  py::dict d;
  d["vertices"] = r.vertices;
  d["tetrahedra"] = r.tetrahedra;
  d["dihedral_min"] = statistics_dict(r.theta);
  d["radius_edge"] = statistics_dict(r.rho);
  d["edge_length"] = statistics_dict(r.edge_length);
  d["sliver_bound_deg"] = r.sliver_bound;
  d["slivers"] = r.slivers;
  d["inverted"] = r.inverted;
  d["lct_energy"] = r.lct_energy;
  d["dihedral_histogram_bin_deg"] = r.histogram_bin;
  d["dihedral_histogram"] = vector_out(r.dihedral_histogram);
  d["worst_tetrahedron"] = r.worst_tetrahedron;
  d["tet_dihedral_min"] = vector_out(r.tet_theta);
  d["tet_radius_edge"] = vector_out(r.tet_rho);
  return d;
}

py::dict statistics_dict(const CGAL::LCT::Volume_statistics& s)
{
  py::dict d;
  const auto& o = s.optimizer;
  d["outer_iterations"] = o.outer_iterations;
  d["relaxation_sweeps"] = o.relaxation_sweeps;
  d["vertex_updates"] = o.vertex_updates;
  d["accepted_moves"] = o.accepted_moves;
  d["flips"] = o.flips;
  d["splits"] = o.splits;
  d["collapses"] = o.collapses;
  d["seconds"] = o.seconds;
  d["attempts"] = o.attempts;
  d["final_scale"] = o.final_scale;
  const auto& t = s.tetrahedra;
  d["flips_23"] = t.flips_23;
  d["edge_removals"] = t.edge_removals;
  d["flips_22"] = t.flips_22;
  d["slivers_before"] = t.slivers_before;
  d["slivers_after"] = t.slivers_after;
  d["sliver_flips"] = t.sliver_flips;
  d["sliver_collapses"] = t.sliver_collapses;
  d["sliver_perturbations"] = t.sliver_perturbations;
  d["sliver_removals"] = t.sliver_removals;
  return d;
}

void put_return_code(py::dict& d, CGAL::Mesh_optimization_return_code rc)
{
  d["return_code"] = int(rc);
  d["return_code_name"] = CGAL::LCT::internal::return_code_name(rc);
}

// ---- metrics ----

void check_scale(double s)
{
  if(!(s > 0) || !std::isfinite(s)) throw Invalid_input_error("metric_scale must be positive and finite");
}

CGAL::LCT::paper::Any_metric_field_2 metric_2(const py::tuple& spec, double scale)
{
  namespace P = CGAL::LCT::paper;
  const std::string kind = spec[0].cast<std::string>();
  if(kind == "named") return P::named_metric_2(spec[1].cast<std::string>(), scale);
  check_scale(scale);
  P::Any_metric_field_2 r;
  if(kind == "tensor") {
    const CGAL::LCT::Uniform_metric_field<2> constant(Eigen::Matrix2d(scale * to_tensor<2>(spec[1], "metric"))); // throws if not SPD
    r.metric = [constant](const Eigen::Vector2d& p) { return constant(p); };
    r.xmin = r.ymin = 0; r.xmax = r.ymax = 1;
    return r;
  }
  if(kind == "background") {
    auto bg = std::make_shared<CGAL::LCT::Interpolated_metric_field_2>(
      to_points<2>(spec[1], "metric points"), to_indices<3>(spec[2], "metric triangles"), to_tensors<2>(spec[3], "metric tensors"));
    r.metric = [bg, scale](const Eigen::Vector2d& p) { return Eigen::Matrix2d(scale * (*bg)(p)); };
    const auto bb = bg->bounding_box();
    r.xmin = bb[0]; r.xmax = bb[1]; r.ymin = bb[2]; r.ymax = bb[3];
    return r;
  }
  throw Invalid_input_error("unknown metric specification '" + kind + "'");
}

CGAL::LCT::paper::Any_metric_field_3 metric_3(const py::tuple& spec, double scale)
{
  namespace P = CGAL::LCT::paper;
  const std::string kind = spec[0].cast<std::string>();
  if(kind == "named") return P::named_metric_3(spec[1].cast<std::string>(), scale);
  check_scale(scale);
  P::Any_metric_field_3 r;
  if(kind == "tensor") {
    const CGAL::LCT::Uniform_metric_field<3> constant(Eigen::Matrix3d(scale * to_tensor<3>(spec[1], "metric")));
    r.metric = [constant](const Eigen::Vector3d& p) { return constant(p); };
    return r; // box [0, 1]^3
  }
  if(kind == "background") {
    auto bg = std::make_shared<CGAL::LCT::Interpolated_metric_field_3>(
      to_points<3>(spec[1], "metric points"), to_indices<4>(spec[2], "metric tetrahedra"), to_tensors<3>(spec[3], "metric tensors"));
    r.metric = [bg, scale](const Eigen::Vector3d& p) { return Eigen::Matrix3d(scale * (*bg)(p)); };
    const auto bb = bg->bounding_box();
    for(int k = 0; k < 3; ++k) { r.lo[k] = bb[2 * k]; r.hi[k] = bb[2 * k + 1]; }
    return r;
  }
  throw Invalid_input_error("unknown metric specification '" + kind + "'");
}

// ---- options and progress ----

/// the visitor: forwards each outer iteration to an optional Python callable, and lets Ctrl-C
/// (or any pending Python signal) stop the run between outer iterations. Holds a borrowed handle:
/// the caller keeps the callable alive, and copies need no GIL.
struct Py_visitor
{
  PyObject* callback = nullptr;
  void after_iteration(const CGAL::LCT::Iteration_info& i) const
  {
    py::gil_scoped_acquire gil;
    if(PyErr_CheckSignals() != 0) throw py::error_already_set();
    if(!callback) return;
    py::dict d;
    d["iteration"] = i.iteration;
    d["vertices"] = i.vertices;
    d["triangles"] = i.triangles;
    d["splits"] = i.splits;
    d["collapses"] = i.collapses;
    d["flips"] = i.flips;
    d["moves"] = i.moves;
    d["energy"] = i.energy;
    d["seconds"] = i.seconds;
    d["seconds_left"] = i.seconds_left;
    const py::handle f(callback); // (not `py::handle(callback)(d)`: that declares a variable)
    f(d);
  }
};

Py_visitor make_visitor(const py::object& cb)
{
  Py_visitor v;
  if(!cb.is_none()) v.callback = cb.ptr();
  return v;
}

template <typename T>
T opt(const py::dict& o, const char* key)
{
  if(!o.contains(key)) throw std::runtime_error(std::string("_lct: option '") + key + "' missing");
  return o[key].cast<T>();
}

std::size_t opt_count(const py::dict& o, const char* key)
{
  const long long v = opt<long long>(o, key);
  if(v < 0) throw Invalid_input_error(std::string(key) + " must be >= 0");
  return std::size_t(v);
}

/// the named parameters shared by the 2D, surface and volume entry points, all given
struct Common_options
{
  double time_limit, convergence, freeze_bound, target_edge_length, edge_length_ratio, quality_guard, flip_area_floor;
  std::size_t number_of_iterations, number_of_vertices;
  bool do_freeze, relaxation_only;
  explicit Common_options(const py::dict& o)
  {
    time_limit = opt<double>(o, "time_limit");
    number_of_iterations = opt_count(o, "number_of_iterations");
    convergence = opt<double>(o, "convergence");
    freeze_bound = opt<double>(o, "freeze_bound");
    do_freeze = opt<bool>(o, "do_freeze");
    target_edge_length = opt<double>(o, "target_edge_length");
    edge_length_ratio = opt<double>(o, "edge_length_ratio");
    relaxation_only = opt<bool>(o, "relaxation_only");
    quality_guard = opt<double>(o, "quality_guard");
    flip_area_floor = opt<double>(o, "flip_area_floor");
    number_of_vertices = opt_count(o, "number_of_vertices");
  }
};

/// the named parameters of the 2D and surface entry points (options_from_np)
struct Options_2 : Common_options
{
  double valence_flip_tolerance, min_quality_target;
  int number_of_threads;
  explicit Options_2(const py::dict& o) : Common_options(o)
  {
    valence_flip_tolerance = opt<double>(o, "valence_flip_tolerance");
    min_quality_target = opt<double>(o, "min_quality_target");
    number_of_threads = opt<int>(o, "number_of_threads");
  }
  /// one parameter pack type for every call: one instantiation of the drivers
  auto np(const Py_visitor& vis) const
  {
    return lctp::target_edge_length(target_edge_length)
      .edge_length_ratio(edge_length_ratio)
      .relaxation_only(relaxation_only)
      .quality_guard(quality_guard)
      .maximum_running_time(time_limit)
      .number_of_iterations(number_of_iterations)
      .number_of_vertices(number_of_vertices)
      .convergence(convergence)
      .freeze_bound(freeze_bound)
      .do_freeze(do_freeze)
      .flip_area_floor(flip_area_floor)
      .valence_flip_tolerance(valence_flip_tolerance)
      .min_quality_target(min_quality_target)
      .number_of_threads(number_of_threads)
      .visitor(vis);
  }
};

/// the named parameters of the volume entry points (volume_options_from_np)
struct Options_3 : Common_options
{
  double sliver_bound, feature_angle, geometric_tolerance;
  explicit Options_3(const py::dict& o) : Common_options(o)
  {
    sliver_bound = opt<double>(o, "sliver_bound");
    feature_angle = opt<double>(o, "feature_angle");
    geometric_tolerance = opt<double>(o, "geometric_tolerance");
  }
  auto np(const Py_visitor& vis) const
  {
    return lctp::number_of_vertices(number_of_vertices)
      .target_edge_length(target_edge_length)
      .edge_length_ratio(edge_length_ratio)
      .relaxation_only(relaxation_only)
      .feature_angle(feature_angle)
      .sliver_bound(sliver_bound)
      .geometric_tolerance(geometric_tolerance)
      .maximum_running_time(time_limit)
      .number_of_iterations(number_of_iterations)
      .convergence(convergence)
      .freeze_bound(freeze_bound)
      .do_freeze(do_freeze)
      .quality_guard(quality_guard)
      .flip_area_floor(flip_area_floor)
      .visitor(vis);
  }
};

// ---- 2D ----

py::dict result_2(const std::vector<Eigen::Vector2d>& pts, const std::vector<std::array<int, 3>>& tris,
                  const std::vector<std::array<int, 2>>& edges, CGAL::Mesh_optimization_return_code rc,
                  const CGAL::LCT::Quality_report_2& q, double seconds)
{
  py::dict d;
  d["points"] = points_out<2>(pts);
  d["triangles"] = indices_out<3>(tris);
  d["boundary_edges"] = indices_out<2>(edges);
  put_return_code(d, rc);
  d["report"] = report_dict(q);
  d["report_json"] = q.to_json();
  d["seconds"] = seconds;
  return d;
}

double seconds_since(const std::chrono::steady_clock::time_point& t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

py::dict mesh_2d(const py::list& loops_in, const py::tuple& spec, double scale, const py::dict& options,
                 const py::object& callback)
{
  std::vector<std::vector<Eigen::Vector2d>> loops;
  for(std::size_t k = 0; k < loops_in.size(); ++k)
    loops.push_back(to_points<2>(loops_in[k], "loop " + std::to_string(k)));
  const CGAL::LCT::paper::Any_metric_field_2 metric = metric_2(spec, scale);
  const Options_2 o(options);
  const Py_visitor vis = make_visitor(callback);
  std::vector<Eigen::Vector2d> pts;
  std::vector<std::array<int, 3>> tris;
  std::vector<std::array<int, 2>> edges;
  CGAL::Mesh_optimization_return_code rc;
  CGAL::LCT::Quality_report_2 q;
  double seconds;
  {
    py::gil_scoped_release nogil;
    const auto t0 = std::chrono::steady_clock::now();
    rc = CGAL::LCT::mesh_polygon_2(loops, metric, pts, tris, o.np(vis), &edges);
    seconds = seconds_since(t0);
    q = CGAL::LCT::compute_quality_report_2(pts, tris, metric, metric.function);
  }
  return result_2(pts, tris, edges, rc, q, seconds);
}

py::dict optimize_2d(const py::handle& points, const py::handle& triangles, const py::handle& constrained,
                     const py::handle& corners_in, const py::tuple& spec, double scale, const py::dict& options,
                     const py::object& callback)
{
  std::vector<Eigen::Vector2d> pts = to_points<2>(points, "points");
  std::vector<std::array<int, 3>> tris = to_indices<3>(triangles, "triangles");
  const std::vector<std::array<int, 2>> cons = to_indices<2>(constrained, "constrained_edges");
  const std::vector<int> corners = to_int_vector(corners_in, "corners");
  for(int c : corners)
    if(c < 0 || c >= int(pts.size())) throw Invalid_input_error("corners: vertex index " + std::to_string(c) + " out of range");
  const CGAL::LCT::paper::Any_metric_field_2 metric = metric_2(spec, scale);
  const Options_2 o(options);
  const Py_visitor vis = make_visitor(callback);
  std::vector<std::array<int, 2>> edges;
  CGAL::Mesh_optimization_return_code rc;
  CGAL::LCT::Quality_report_2 q;
  double seconds;
  {
    py::gil_scoped_release nogil;
    const auto t0 = std::chrono::steady_clock::now();
    rc = CGAL::LCT::optimize_triangle_mesh_2(pts, tris, cons, metric, o.np(vis), corners, &edges);
    seconds = seconds_since(t0);
    q = CGAL::LCT::compute_quality_report_2(pts, tris, metric, metric.function);
  }
  return result_2(pts, tris, edges, rc, q, seconds);
}

py::dict quality_2d(const py::handle& points, const py::handle& triangles, const py::tuple& spec, double scale)
{
  const std::vector<Eigen::Vector2d> pts = to_points<2>(points, "points");
  std::vector<std::array<int, 3>> tris = to_indices<3>(triangles, "triangles");
  for(std::size_t t = 0; t < tris.size(); ++t)
    for(int k = 0; k < 3; ++k)
      if(tris[t][k] < 0 || tris[t][k] >= int(pts.size()))
        throw Invalid_input_error("triangle " + std::to_string(t + 1) + " has a vertex index out of range");
  // as lct_mesh_2 --evaluate: counter-clockwise
  for(auto& t : tris)
    if(CGAL::LCT::internal::signed_volume<2>({{pts[t[0]], pts[t[1]], pts[t[2]]}}) < 0) std::swap(t[1], t[2]);
  const CGAL::LCT::paper::Any_metric_field_2 metric = metric_2(spec, scale);
  CGAL::LCT::Quality_report_2 q;
  {
    py::gil_scoped_release nogil;
    q = CGAL::LCT::compute_quality_report_2(pts, tris, metric, metric.function);
  }
  return report_dict(q);
}

// ---- surfaces ----

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface;

/// a Surface_mesh from arrays, validated as the tools' reader does
/// (CGAL::LCT::IO::read_triangle_surface): isolated vertices dropped
void surface_from_arrays(const std::vector<Eigen::Vector3d>& p, const std::vector<std::array<int, 3>>& f, Surface& m,
                         const std::string& what)
{
  try {
    CGAL::LCT::internal::Triangle_mesh<3> check;
    CGAL::LCT::internal::build_surface_mesh(p, f, {}, {}, check);
  } catch(const Invalid_input_error& e) {
    throw Invalid_input_error(what + ": " + e.what());
  }
  m.clear();
  std::vector<Surface::Vertex_index> vid;
  for(const auto& x : p) vid.push_back(m.add_vertex(Kernel::Point_3(x[0], x[1], x[2])));
  for(const auto& t : f)
    if(m.add_face(vid[t[0]], vid[t[1]], vid[t[2]]) == Surface::null_face())
      throw Invalid_input_error(what + ": the faces do not form an oriented 2-manifold");
  for(auto v : vid)
    if(m.is_isolated(v)) m.remove_vertex(v);
  m.collect_garbage();
}

py::dict remesh_surface(const py::handle& ref_points, const py::handle& ref_faces, const py::handle& init_points,
                        const py::handle& init_faces, const py::dict& options, const py::object& callback)
{
  const std::vector<Eigen::Vector3d> rp = to_points<3>(ref_points, "vertices");
  const std::vector<std::array<int, 3>> rf = to_indices<3>(ref_faces, "faces");
  Surface reference, mesh;
  surface_from_arrays(rp, rf, reference, "reference surface");
  if(!init_points.is_none())
    surface_from_arrays(to_points<3>(init_points, "initial vertices"), to_indices<3>(init_faces, "initial faces"), mesh,
                        "initial surface");
  else
    mesh = reference;
  const Options_2 o(options);
  const double angle = opt<double>(options, "feature_angle");
  const double tolerance = opt<double>(options, "geometric_tolerance");
  const long long smoothing = opt<long long>(options, "smoothing");
  if(smoothing < 0) throw Invalid_input_error("smoothing must be >= 0");
  const Py_visitor vis = make_visitor(callback);
  CGAL::Mesh_optimization_return_code rc;
  CGAL::LCT::Quality_report_surface q;
  std::vector<Eigen::Vector3d> p;
  std::vector<std::array<int, 3>> f;
  std::vector<std::pair<int, int>> features;
  std::vector<Eigen::Matrix3d> T;
  std::size_t n_features_in = 0;
  double seconds;
  {
    py::gil_scoped_release nogil;
    const auto t0 = std::chrono::steady_clock::now();
    // what lct_remesh_surface does
    const CGAL::LCT::Curvature_metric_field_3 metric(reference, int(smoothing));
    auto ecm = mesh.add_property_map<Surface::Edge_index, bool>("e:feature", false).first;
    CGAL::LCT::IO::mark_feature_edges(mesh, ecm, angle);
    for(auto e : mesh.edges()) if(ecm[e]) ++n_features_in;
    rc = CGAL::Polygon_mesh_processing::anisotropic_remeshing(
      faces(mesh), metric, mesh,
      o.np(vis).geometric_tolerance(tolerance).edge_is_constrained_map(ecm));
    seconds = seconds_since(t0);
    CGAL::LCT::Curvature_metric_field_3::to_arrays(mesh, p, f);
    q = CGAL::LCT::compute_quality_report_surface(p, f, metric, &metric.reference());
    std::vector<int> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), -1); // as to_arrays()
    int k = 0;
    for(auto v : mesh.vertices()) index[v.idx()] = k++;
    for(auto e : mesh.edges())
      if(ecm[e]) features.emplace_back(index[mesh.vertex(e, 0).idx()], index[mesh.vertex(e, 1).idx()]);
    for(const auto& x : p) T.push_back(metric(x));
  }
  py::dict d;
  d["points"] = points_out<3>(p);
  d["triangles"] = indices_out<3>(f);
  d["feature_edges"] = pairs_out(features);
  d["feature_edges_in"] = n_features_in;
  d["tensors"] = tensors_out<3>(T);
  put_return_code(d, rc);
  d["report"] = report_dict(q);
  d["report_json"] = q.to_json();
  d["seconds"] = seconds;
  return d;
}

// ---- volumes ----

py::dict result_3(const CGAL::LCT::Tetrahedral_mesh_3& m, CGAL::Mesh_optimization_return_code rc,
                  const CGAL::LCT::Quality_report_3& q, const CGAL::LCT::Volume_statistics& st, double seconds)
{
  py::dict d;
  d["points"] = points_out<3>(m.points);
  d["tetrahedra"] = indices_out<4>(m.tetrahedra);
  std::vector<int> sub = m.subdomains;
  if(sub.empty()) sub.assign(m.tetrahedra.size(), 1);
  d["subdomains"] = int_vector_out(sub);
  d["boundary_faces"] = indices_out<3>(m.boundary_faces);
  d["boundary_patches"] = int_vector_out(m.boundary_patches);
  d["tensors"] = tensors_out<3>(m.tensors);
  d["dimensions"] = int_vector_out(m.dimensions);
  put_return_code(d, rc);
  d["report"] = report_dict(q);
  d["report_json"] = q.to_json();
  d["statistics"] = statistics_dict(st);
  d["seconds"] = seconds;
  return d;
}

py::dict mesh_volume(const py::handle& points, const py::handle& faces_in, const py::tuple& spec, double scale,
                     const py::dict& options, const py::object& callback)
{
  const std::vector<Eigen::Vector3d> pts = to_points<3>(points, "surface_vertices");
  const std::vector<std::array<int, 3>> fcs = to_indices<3>(faces_in, "surface_faces");
  const CGAL::LCT::paper::Any_metric_field_3 metric = metric_3(spec, scale);
  const Options_3 o(options);
  const Py_visitor vis = make_visitor(callback);
  CGAL::LCT::Tetrahedral_mesh_3 mesh;
  CGAL::LCT::Volume_statistics st;
  CGAL::Mesh_optimization_return_code rc;
  CGAL::LCT::Quality_report_3 q;
  double seconds;
  {
    py::gil_scoped_release nogil;
    const auto t0 = std::chrono::steady_clock::now();
    rc = CGAL::LCT::mesh_volume_from_surface(pts, fcs, metric, mesh, o.np(vis), &st);
    seconds = seconds_since(t0);
    q = CGAL::LCT::compute_quality_report_3(mesh.points, mesh.tetrahedra, metric, o.sliver_bound > 0 ? o.sliver_bound : 15.);
  }
  return result_3(mesh, rc, q, st, seconds);
}

py::dict optimize_volume(const py::handle& points, const py::handle& tets, const py::handle& subdomains,
                         const py::tuple& spec, double scale, const py::dict& options, const py::object& callback)
{
  CGAL::LCT::Tetrahedral_mesh_3 mesh;
  mesh.points = to_points<3>(points, "points");
  mesh.tetrahedra = to_indices<4>(tets, "tetrahedra");
  mesh.subdomains = to_int_vector(subdomains, "subdomains");
  if(!mesh.subdomains.empty() && mesh.subdomains.size() != mesh.tetrahedra.size())
    throw Invalid_input_error("subdomains: " + std::to_string(mesh.subdomains.size()) + " values for " +
                              std::to_string(mesh.tetrahedra.size()) + " tetrahedra");
  const CGAL::LCT::paper::Any_metric_field_3 metric = metric_3(spec, scale);
  const Options_3 o(options);
  const Py_visitor vis = make_visitor(callback);
  CGAL::LCT::Volume_statistics st;
  CGAL::Mesh_optimization_return_code rc;
  CGAL::LCT::Quality_report_3 q;
  double seconds;
  {
    py::gil_scoped_release nogil;
    const auto t0 = std::chrono::steady_clock::now();
    rc = CGAL::LCT::optimize_tetrahedral_mesh(mesh, metric, o.np(vis), &st);
    seconds = seconds_since(t0);
    q = CGAL::LCT::compute_quality_report_3(mesh.points, mesh.tetrahedra, metric, o.sliver_bound > 0 ? o.sliver_bound : 15.);
  }
  return result_3(mesh, rc, q, st, seconds);
}

py::dict quality_3d(const py::handle& points, const py::handle& tets, const py::tuple& spec, double scale,
                    double sliver_bound)
{
  const std::vector<Eigen::Vector3d> pts = to_points<3>(points, "points");
  const std::vector<std::array<int, 4>> tt = to_indices<4>(tets, "tetrahedra");
  const CGAL::LCT::paper::Any_metric_field_3 metric = metric_3(spec, scale);
  if(!(sliver_bound >= 0 && sliver_bound < 90)) throw Invalid_input_error("sliver_bound must be in [0, 90) degrees");
  CGAL::LCT::Quality_report_3 q;
  {
    py::gil_scoped_release nogil;
    q = CGAL::LCT::compute_quality_report_3(pts, tt, metric, sliver_bound);
  }
  return report_dict(q);
}

// ---- helpers ----

/// the metric's tensors at `points` (n, d, d), times `scale`; checked as the drivers check them
template <int D>
py::array_t<double> evaluate_metric(const py::tuple& spec, double scale, const py::handle& points)
{
  const auto pts = to_points<D>(points, "points");
  std::vector<Eigen::Matrix<double, D, D>> T(pts.size());
  if constexpr(D == 2) {
    const auto metric = metric_2(spec, scale);
    for(std::size_t i = 0; i < pts.size(); ++i) T[i] = metric(pts[i]);
  } else {
    const auto metric = metric_3(spec, scale);
    for(std::size_t i = 0; i < pts.size(); ++i) T[i] = metric(pts[i]);
  }
  return tensors_out<D>(T);
}

/// the domain of a metric: (lo, hi) of its box, and for 3D whether it is the unit ball (Fig. 16)
template <int D>
py::tuple metric_domain(const py::tuple& spec, double scale)
{
  if constexpr(D == 2) {
    const auto m = metric_2(spec, scale);
    return py::make_tuple(py::make_tuple(m.xmin, m.ymin), py::make_tuple(m.xmax, m.ymax), false);
  } else {
    const auto m = metric_3(spec, scale);
    return py::make_tuple(py::make_tuple(m.lo[0], m.lo[1], m.lo[2]), py::make_tuple(m.hi[0], m.hi[1], m.hi[2]), m.ball);
  }
}

/// checks tensors (n, d, d) at points (n, d) as the package checks metric tensors
/// (CGAL::LCT::internal::check_spd): Invalid_input_error naming the point
template <int D>
void check_tensors(const py::handle& points, const py::handle& tensors, const std::string& who)
{
  const auto pts = to_points<D>(points, "points");
  const auto T = to_tensors<D>(tensors, who);
  if(T.size() != pts.size())
    throw Invalid_input_error(who + ": " + std::to_string(T.size()) + " tensors for " + std::to_string(pts.size()) + " points");
  for(std::size_t i = 0; i < pts.size(); ++i) CGAL::LCT::internal::check_spd<D>(T[i], pts[i], who.c_str());
}

py::tuple box_surface(const py::handle& lo_in, const py::handle& hi_in, int n)
{
  const Darray lo = as_darray(lo_in, "lo"), hi = as_darray(hi_in, "hi");
  if(lo.size() != 3 || hi.size() != 3) throw Invalid_input_error("box_surface: lo and hi must have 3 coordinates");
  if(n < 1) throw Invalid_input_error("box_surface: n must be >= 1");
  const Eigen::Vector3d a(lo.data()[0], lo.data()[1], lo.data()[2]), b(hi.data()[0], hi.data()[1], hi.data()[2]);
  if(!(b[0] > a[0] && b[1] > a[1] && b[2] > a[2])) throw Invalid_input_error("box_surface: empty box (need lo < hi)");
  std::vector<Eigen::Vector3d> p;
  std::vector<std::array<int, 3>> f;
  CGAL::LCT::box_surface(a, b, n, p, f);
  return py::make_tuple(points_out<3>(p), indices_out<3>(f));
}

// ---- metrics from a solution (CGAL/LCT/Hessian_recovery.h, CGAL/LCT/Metric_operations.h) ----

template <int D>
using Mat_d = Eigen::Matrix<double, D, D>;

/// an (n,) array of numbers (their finiteness is checked by the C++ entry points)
std::vector<double> to_values(const py::handle& h, const std::string& name)
{
  const Darray a = as_darray(h, name);
  if(a.ndim() != 1) throw Invalid_input_error(name + ": expected an (n,) array, got shape " + shape_of(a));
  const auto r = a.unchecked<1>();
  std::vector<double> v(std::size_t(a.shape(0)));
  for(py::ssize_t i = 0; i < a.shape(0); ++i) v[std::size_t(i)] = r(i);
  return v;
}

/// a non-empty mesh, its indices in range and its vertices finite: checked here for the C++
/// functions that index the arrays without checking them (grade_metrics, metric_complexity,
/// surface_hessian_metrics's tangent frames) or use the vertices' bounding box (the default
/// maximum_size), with the messages of CGAL::LCT::internal::check_simplices / check_p1_field
template <int DP, int K>
void check_mesh(const std::vector<Eigen::Matrix<double, DP, 1>>& p, const std::vector<std::array<int, K>>& s,
                const std::string& who)
{
  CGAL::LCT::internal::check_simplices<K>(p.size(), s, who);
  for(std::size_t i = 0; i < p.size(); ++i)
    if(!p[i].allFinite()) throw Invalid_input_error(who + ": vertex " + std::to_string(i) + " is not finite");
}

/// no simplex of zero volume (the point location of the transfers needs them all proper)
template <int D>
void check_not_degenerate(const std::vector<Eigen::Matrix<double, D, 1>>& p, const std::vector<std::array<int, D + 1>>& s,
                          const std::string& who)
{
  for(std::size_t t = 0; t < s.size(); ++t) {
    CGAL::LCT::internal::Simplex_points<D> P;
    for(int k = 0; k <= D; ++k) P[k] = p[s[t][k]];
    if(CGAL::LCT::internal::signed_volume<D>(P) == 0.)
      throw Invalid_input_error(who + ": simplex " + std::to_string(t) + " is degenerate");
  }
}

/// finite points to evaluate at (the point location casts their cell coordinates to int)
template <int D>
void check_targets(const std::vector<Eigen::Matrix<double, D, 1>>& q, const std::string& who)
{
  for(std::size_t i = 0; i < q.size(); ++i)
    if(!q[i].allFinite()) throw Invalid_input_error(who + ": target " + std::to_string(i) + " is not finite");
}

/// every tensor is SPD (CGAL::LCT::internal::is_spd); the i-th one is named `before + i + after`
template <int D>
void check_spd_each(const std::vector<Mat_d<D>>& M, const std::string& who, const std::string& before,
                    const std::string& after = "")
{
  for(std::size_t i = 0; i < M.size(); ++i)
    if(!CGAL::LCT::internal::is_spd<D>(M[i]))
      throw Invalid_input_error(who + ": " + before + std::to_string(i) + after +
                                (M[i].allFinite() ? " is not symmetric positive definite" : " is not finite"));
}

/// one SPD metric per vertex
template <int D>
void check_vertex_metrics(const std::vector<Mat_d<D>>& M, std::size_t n, const std::string& who)
{
  if(M.size() != n)
    throw Invalid_input_error(who + ": " + std::to_string(M.size()) + " metrics for " + std::to_string(n) + " vertices");
  check_spd_each<D>(M, who, "the metric of vertex ");
}

template <int D>
py::array_t<double> recover_hessians_d(const py::handle& points, const py::handle& simplices, const py::handle& values)
{
  const auto p = to_points<D>(points, "points");
  const auto s = to_indices<D + 1>(simplices, "simplices");
  const auto u = to_values(values, "values");
  std::vector<Mat_d<D>> H;
  {
    py::gil_scoped_release nogil;
    H = CGAL::LCT::recover_hessians<D>(p, s, u);
  }
  return tensors_out<D>(H);
}

py::array_t<double> recover_surface_hessians(const py::handle& points, const py::handle& triangles, const py::handle& values)
{
  const auto p = to_points<3>(points, "points");
  const auto t = to_indices<3>(triangles, "simplices");
  const auto u = to_values(values, "values");
  std::vector<Eigen::Matrix3d> H;
  {
    py::gil_scoped_release nogil;
    H = CGAL::LCT::recover_surface_hessians(p, t, u);
  }
  return tensors_out<3>(H);
}

/// the options of hessian_metrics and scale_metrics_to_complexity, from the Python keywords:
/// a number, or None (not given)
struct Metric_options
{
  std::optional<double> complexity, error, norm, hmin, hmax, anisotropy, gradation;
  explicit Metric_options(const py::dict& o)
    : complexity(get(o, "complexity")), error(get(o, "error")), norm(get(o, "norm")), hmin(get(o, "hmin")),
      hmax(get(o, "hmax")), anisotropy(get(o, "max_anisotropy")), gradation(get(o, "gradation"))
  {}
  static std::optional<double> get(const py::dict& o, const char* key)
  {
    if(!o.contains(key) || o[key].is_none()) return std::nullopt;
    return o[key].cast<double>();
  }
};

/// f(np .minimum_size .maximum_size .maximum_anisotropy .gradation), each of the four only when it
/// is given: the C++ side tells a given parameter from a default one (no gradation by default,
/// maximum_size defaults to the bounding-box diagonal). One instantiation per subset (16).
template <typename R, int I = 0, typename NP, typename F>
R with_bounds(const Metric_options& o, const NP& np, const F& f)
{
  if constexpr(I == 0)
    return o.hmin ? with_bounds<R, 1>(o, np.minimum_size(*o.hmin), f) : with_bounds<R, 1>(o, np, f);
  else if constexpr(I == 1)
    return o.hmax ? with_bounds<R, 2>(o, np.maximum_size(*o.hmax), f) : with_bounds<R, 2>(o, np, f);
  else if constexpr(I == 2)
    return o.anisotropy ? with_bounds<R, 3>(o, np.maximum_anisotropy(*o.anisotropy), f) : with_bounds<R, 3>(o, np, f);
  else if constexpr(I == 3)
    return o.gradation ? with_bounds<R, 4>(o, np.gradation(*o.gradation), f) : with_bounds<R, 4>(o, np, f);
  else
    return f(np);
}

/// f(np) with the named parameters of hessian_metrics(): norm_exponent, exactly one of
/// target_complexity and interpolation_error, then the bounds that are given
template <typename R, typename F>
R with_hessian_options(const Metric_options& o, const std::string& who, const F& f)
{
  if(o.complexity.has_value() == o.error.has_value())
    throw Invalid_input_error(who + ": give exactly one of complexity (target_complexity) and error (interpolation_error)");
  const auto np = lctp::norm_exponent(o.norm ? *o.norm : 2.);
  if(o.complexity) return with_bounds<R>(o, np.target_complexity(*o.complexity), f);
  return with_bounds<R>(o, np.interpolation_error(*o.error), f);
}

template <int D>
py::array_t<double> hessian_metrics_d(const py::handle& points, const py::handle& simplices, const py::handle& hessians,
                                      const py::dict& options)
{
  const auto p = to_points<D>(points, "points");
  const auto s = to_indices<D + 1>(simplices, "simplices");
  const auto H = to_tensors<D>(hessians, "hessians");
  const Metric_options o(options);
  check_mesh<D, D + 1>(p, s, "hessian_metrics");
  std::vector<Mat_d<D>> M;
  {
    py::gil_scoped_release nogil;
    M = with_hessian_options<std::vector<Mat_d<D>>>(
      o, "hessian_metrics", [&](const auto& np) { return CGAL::LCT::hessian_metrics<D>(p, s, H, np); });
  }
  return tensors_out<D>(M);
}

py::array_t<double> surface_hessian_metrics(const py::handle& points, const py::handle& triangles, const py::handle& hessians,
                                            const py::dict& options)
{
  const auto p = to_points<3>(points, "points");
  const auto t = to_indices<3>(triangles, "simplices");
  const auto H = to_tensors<3>(hessians, "hessians");
  const Metric_options o(options);
  check_mesh<3, 3>(p, t, "surface_hessian_metrics"); // before the C++ code's tangent frames index the points
  std::vector<Eigen::Matrix3d> M;
  {
    py::gil_scoped_release nogil;
    M = with_hessian_options<std::vector<Eigen::Matrix3d>>(
      o, "surface_hessian_metrics", [&](const auto& np) { return CGAL::LCT::surface_hessian_metrics(p, t, H, np); });
  }
  return tensors_out<3>(M);
}

template <int D>
py::array_t<double> intersect_metrics_d(const py::handle& m1, const py::handle& m2)
{
  const std::string who = "intersect_metrics";
  const auto A = to_tensors<D>(m1, "M1"), B = to_tensors<D>(m2, "M2");
  if(A.size() != B.size())
    throw Invalid_input_error(who + ": " + std::to_string(A.size()) + " metrics in M1 and " + std::to_string(B.size()) +
                              " in M2");
  check_spd_each<D>(A, who, "M1[", "]");
  check_spd_each<D>(B, who, "M2[", "]");
  std::vector<Mat_d<D>> R(A.size());
  for(std::size_t i = 0; i < A.size(); ++i) R[i] = CGAL::LCT::intersect_metrics<D>(A[i], B[i]);
  return tensors_out<D>(R);
}

template <int D>
py::array_t<double> bound_metrics_d(const py::handle& metrics, double hmin, double hmax, double max_anisotropy)
{
  const std::string who = "bound_metrics";
  const auto M = to_tensors<D>(metrics, "M");
  if(!(hmin >= 0) || !std::isfinite(hmin) || !(hmax > 0) || !(hmin <= hmax))
    throw Invalid_input_error(who + ": the size bounds must satisfy 0 <= hmin <= hmax, hmin finite and hmax > 0");
  if(!(max_anisotropy >= 1)) throw Invalid_input_error(who + ": max_anisotropy must be at least 1");
  check_spd_each<D>(M, who, "M[", "]");
  std::vector<Mat_d<D>> R(M.size());
  for(std::size_t i = 0; i < M.size(); ++i) R[i] = CGAL::LCT::bound_metric<D>(M[i], hmin, hmax, max_anisotropy);
  return tensors_out<D>(R);
}

template <int D>
py::tuple grade_metrics_d(const py::handle& points, const py::handle& simplices, const py::handle& metrics, double ratio)
{
  const std::string who = "grade_metrics";
  const auto p = to_points<D>(points, "points");
  const auto s = to_indices<D + 1>(simplices, "simplices");
  auto M = to_tensors<D>(metrics, "metrics");
  check_mesh<D, D + 1>(p, s, who);
  check_vertex_metrics<D>(M, p.size(), who);
  int sweeps;
  {
    py::gil_scoped_release nogil;
    sweeps = CGAL::LCT::grade_metrics<D, D + 1>(p, s, M, ratio);
  }
  return py::make_tuple(tensors_out<D>(M), sweeps);
}

template <int D>
double metric_complexity_d(const py::handle& points, const py::handle& simplices, const py::handle& metrics)
{
  const std::string who = "metric_complexity";
  const auto p = to_points<D>(points, "points");
  const auto s = to_indices<D + 1>(simplices, "simplices");
  const auto M = to_tensors<D>(metrics, "metrics");
  check_mesh<D, D + 1>(p, s, who);
  check_vertex_metrics<D>(M, p.size(), who);
  return CGAL::LCT::metric_complexity<D>(p, s, M);
}

template <int D>
py::array_t<double> scale_metrics_to_complexity_d(const py::handle& points, const py::handle& simplices,
                                                  const py::handle& metrics, double complexity, const py::dict& options)
{
  const std::string who = "scale_metrics_to_complexity";
  const auto p = to_points<D>(points, "points");
  const auto s = to_indices<D + 1>(simplices, "simplices");
  const auto M = to_tensors<D>(metrics, "metrics");
  const Metric_options o(options);
  check_mesh<D, D + 1>(p, s, who);
  std::vector<Mat_d<D>> R;
  {
    py::gil_scoped_release nogil;
    R = with_bounds<std::vector<Mat_d<D>>>(o, lctp::target_complexity(complexity), [&](const auto& np) {
      return CGAL::LCT::scale_metrics_to_complexity<D>(p, s, M, np);
    });
  }
  return tensors_out<D>(R);
}

template <int D>
py::array_t<double> transfer_field_d(const py::handle& points, const py::handle& simplices, const py::handle& values,
                                     const py::handle& targets)
{
  const std::string who = "transfer_field";
  const auto p = to_points<D>(points, "points");
  const auto s = to_indices<D + 1>(simplices, "simplices");
  const auto u = to_values(values, "values");
  const auto q = to_points<D>(targets, "targets");
  check_mesh<D, D + 1>(p, s, who);
  check_not_degenerate<D>(p, s, who);
  check_targets<D>(q, who);
  std::vector<double> r;
  {
    py::gil_scoped_release nogil;
    r = CGAL::LCT::transfer_field<D>(p, s, u, q);
  }
  return vector_out(r);
}

template <int D>
py::array_t<double> transfer_metrics_d(const py::handle& points, const py::handle& simplices, const py::handle& metrics,
                                       const py::handle& targets)
{
  // checked here with the 0-based messages of the other functions (Interpolated_metric_field
  // numbers its vertices and simplices from 1, as Medit does)
  const std::string who = "transfer_metrics";
  const auto p = to_points<D>(points, "points");
  const auto s = to_indices<D + 1>(simplices, "simplices");
  const auto M = to_tensors<D>(metrics, "metrics");
  const auto q = to_points<D>(targets, "targets");
  check_mesh<D, D + 1>(p, s, who);
  check_vertex_metrics<D>(M, p.size(), who);
  check_not_degenerate<D>(p, s, who);
  check_targets<D>(q, who);
  std::vector<Mat_d<D>> R;
  {
    py::gil_scoped_release nogil;
    R = CGAL::LCT::transfer_metrics<D>(p, s, M, q);
  }
  return tensors_out<D>(R);
}

} // namespace

PYBIND11_MODULE(_lct, m)
{
  m.doc() = "The C++ binding of LCT_mesh_optimization (use the package lct, not this module)";
  m.attr("__version__") = CGAL_LCT_VERSION;
  m.attr("cgal_version") = CGAL_VERSION_STR;

  // exceptions: Invalid_input_error -> lct.InvalidInputError (a ValueError), File_format_error
  // -> lct.FileFormatError (a subclass of it); every other C++ exception becomes RuntimeError
  static py::exception<Invalid_input_error> invalid(m, "InvalidInputError", PyExc_ValueError);
  static py::exception<CGAL::LCT::File_format_error> file_format(m, "FileFormatError", invalid.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if(p) std::rethrow_exception(p);
    } catch(const CGAL::LCT::File_format_error& e) {
      file_format(e.what());
    } catch(const Invalid_input_error& e) {
      invalid(e.what());
    } catch(const py::error_already_set&) {
      throw;
    } catch(const py::builtin_exception&) {
      throw;
    } catch(const std::bad_alloc&) {
      throw;
    } catch(const std::exception& e) {
      PyErr_SetString(PyExc_RuntimeError, (std::string("internal error: ") + e.what()).c_str());
    }
  });

  m.def("mesh_2d", &mesh_2d);
  m.def("optimize_2d", &optimize_2d);
  m.def("quality_2d", &quality_2d);
  m.def("remesh_surface", &remesh_surface);
  m.def("mesh_volume", &mesh_volume);
  m.def("optimize_volume", &optimize_volume);
  m.def("quality_3d", &quality_3d);
  m.def("evaluate_metric_2", &evaluate_metric<2>);
  m.def("evaluate_metric_3", &evaluate_metric<3>);
  m.def("metric_domain_2", &metric_domain<2>);
  m.def("metric_domain_3", &metric_domain<3>);
  m.def("check_tensors_2", &check_tensors<2>);
  m.def("check_tensors_3", &check_tensors<3>);
  m.def("box_surface", &box_surface);

  // metrics from a solution (lct/__init__.py dispatches on the shapes)
  m.def("recover_hessians_2", &recover_hessians_d<2>);
  m.def("recover_hessians_3", &recover_hessians_d<3>);
  m.def("recover_surface_hessians", &recover_surface_hessians);
  m.def("hessian_metrics_2", &hessian_metrics_d<2>);
  m.def("hessian_metrics_3", &hessian_metrics_d<3>);
  m.def("surface_hessian_metrics", &surface_hessian_metrics);
  m.def("intersect_metrics_2", &intersect_metrics_d<2>);
  m.def("intersect_metrics_3", &intersect_metrics_d<3>);
  m.def("bound_metrics_2", &bound_metrics_d<2>);
  m.def("bound_metrics_3", &bound_metrics_d<3>);
  m.def("grade_metrics_2", &grade_metrics_d<2>);
  m.def("grade_metrics_3", &grade_metrics_d<3>);
  m.def("metric_complexity_2", &metric_complexity_d<2>);
  m.def("metric_complexity_3", &metric_complexity_d<3>);
  m.def("scale_metrics_to_complexity_2", &scale_metrics_to_complexity_d<2>);
  m.def("scale_metrics_to_complexity_3", &scale_metrics_to_complexity_d<3>);
  m.def("transfer_field_2", &transfer_field_d<2>);
  m.def("transfer_field_3", &transfer_field_d<3>);
  m.def("transfer_metrics_2", &transfer_metrics_d<2>);
  m.def("transfer_metrics_3", &transfer_metrics_d<3>);
}
