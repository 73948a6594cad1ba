// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_OPTIMIZE_MESH_2_H
#define CGAL_LCT_OPTIMIZE_MESH_2_H

#include <CGAL/LCT/Named_function_parameters.h>
#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/internal/Triangle_optimizer.h>
#include <CGAL/Real_timer.h>
#include <CGAL/LCT/internal/Domain_2.h>
#include <CGAL/LCT/internal/Triangulation_2_conversion.h>
#include <CGAL/LCT/Scaled_metric_field.h>
#include <CGAL/LCT/Uniform_metric_field.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <array>
#include <map>
#include <set>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace LCT {

typedef internal::Iteration_info Iteration_info;

/*!
  \ingroup PkgLCTRef
  The default visitor: does nothing. A visitor is any object with
  `void after_iteration(const CGAL::LCT::Iteration_info&)`, called after each outer iteration
  (regularisation + relaxation) with the vertex count, the number of splits, collapses, flips and
  moves, the energy and the elapsed time.
*/
struct Null_visitor
{
  void after_iteration(const Iteration_info&) const {}
};

namespace internal {

template <typename NP>
Optimizer_options options_from_np(const NP& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace lnp = CGAL::LCT::internal_np;
  namespace cnp = CGAL::internal_np;
  Optimizer_options o;
  o.time_limit = choose_parameter(get_parameter(np, cnp::maximum_running_time), defaults::maximum_running_time);
  o.max_iterations = int(choose_parameter(get_parameter(np, cnp::number_of_iterations), defaults::number_of_iterations));
  o.convergence = choose_parameter(get_parameter(np, lnp::convergence_ratio), defaults::convergence_ratio);
  o.freeze_bound = choose_parameter(get_parameter(np, lnp::vertex_freeze_bound), defaults::vertex_freeze_bound);
  o.do_freeze = choose_parameter(get_parameter(np, lnp::freeze), defaults::freeze);
  o.target_edge_length = choose_parameter(get_parameter(np, lnp::target_edge_length), defaults::target_edge_length);
  o.edge_length_ratio = choose_parameter(get_parameter(np, lnp::edge_length_ratio), defaults::edge_length_ratio);
  o.refine = !choose_parameter(get_parameter(np, lnp::relaxation_only), false);
  o.quality_guard = choose_parameter(get_parameter(np, lnp::quality_guard), defaults::quality_guard);
  o.flip_area_floor = choose_parameter(get_parameter(np, lnp::flip_area_floor), defaults::flip_area_floor);
  o.valence_tolerance = choose_parameter(get_parameter(np, lnp::valence_flip_tolerance), defaults::valence_flip_tolerance);
  o.worst_element_target = choose_parameter(get_parameter(np, lnp::min_quality_target), defaults::min_quality_target);
  if(!(o.worst_element_target >= 0 && o.worst_element_target < 1))
    throw Invalid_input_error("min_quality_target must be in [0, 1)");
  if(!(o.time_limit >= 0)) throw Invalid_input_error("time_limit must be >= 0");
  o.max_vertices = choose_parameter(get_parameter(np, lnp::maximum_number_of_vertices), defaults::maximum_number_of_vertices);
  o.threads = int(choose_parameter(get_parameter(np, lnp::number_of_threads), defaults::number_of_threads));
  if(o.threads < 0) throw Invalid_input_error("number_of_threads must be >= 0 (0: every hardware thread)");
  if(o.max_iterations < 0) throw Invalid_input_error("max_iteration_number must be >= 0");
  if(!(o.target_edge_length > 0)) throw Invalid_input_error("target_edge_length must be positive");
  if(!(o.edge_length_ratio > 1)) throw Invalid_input_error("edge_length_ratio must be > 1");
  if(!(o.quality_guard >= 0 && o.quality_guard <= 1)) throw Invalid_input_error("quality_guard must be in [0, 1]");
  if(!(o.convergence >= 0)) throw Invalid_input_error("convergence must be >= 0");
  // no visitor: none is called, and the driver does not compute the energy it would report
  if(!parameters::is_default_parameter<NP, cnp::visitor_t>::value) {
    auto vis = choose_parameter(get_parameter(np, cnp::visitor), Null_visitor());
    o.visitor = [vis](const Iteration_info& i) { vis.after_iteration(i); };
  }
  return o;
}

/// a vertex count for messages ("3.2e+09"), also when it is not finite
inline std::string vertex_count_text(double n)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", n);
  return buf;
}

/// throws when the estimated vertex count `est` of a run is above `max_vertices` (0: no bound)
inline void check_vertex_estimate(double est, std::size_t max_vertices)
{
  if(max_vertices > 0 && !(est <= double(max_vertices)))
    throw Invalid_input_error("the metric asks for about " + vertex_count_text(est) +
                              " vertices over the domain, more than maximum_number_of_vertices (" +
                              std::to_string(max_vertices) + "): scale the metric down or raise the bound");
}

/// throws when a vertex target is above `max_vertices` (0: no bound)
inline void check_vertex_target(std::size_t target_vertices, std::size_t max_vertices)
{
  if(max_vertices > 0 && target_vertices > max_vertices)
    throw Invalid_input_error("number_of_vertices " + std::to_string(target_vertices) +
                              " is above maximum_number_of_vertices " + std::to_string(max_vertices));
}

/// integral of sqrt(det M) over the working mesh (a subdivided midpoint rule per triangle)
template <typename MetricField>
double integrate_sqrt_det(const Triangle_mesh_2& mesh, const MetricField& metric, std::size_t samples = 200000)
{
  const std::size_t nt = std::max<std::size_t>(1, mesh.number_of_triangles());
  const int n = std::max(1, int(std::sqrt(double(samples) / double(nt))));
  double I = 0;
  for(int t = 0; t < int(mesh.v.size()); ++t) {
    if(!mesh.alive[t]) continue;
    const Vec<2> a = mesh.point[mesh.v[t][0]], b = mesh.point[mesh.v[t][1]], c = mesh.point[mesh.v[t][2]];
    const double area = std::abs(signed_volume<2>({{a, b, c}})) / double(n * n);
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n - i; ++j) {
        // upright sub-triangle centroid
        Vec<2> x = a + (b - a) * ((i + 1. / 3) / n) + (c - a) * ((j + 1. / 3) / n);
        I += area * std::sqrt(std::max(0., metric(x).determinant()));
        if(i + j < n - 1) {
          x = a + (b - a) * ((i + 2. / 3) / n) + (c - a) * ((j + 2. / 3) / n);
          I += area * std::sqrt(std::max(0., metric(x).determinant()));
        }
      }
  }
  return I;
}

/// The samples of the estimate behind the maximum_number_of_vertices refusal: 64 per triangle
/// of the mesh it is integrated on, at least 2000 and at most 20000. The refusal is a courtesy
/// before the refinement starts; the bound itself is kept by the split pass, which stops at
/// maximum_number_of_vertices whatever the estimate said. A fixed 20000 made the estimate, not
/// the optimisation, the cost of small meshes (nine tenths of the 2D fuzz target's time).
inline std::size_t vertex_bound_samples(std::size_t triangles)
{
  return std::min<std::size_t>(20000, std::max<std::size_t>(2000, 64 * triangles));
}

/// Estimated number of vertices of a unit mesh for `metric` over the mesh's domain:
/// (number of unit equilateral triangles) / 2.
template <typename MetricField>
double estimate_vertex_count(const Triangle_mesh_2& mesh, const MetricField& metric, double L = 1.,
                             std::size_t samples = 200000)
{
  return integrate_sqrt_det(mesh, metric, samples) / (std::sqrt(3.) / 4. * L * L) / 2.;
}

/// Estimated number of vertices of a unit mesh for `metric` over a polygonal domain (the metric
/// integrated on the constrained triangulation of the loops' corners, with `samples` samples;
/// 0: vertex_bound_samples())
template <typename MetricField>
double estimate_polygon_vertex_count(const std::vector<Polygon_loop_2>& loops, const MetricField& metric, double L,
                                     std::size_t samples = 200000)
{
  Triangle_mesh_2 coarse; // the corners only: the domain, to integrate the metric over
  build_mesh_from_polygon(loops, Uniform_metric_field<2>(Eigen::Matrix2d::Identity() * 1e-12), L, coarse);
  return estimate_vertex_count(coarse, metric, L, samples == 0 ? vertex_bound_samples(coarse.number_of_triangles()) : samples);
}

/// The paper's initial mesh of a polygonal domain: the boundary split to metric length about L
/// (for the metric scaled to aim at `target_vertices` when non-zero), then the constrained
/// Delaunay triangulation of the boundary vertices.
/// With `max_vertices` > 0, a metric whose estimated vertex count over the domain (integrated on
/// the triangulation of the corners) is above it is refused before the boundary is split.
template <typename MetricField>
void build_initial_polygon_mesh(const std::vector<Polygon_loop_2>& loops, const MetricField& metric, double L,
                                std::size_t target_vertices, Triangle_mesh_2& mesh, std::size_t max_vertices = 0)
{
  check_vertex_target(target_vertices, max_vertices); // before the boundary is split for the scaled metric
  if(target_vertices == 0 && max_vertices == 0) {
    build_mesh_from_polygon(loops, metric, L, mesh);
    return;
  }
  if(target_vertices == 0) {
    check_vertex_estimate(estimate_polygon_vertex_count(loops, metric, L, 0), max_vertices);
    build_mesh_from_polygon(loops, metric, L, mesh);
    return;
  }
  const double s = double(target_vertices) / estimate_polygon_vertex_count(loops, metric, L);
  build_mesh_from_polygon(loops, Scaled_metric_field<MetricField>(metric, s), L, mesh);
}

/// Runs the optimizer; with a vertex target, the metric is scaled by s (vertex count ~ s in 2D),
/// starting from the integral estimate and corrected from the measured count until within 4%
/// (at most three runs; the closest result is kept). `stats` is summed over the runs.
template <typename MetricField>
Mesh_optimization_return_code run_optimizer(Triangle_mesh_2& mesh, const MetricField& metric,
                                            const Optimizer_options& o, std::size_t target_vertices,
                                            Optimizer_statistics* stats = nullptr)
{
  check_vertex_target(target_vertices, o.max_vertices);
  // refused before the refinement allocates anything: the metric's own vertex count
  if(target_vertices == 0 && o.refine && o.max_vertices > 0)
    check_vertex_estimate(estimate_vertex_count(mesh, metric, o.target_edge_length,
                                                vertex_bound_samples(mesh.number_of_triangles())),
                          o.max_vertices);
  if(target_vertices == 0) {
    Optimizer_2<MetricField> opt(mesh, metric, o);
    const Mesh_optimization_return_code rc = opt.run();
    if(stats) *stats = opt.statistics();
    return rc;
  }
  if(!o.refine) throw Invalid_input_error("number_of_vertices cannot be combined with relaxation_only");
  const double est = estimate_vertex_count(mesh, metric, o.target_edge_length);
  if(!(est > 0)) throw Invalid_input_error("the metric integrates to zero over the domain");
  return run_with_vertex_target(mesh, double(target_vertices) / est, o, target_vertices, stats,
                                [&metric](Triangle_mesh_2& m, double scale, const Optimizer_options& oa,
                                          Optimizer_statistics& st) {
                                  const Scaled_metric_field<MetricField> scaled(metric, scale);
                                  Optimizer_2<Scaled_metric_field<MetricField>> opt(m, scaled, oa);
                                  const Mesh_optimization_return_code rc = opt.run();
                                  st = opt.statistics();
                                  return rc;
                                });
}

} // namespace internal

/*!
  \ingroup PkgLCTRef
  Optimises a triangle mesh given as arrays (0-based, triangles of either consistent
  orientation). Boundary edges and `constrained_edges` are kept; vertices on a straight chain of
  them slide along it, the others (`corners` and chain ends) are fixed. On return the arrays hold
  the optimised mesh (counter-clockwise triangles).
  Named parameters: as `lct_optimize_mesh_2()`.
  \throws Invalid_input_error on invalid input (inverted/degenerate triangle, non-manifold edge,
  non-SPD metric, ...).
*/
template <typename MetricField, typename CGAL_NP_TEMPLATE_PARAMETERS>
Mesh_optimization_return_code
optimize_triangle_mesh_2(std::vector<Eigen::Vector2d>& points, std::vector<std::array<int, 3>>& triangles,
                         const std::vector<std::array<int, 2>>& constrained_edges, const MetricField& metric,
                         const CGAL_NP_CLASS& np = parameters::default_values(),
                         const std::vector<int>& corners = std::vector<int>(),
                         std::vector<std::array<int, 2>>* constrained_out = nullptr)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const std::size_t nv = choose_parameter(get_parameter(np, internal_np::number_of_vertices), std::size_t(0));
  internal::Triangle_mesh_2 mesh;
  internal::build_mesh_from_triangles(points, triangles, constrained_edges, mesh, corners);
  const Mesh_optimization_return_code rc = internal::run_optimizer(mesh, metric, internal::options_from_np(np), nv);
  internal::export_mesh(mesh, points, triangles, constrained_out);
  return rc;
}

/*!
  \ingroup PkgLCTRef
  Meshes a polygonal domain (first loop: outer boundary, further loops: holes; any orientation)
  from its boundary: the boundary segments are split to metric length about the target edge
  length, their vertices are triangulated by a constrained Delaunay triangulation (the paper's
  initial mesh), and the alternating LCT loop refines and relaxes it.
  \throws Invalid_input_error for an empty, zero-area, open or self-intersecting boundary.
*/
template <typename MetricField, typename CGAL_NP_TEMPLATE_PARAMETERS>
Mesh_optimization_return_code
mesh_polygon_2(const std::vector<std::vector<Eigen::Vector2d>>& loops, const MetricField& metric,
               std::vector<Eigen::Vector2d>& points, std::vector<std::array<int, 3>>& triangles,
               const CGAL_NP_CLASS& np = parameters::default_values(),
               std::vector<std::array<int, 2>>* boundary_edges = nullptr)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const std::size_t nv = choose_parameter(get_parameter(np, internal_np::number_of_vertices), std::size_t(0));
  internal::Optimizer_options o = internal::options_from_np(np);
  Real_timer setup;
  setup.start();
  internal::Triangle_mesh_2 mesh;
  internal::build_initial_polygon_mesh(loops, metric, o.target_edge_length, nv, mesh, o.refine ? o.max_vertices : 0);
  // maximum_running_time bounds the whole call: the start mesh's time (the boundary's
  // discretisation and triangulation, the vertex estimates) is taken from the optimiser's share
  // (a hostile metric's 41 641 boundary points took a fifth of a 0.5 s limit); a positive rest
  // however small, 0 meaning no limit
  if(o.time_limit > 0) o.time_limit = std::max(o.time_limit - setup.time(), 1e-6);
  const Mesh_optimization_return_code rc = internal::run_optimizer(mesh, metric, o, nv);
  internal::export_mesh(mesh, points, triangles, boundary_edges);
  return rc;
}

} // namespace LCT

namespace LCT {
namespace internal {

template <typename TrIn, typename TrOut, typename MetricField, typename NP>
Mesh_optimization_return_code lct_optimize_mesh_2_impl(const TrIn& in, TrOut& out, const MetricField& metric, const NP& np)
{
  static_assert(Is_triangulation_2<TrIn>::value, "lct_optimize_mesh_2: the input is not a CGAL 2D triangulation");
  static_assert(Is_triangulation_2<TrOut>::value, "lct_optimize_mesh_2: the output is not a CGAL 2D triangulation");
  std::vector<Eigen::Vector2d> pts;
  std::vector<std::array<int, 3>> tris;
  std::vector<std::array<int, 2>> cons, cons_out;
  triangulation_2_to_arrays(in, pts, tris, cons);
  if constexpr(!Is_constrained_triangulation_2<TrOut>::value)
    convex_border_loop(pts, tris); // the output can hold the result (the border is kept): checked before the work
  const Mesh_optimization_return_code rc = LCT::optimize_triangle_mesh_2(pts, tris, cons, metric, np, std::vector<int>(), &cons_out);
  if constexpr(Is_constrained_triangulation_2<TrOut>::value)
    arrays_to_constrained_triangulation_2(pts, tris, cons_out, out); // constrained: the domain's border and constraints
  else
    arrays_to_triangulation_2(pts, tris, out);
  return rc;
}

} // namespace internal
} // namespace LCT

/*!
  \ingroup PkgLCTRef
  Optimises the faces of a 2D triangulation for the metric `metric` by locally convex
  triangulation (Fu et al.\ 2014): alternating metric edge-length regularisation (split/collapse,
  ratio \f$ \beta \f$) with Newton relaxation of the vertices and energy-decreasing flips, in place.

  - On a `Constrained_triangulation_2` (or a class derived from it that is not Delaunay), the faces
    in the domain are optimised: those whose `is_in_domain()` is true when the face type has it (as
    with `Delaunay_mesh_face_base_2`), otherwise all finite faces. Constrained edges and the border
    of the domain are kept; vertices on them slide along the straight input segments; corners stay.
    Afterwards the object is a valid `Constrained_triangulation_2` (`is_valid()` holds); the faces
    of the optimised mesh are in the domain, the faces filling holes and concavities are not; the
    constrained edges are the domain's border, the input constraints and their pieces.
  - On a `Triangulation_2` of a point set, all finite faces are optimised; the convex hull is the
    border (its vertices slide along the hull edges, the hull corners stay). Afterwards the object
    is a valid `Triangulation_2`.

  In both cases the triangulation is rebuilt: vertex and face handles are invalidated. Every
  operation of the class stays available afterwards (`insert()`, `insert_constraint()`, `flip()`,
  `is_valid()`, ...); the mesh is not Delaunay.

  A `Delaunay_triangulation_2`, `Constrained_Delaunay_triangulation_2` (hence
  `Constrained_triangulation_plus_2` of one) or `Regular_triangulation_2` cannot hold the result
  without breaking its invariant (`insert()` and `refine_Delaunay_mesh_2()` would then fail or never
  return), so this call refuses them at compile time: use the overload with an output triangulation,
  `lct_optimize_mesh_2(cdt, ct, metric, np)`.

  \tparam Triangulation a `Constrained_triangulation_2` or `Triangulation_2` (not Delaunay)
  \tparam MetricField a model of `MetricField` with dimension 2

  \cgalNamedParamsBegin
    \cgalParamNBegin{time_limit} \cgalParamDescription{wall-clock time limit in seconds (`Real_timer`), 0 = none}
      \cgalParamType{double} \cgalParamDefault{0} \cgalParamNEnd
    \cgalParamNBegin{max_iteration_number} \cgalParamDescription{maximum number of outer iterations, 0 = up to 1000}
      \cgalParamType{std::size_t} \cgalParamDefault{0} \cgalParamNEnd
    \cgalParamNBegin{convergence} \cgalParamDescription{relaxation stops when the mean of the largest 1/500 vertex moves,
      in metric length, is below it} \cgalParamType{double} \cgalParamDefault{0.02} \cgalParamNEnd
    \cgalParamNBegin{freeze_bound} \cgalParamDescription{a vertex whose metric move is below it is frozen until a neighbour changes}
      \cgalParamType{double} \cgalParamDefault{0.01} \cgalParamNEnd
    \cgalParamNBegin{do_freeze} \cgalParamDescription{whether vertices freeze (see `freeze_bound`)}
      \cgalParamType{bool} \cgalParamDefault{true} \cgalParamNEnd
    \cgalParamNBegin{flip_area_floor} \cgalParamDescription{a flip or collapse is rejected when a new triangle's area is
      below this fraction of the bounding-box area} \cgalParamType{double} \cgalParamDefault{1e-8} \cgalParamNEnd
    \cgalParamNBegin{target_edge_length} \cgalParamDescription{target metric edge length \f$ L \f$}
      \cgalParamType{double} \cgalParamDefault{1} \cgalParamNEnd
    \cgalParamNBegin{edge_length_ratio} \cgalParamDescription{\f$ \beta \f$: split above \f$ \beta L \f$, collapse below \f$ L/\beta \f$}
      \cgalParamType{double} \cgalParamDefault{1.3} \cgalParamNEnd
    \cgalParamNBegin{relaxation_only} \cgalParamDescription{no split or collapse: the vertex count is kept}
      \cgalParamType{bool} \cgalParamDefault{false} \cgalParamNEnd
    \cgalParamNBegin{quality_guard} \cgalParamDescription{a move, flip or collapse may not lower the smallest metric
      quality \f$ \xi \f$ of the affected triangles below min(current, this bound); 0 = the paper's plain energy descent}
      \cgalParamType{double} \cgalParamDefault{0.3} \cgalParamNEnd
    \cgalParamNBegin{valence_flip_tolerance} \cgalParamDescription{once per outer iteration, flips that make
      valences more regular (6 inside, 4 on the border) are done when they raise the energy of the two triangles by at
      most this fraction (and pass the quality guard); negative = the paper's energy flips only}
      \cgalParamType{double} \cgalParamDefault{1.0} \cgalParamNEnd
    \cgalParamNBegin{min_quality_target} \cgalParamDescription{final worst-element pass: triangles whose xi is
      below it get quality-raising flips and vertex moves that maximise the smallest xi of the star (the 2D
      counterpart of the paper's sliver elimination); 0 disables it}
      \cgalParamType{double} \cgalParamDefault{0.7} \cgalParamNEnd
    \cgalParamNBegin{number_of_vertices} \cgalParamDescription{if non-zero, the metric is scaled so that the mesh
      gets about this many vertices (within a few percent); not with `relaxation_only`}
      \cgalParamType{std::size_t} \cgalParamDefault{0} \cgalParamNEnd
    \cgalParamNBegin{visitor} \cgalParamDescription{progress hook, see `CGAL::LCT::Null_visitor`}
      \cgalParamType{a class with `after_iteration(const Iteration_info&)`} \cgalParamDefault{`CGAL::LCT::Null_visitor`} \cgalParamNEnd
  \cgalNamedParamsEnd

  \return a `Mesh_optimization_return_code`
  \throws CGAL::LCT::Invalid_input_error on invalid input (non-SPD metric, degenerate face, empty domain)
*/
template <typename Triangulation, typename MetricField, typename CGAL_NP_TEMPLATE_PARAMETERS>
Mesh_optimization_return_code
lct_optimize_mesh_2(Triangulation& tr, const MetricField& metric, const CGAL_NP_CLASS& np = LCT::parameters::default_values())
{
  static_assert(!LCT::internal::Has_delaunay_invariant_2<Triangulation>::value,
                "lct_optimize_mesh_2(tr, metric): a Delaunay, constrained Delaunay or regular triangulation cannot hold the "
                "optimised mesh, which is not Delaunay. Write the result into a Constrained_triangulation_2 or a "
                "Triangulation_2: lct_optimize_mesh_2(input, output, metric, np)");
  static_assert(!LCT::internal::Is_constrained_triangulation_plus_2<Triangulation>::value,
                "lct_optimize_mesh_2(tr, metric): a Constrained_triangulation_plus_2 cannot hold the optimised mesh (its "
                "constraint hierarchy would not follow the rebuild). Write the result into a Constrained_triangulation_2: "
                "lct_optimize_mesh_2(input, output, metric, np)");
  static_assert(LCT::internal::Is_triangulation_2<Triangulation>::value,
                "lct_optimize_mesh_2(tr, metric): tr is not a CGAL 2D triangulation");
  return LCT::internal::lct_optimize_mesh_2_impl(tr, tr, metric, np);
}

/*!
  \ingroup PkgLCTRef
  Optimises the faces of the 2D triangulation `input` (any of `Triangulation_2`,
  `Delaunay_triangulation_2`, `Constrained_triangulation_2`, `Constrained_Delaunay_triangulation_2`
  and their derived classes; the faces and constraints taken as in the in-place overload) and writes
  the result into `output`, a `Constrained_triangulation_2` or a `Triangulation_2` (cleared first).
  `input` is not modified, so it keeps its invariants: a refined
  `Constrained_Delaunay_triangulation_2` can be refined again, and the optimised mesh lives in a
  class with no Delaunay invariant, where every operation stays valid.

  A `Triangulation_2` output holds only meshes of a convex domain without holes (for instance the
  result of a `Delaunay_triangulation_2` of a point set); other domains need a
  `Constrained_triangulation_2` output (`Invalid_input_error` otherwise).

  \tparam InputTriangulation a CGAL 2D triangulation
  \tparam OutputTriangulation a `Constrained_triangulation_2` or `Triangulation_2` (not Delaunay, not a
  `Constrained_triangulation_plus_2`, whose constraint hierarchy the rebuild would not keep)
  \tparam MetricField a model of `MetricField` with dimension 2
  Named parameters: as the in-place overload.
*/
template <typename InputTriangulation, typename OutputTriangulation, typename MetricField, typename CGAL_NP_TEMPLATE_PARAMETERS>
std::enable_if_t<LCT::internal::Is_triangulation_2<OutputTriangulation>::value, Mesh_optimization_return_code>
lct_optimize_mesh_2(const InputTriangulation& input, OutputTriangulation& output, const MetricField& metric,
                    const CGAL_NP_CLASS& np = LCT::parameters::default_values())
{
  static_assert(!LCT::internal::Has_delaunay_invariant_2<OutputTriangulation>::value,
                "lct_optimize_mesh_2(input, output, metric): the output cannot be a Delaunay, constrained Delaunay or regular "
                "triangulation (the optimised mesh is not Delaunay): use a Constrained_triangulation_2 or a Triangulation_2");
  static_assert(!LCT::internal::Is_constrained_triangulation_plus_2<OutputTriangulation>::value,
                "lct_optimize_mesh_2(input, output, metric): the output cannot be a Constrained_triangulation_plus_2 (its "
                "constraint hierarchy would not follow the rebuild): use a Constrained_triangulation_2");
  if(static_cast<const void*>(&input) == static_cast<const void*>(&output))
    throw LCT::Invalid_input_error("lct_optimize_mesh_2(input, output, metric): input and output are the same object");
  return LCT::internal::lct_optimize_mesh_2_impl(input, output, metric, np);
}

} // namespace CGAL

#endif // CGAL_LCT_OPTIMIZE_MESH_2_H
