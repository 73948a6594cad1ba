// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_OPTIMIZE_MESH_2_H
#define CGAL_LCT_OPTIMIZE_MESH_2_H

#include <CGAL/LCT/Named_function_parameters.h>
#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/internal/Optimizer_2.h>
#include <CGAL/LCT/internal/Domain_2.h>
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
  o.time_limit = choose_parameter(get_parameter(np, cnp::maximum_running_time), 0.);
  o.max_iterations = int(choose_parameter(get_parameter(np, cnp::number_of_iterations), 0));
  o.convergence = choose_parameter(get_parameter(np, lnp::convergence_ratio), 0.02);
  o.freeze_bound = choose_parameter(get_parameter(np, lnp::vertex_freeze_bound), 0.01);
  o.do_freeze = choose_parameter(get_parameter(np, lnp::freeze), true);
  o.target_edge_length = choose_parameter(get_parameter(np, lnp::target_edge_length), 1.);
  o.edge_length_ratio = choose_parameter(get_parameter(np, lnp::edge_length_ratio), 1.3);
  o.refine = !choose_parameter(get_parameter(np, lnp::relaxation_only), false);
  o.quality_guard = choose_parameter(get_parameter(np, lnp::quality_guard), 0.3);
  o.flip_area_floor = choose_parameter(get_parameter(np, lnp::flip_area_floor), 1e-8);
  o.valence_tolerance = choose_parameter(get_parameter(np, lnp::valence_flip_tolerance), 1.0);
  o.worst_element_target = choose_parameter(get_parameter(np, lnp::min_quality_target), 0.7);
  if(!(o.worst_element_target >= 0 && o.worst_element_target < 1))
    throw Invalid_input_error("min_quality_target must be in [0, 1)");
  if(!(o.time_limit >= 0)) throw Invalid_input_error("time_limit must be >= 0");
  if(o.max_iterations < 0) throw Invalid_input_error("max_iteration_number must be >= 0");
  if(!(o.target_edge_length > 0)) throw Invalid_input_error("target_edge_length must be positive");
  if(!(o.edge_length_ratio > 1)) throw Invalid_input_error("edge_length_ratio must be > 1");
  if(!(o.quality_guard >= 0 && o.quality_guard <= 1)) throw Invalid_input_error("quality_guard must be in [0, 1]");
  if(!(o.convergence >= 0)) throw Invalid_input_error("convergence must be >= 0");
  auto vis = choose_parameter(get_parameter(np, cnp::visitor), Null_visitor());
  o.visitor = [vis](const Iteration_info& i) { vis.after_iteration(i); };
  return o;
}

// does the face type have is_in_domain() (Delaunay_mesh_face_base_2)?
template <typename F, typename = void> struct Has_in_domain : std::false_type {};
template <typename F>
struct Has_in_domain<F, decltype(void(std::declval<F&>().is_in_domain()))> : std::true_type {};

template <typename FH>
bool face_in_domain(FH f, std::true_type) { return f->is_in_domain(); }
template <typename FH>
bool face_in_domain(FH, std::false_type) { return true; }
template <typename FH>
void set_face_in_domain(FH f, bool b, std::true_type) { f->set_in_domain(b); }
template <typename FH>
void set_face_in_domain(FH, bool, std::false_type) {}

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

/// Estimated number of vertices of a unit mesh for `metric` over the mesh's domain:
/// (number of unit equilateral triangles) / 2.
template <typename MetricField>
double estimate_vertex_count(const Triangle_mesh_2& mesh, const MetricField& metric, double L = 1.)
{
  return integrate_sqrt_det(mesh, metric) / (std::sqrt(3.) / 4. * L * L) / 2.;
}

/// The paper's initial mesh of a polygonal domain: the boundary split to metric length about L
/// (for the metric scaled to aim at `target_vertices` when non-zero), then the constrained
/// Delaunay triangulation of the boundary vertices.
template <typename MetricField>
void build_initial_polygon_mesh(const std::vector<Polygon_loop_2>& loops, const MetricField& metric, double L,
                                std::size_t target_vertices, Triangle_mesh_2& mesh)
{
  if(target_vertices == 0) {
    build_mesh_from_polygon(loops, metric, L, mesh);
    return;
  }
  Triangle_mesh_2 coarse; // the corners only: the domain, to integrate the metric over
  build_mesh_from_polygon(loops, Uniform_metric_field<2>(Eigen::Matrix2d::Identity() * 1e-12), L, coarse);
  const double s = double(target_vertices) / estimate_vertex_count(coarse, metric, L);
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
  const internal::Optimizer_options o = internal::options_from_np(np);
  internal::Triangle_mesh_2 mesh;
  internal::build_initial_polygon_mesh(loops, metric, o.target_edge_length, nv, mesh);
  const Mesh_optimization_return_code rc = internal::run_optimizer(mesh, metric, o, nv);
  internal::export_mesh(mesh, points, triangles, boundary_edges);
  return rc;
}

} // namespace LCT

/*!
  \ingroup PkgLCTRef
  Optimises the in-domain faces of a 2D constrained triangulation for the metric `metric` by
  locally convex triangulation (Fu et al. 2014): alternating metric edge-length regularisation
  (split/collapse, ratio \f$ \beta \f$) with Newton relaxation of the vertices and energy-decreasing
  flips. Constrained edges and the border of the domain are kept; vertices on them slide along
  the straight input segments; corners stay. Faces are in the domain if the face type has
  `is_in_domain()` and it returns true (as with `Delaunay_mesh_face_base_2`), otherwise all finite
  faces are.

  The triangulation is rebuilt: vertex and face handles are invalidated, the result is not
  Delaunay anymore (as after `Tetrahedral_remeshing`), and `cdt.is_valid()` may report so.

  \tparam CDT a `Constrained_Delaunay_triangulation_2` or `Constrained_triangulation_2`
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
template <typename CDT, typename MetricField, typename CGAL_NP_TEMPLATE_PARAMETERS>
Mesh_optimization_return_code
lct_optimize_mesh_2(CDT& cdt, const MetricField& metric, const CGAL_NP_CLASS& np = LCT::parameters::default_values())
{
  typedef typename CDT::Face Face;
  typedef LCT::internal::Has_in_domain<Face> Tag;
  typedef typename CDT::Vertex_handle Vertex_handle;
  typedef typename CDT::Geom_traits::Point_2 Point_2;
  if(cdt.dimension() != 2) throw LCT::Invalid_input_error("lct_optimize_mesh_2: the triangulation has no face (dimension < 2)");
  std::map<Vertex_handle, int> id;
  std::vector<Eigen::Vector2d> pts;
  std::vector<std::array<int, 3>> tris;
  std::vector<std::array<int, 2>> cons;
  auto index = [&](Vertex_handle v) {
    auto it = id.find(v);
    if(it != id.end()) return it->second;
    const int i = int(pts.size());
    id.emplace(v, i);
    pts.emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()));
    return i;
  };
  for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if(!LCT::internal::face_in_domain(f, Tag())) continue;
    tris.push_back({{index(f->vertex(0)), index(f->vertex(1)), index(f->vertex(2))}});
    for(int i = 0; i < 3; ++i)
      if(cdt.is_constrained(std::make_pair(f, i)))
        cons.push_back({{index(f->vertex(cdt.ccw(i))), index(f->vertex(cdt.cw(i)))}});
  }
  if(tris.empty()) throw LCT::Invalid_input_error("lct_optimize_mesh_2: empty domain (no face in the domain)");
  std::vector<std::array<int, 2>> cons_out;
  const Mesh_optimization_return_code rc =
    LCT::optimize_triangle_mesh_2(pts, tris, cons, metric, np, std::vector<int>(), &cons_out);
  // rebuild: constrained edges of the result (domain border, input constraints and their pieces)
  // stay constrained; every other mesh edge is forced by a temporary constraint, then unmarked
  std::set<std::pair<int, int>> keep;
  for(const auto& e : cons_out) keep.insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
  cdt.clear();
  std::vector<Vertex_handle> vh(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i) vh[i] = cdt.insert(Point_2(pts[i][0], pts[i][1]));
  std::set<std::pair<int, int>> edges;
  for(const auto& t : tris)
    for(int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  for(const auto& e : edges) cdt.insert_constraint(vh[e.first], vh[e.second]);
  std::set<std::array<int, 3>> tri_set;
  for(auto t : tris) { std::sort(t.begin(), t.end()); tri_set.insert(t); }
  std::map<Vertex_handle, int> nid;
  for(std::size_t i = 0; i < vh.size(); ++i) nid[vh[i]] = int(i);
  for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    std::array<int, 3> k = {{nid[f->vertex(0)], nid[f->vertex(1)], nid[f->vertex(2)]}};
    std::sort(k.begin(), k.end());
    LCT::internal::set_face_in_domain(f, tri_set.count(k) > 0, Tag());
    for(int i = 0; i < 3; ++i) {
      const int a = nid[f->vertex(cdt.ccw(i))], b = nid[f->vertex(cdt.cw(i))];
      if(!keep.count({std::min(a, b), std::max(a, b)})) f->set_constraint(i, false);
    }
  }
  for(auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    if(cdt.is_infinite(f)) LCT::internal::set_face_in_domain(f, false, Tag());
  return rc;
}

} // namespace CGAL

#endif // CGAL_LCT_OPTIMIZE_MESH_2_H
