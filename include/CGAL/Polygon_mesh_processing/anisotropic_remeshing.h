// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_POLYGON_MESH_PROCESSING_ANISOTROPIC_REMESHING_H
#define CGAL_POLYGON_MESH_PROCESSING_ANISOTROPIC_REMESHING_H

// Anisotropic surface remeshing by LCT (Fu et al. 2014, Sections 3.3, 3.4 and 4.2): the same
// drivers as the 2D mesher (Triangle_optimizer.h) over the surface adapter (Surface_geometry.h).

#include <CGAL/lct_optimize_mesh_2.h> // options_from_np, Null_visitor
#include <CGAL/LCT/Curvature_metric_field_3.h>
#include <CGAL/LCT/Named_function_parameters.h>
#include <CGAL/LCT/Scaled_metric_field.h>
#include <CGAL/LCT/internal/Surface_domain.h>
#include <CGAL/LCT/internal/Surface_geometry.h>
#include <CGAL/LCT/internal/Triangle_optimizer.h>
#include <CGAL/Mesh_optimization_return_code.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/LCT/internal/Self_intersection_check.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Constrained_placement.h>

#include <iterator>
#include <set>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

template <typename M, typename = void> struct Has_reference : std::false_type {};
template <typename M>
struct Has_reference<M, decltype(void(std::declval<const M&>().reference()))> : std::true_type {};

template <typename G, typename = void> struct Has_clear_keeping_maps : std::false_type {};
template <typename G>
struct Has_clear_keeping_maps<G, decltype(void(std::declval<G&>().clear_without_removing_property_maps()))> : std::true_type {};

/// estimated vertex count of a unit mesh of the reference surface for `metric` (tangent metric
/// at each reference triangle's centre): (number of unit equilateral triangles) / 2
template <typename MetricField>
double estimate_surface_vertex_count(const Reference_surface& ref, const MetricField& metric, double L = 1.)
{
  double I = 0.;
  for(const auto& f : ref.faces()) {
    const Vec<3> a = ref.points()[f[0]], b = ref.points()[f[1]], c = ref.points()[f[2]];
    const Local_triangle T = surface_local_triangle(a, b, c, Mat<3>(metric((a + b + c) / 3.)));
    I += std::abs(signed_volume<2>(T.P)) * std::sqrt(std::max(0., T.H.determinant()));
  }
  return I / (std::sqrt(3.) / 4. * L * L) / 2.;
}

/// statistics of a surface remeshing run
struct Surface_remeshing_statistics : Optimizer_statistics
{
  std::size_t input_vertices = 0, initial_vertices = 0;
  double simplification_seconds = 0.;
};

/// The array-level pipeline. `features` (in: feature edges of the input as vertex pairs; out: of
/// the result), `fixed` (vertices that never move; by index of the input). The reference
/// provides the projection; `tolerance` is absolute (0: no error control).
template <typename MetricField>
Mesh_optimization_return_code remesh_surface_arrays(std::vector<Vec<3>>& points, std::vector<std::array<int, 3>>& faces,
                                                    std::vector<Edge_key>& features, const std::vector<char>& fixed,
                                                    const MetricField& metric, const Reference_surface& reference,
                                                    double tolerance, const Optimizer_options& o,
                                                    std::size_t target_vertices, Optimizer_statistics* stats,
                                                    bool project = true, std::vector<int>* slots = nullptr)
{
  Triangle_mesh<3> m;
  build_surface_mesh(points, faces, std::set<Edge_key>(features.begin(), features.end()), fixed, m);
  if(slots) m.track_origin(); // the optimizer renumbers the vertices (memory order)
  Mesh_optimization_return_code rc;
  if(!o.refine) {
    // pure relaxation: the metric is scaled so that the mesh is a unit mesh for it (the vertex
    // count of a unit mesh equals the current count), which makes the convergence and freeze
    // bounds, given in metric lengths, meaningful whatever the scale of the input metric
    const double est = estimate_surface_vertex_count(reference, metric, o.target_edge_length);
    if(!(est > 0)) throw Invalid_input_error("the metric integrates to zero over the surface");
    const Scaled_metric_field<MetricField> scaled(metric, double(m.number_of_vertices()) / est);
    Surface_geometry<Scaled_metric_field<MetricField>> geom(scaled, reference, tolerance);
    geom.project_vertices = project;
    Triangle_optimizer<Surface_geometry<Scaled_metric_field<MetricField>>> opt(m, geom, o);
    rc = opt.run();
    if(stats) { *stats = opt.statistics(); stats->final_scale = scaled.scale(); }
  } else if(target_vertices == 0) {
    check_vertex_estimate(estimate_surface_vertex_count(reference, metric, o.target_edge_length), o.max_vertices);
    Surface_geometry<MetricField> geom(metric, reference, tolerance);
    geom.project_vertices = project;
    Triangle_optimizer<Surface_geometry<MetricField>> opt(m, geom, o);
    rc = opt.run();
    if(stats) *stats = opt.statistics();
  } else {
    const double est = estimate_surface_vertex_count(reference, metric, o.target_edge_length);
    if(!(est > 0)) throw Invalid_input_error("the metric integrates to zero over the surface");
    // the integral counts ideal unit triangles; the regularised meshes come out about 9% denser
    // (measured on fertility, fandisk, rocker-arm: +8 to +10% at the first attempt), so the first
    // scale is corrected by that much, which usually saves the second run
    const double density_correction = 0.91;
    rc = run_with_vertex_target(m, density_correction * double(target_vertices) / est, o, target_vertices, stats,
                                [&](Triangle_mesh<3>& mm, double scale, const Optimizer_options& oa, Optimizer_statistics& st) {
                                  const Scaled_metric_field<MetricField> scaled(metric, scale);
                                  Surface_geometry<Scaled_metric_field<MetricField>> geom(scaled, reference, tolerance);
                                  geom.project_vertices = project;
                                  Triangle_optimizer<Surface_geometry<Scaled_metric_field<MetricField>>> opt(mm, geom, oa);
                                  const Mesh_optimization_return_code r = opt.run();
                                  st = opt.statistics();
                                  return r;
                                });
  }
  export_surface_mesh(m, points, faces, &features, nullptr, slots);
  return rc;
}

/// simplification of a surface to about `target` vertices by CGAL's edge collapse
/// (Lindstrom-Turk), feature edges constrained (never collapsed, their vertices kept);
/// `input_index`: the input vertex each output vertex was (moved, unless fixed)
inline void simplify_surface(std::vector<Vec<3>>& points, std::vector<std::array<int, 3>>& faces,
                             std::vector<Edge_key>& features, std::vector<char>& fixed, std::size_t target,
                             std::vector<int>* input_index = nullptr)
{
  typedef CGAL::Simple_cartesian<double> SK;
  typedef CGAL::Surface_mesh<SK::Point_3> SM;
  typedef SM::Vertex_index VI;
  namespace SMS = CGAL::Surface_mesh_simplification;
  SM sm;
  std::vector<VI> vid;
  for(const auto& p : points) vid.push_back(sm.add_vertex(SK::Point_3(p[0], p[1], p[2])));
  for(const auto& f : faces)
    if(sm.add_face(vid[f[0]], vid[f[1]], vid[f[2]]) == SM::null_face())
      throw Invalid_input_error("the surface cannot be simplified: it is not an oriented 2-manifold");
  auto ecm = sm.add_property_map<SM::Edge_index, bool>("e:lct_constrained", false).first;
  for(const auto& e : features) {
    const auto h = sm.halfedge(vid[e.first], vid[e.second]);
    if(h != SM::null_halfedge()) put(ecm, sm.edge(h), true);
  }
  auto vfix = sm.add_property_map<SM::Vertex_index, bool>("v:lct_fixed", false).first;
  for(std::size_t i = 0; i < fixed.size() && i < vid.size(); ++i) vfix[vid[i]] = fixed[i] != 0;
  // closed triangle mesh: E = 3 (V - chi); chi = V - E + F
  const long chi = long(sm.number_of_vertices()) - long(sm.number_of_edges()) + long(sm.number_of_faces());
  const long E_target = std::max(6L, 3L * (long(target) - chi));
  SMS::Count_stop_predicate<SM> stop(std::size_t(E_target) + 1);
  typedef SMS::Constrained_placement<SMS::LindstromTurk_placement<SM>, decltype(ecm)> Placement;
  SMS::edge_collapse(sm, stop, CGAL::parameters::edge_is_constrained_map(ecm).get_placement(Placement(ecm)));
  std::unordered_map<VI, int> id;
  points.clear();
  faces.clear();
  std::vector<char> fx;
  if(input_index) input_index->clear();
  for(VI v : sm.vertices()) {
    id[v] = int(points.size());
    if(input_index) input_index->push_back(int(std::size_t(v))); // no garbage collection: v is its input index
    const auto& q = sm.point(v);
    points.emplace_back(q.x(), q.y(), q.z());
    fx.push_back(vfix[v] ? 1 : 0);
  }
  for(auto f : sm.faces()) {
    std::array<int, 3> t;
    int k = 0;
    for(VI v : vertices_around_face(sm.halfedge(f), sm)) t[k++] = id[v];
    faces.push_back(t);
  }
  features.clear();
  for(auto e : sm.edges())
    if(ecm[e]) features.push_back(edge_key(id[sm.vertex(e, 0)], id[sm.vertex(e, 1)]));
  fixed.swap(fx);
}

template <typename MetricField, typename NP>
Mesh_optimization_return_code remesh_surface_impl(std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3>>& faces,
                                                  std::vector<std::pair<int, int>>& feature_edges,
                                                  const std::vector<int>& fixed_vertices, const MetricField& metric,
                                                  const internal::Reference_surface& reference, const NP& np,
                                                  internal::Surface_remeshing_statistics* stats, bool freeze_border,
                                                  std::vector<int>* fixed_origin = nullptr);

} // namespace internal

/*!
  \ingroup PkgLCTRef
  Anisotropic remeshing of a triangle surface given as arrays (0-based, consistently oriented).
  `feature_edges` (vertex pairs) are kept as chains of edges along which vertices slide, on return
  the feature edges of the result; `fixed_vertices` never move. `metric` maps a point of
  \f$ \mathbb{R}^3 \f$ to a symmetric 3x3 tensor positive definite on the tangent planes;
  `reference` is the surface every vertex is projected onto. Named parameters: as
  `CGAL::Polygon_mesh_processing::anisotropic_remeshing()` (those about property maps aside).
*/
template <typename MetricField, typename NP = CGAL::parameters::Default_named_parameters>
Mesh_optimization_return_code remesh_surface(std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3>>& faces,
                                             std::vector<std::pair<int, int>>& feature_edges,
                                             const std::vector<int>& fixed_vertices, const MetricField& metric,
                                             const internal::Reference_surface& reference, const NP& np = CGAL::parameters::default_values(),
                                             internal::Surface_remeshing_statistics* stats = nullptr)
{
  return internal::remesh_surface_impl(points, faces, feature_edges, fixed_vertices, metric, reference, np, stats, false);
}

namespace internal {

/// remesh_surface(); `freeze_border`: the border edges and vertices stay as they are (patch
/// remeshing, where the patch's border is shared with the faces around it); `fixed_origin`: for
/// each output vertex, its input index if it is a fixed vertex, else -1
template <typename MetricField, typename NP>
Mesh_optimization_return_code remesh_surface_impl(std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3>>& faces,
                                                  std::vector<std::pair<int, int>>& feature_edges,
                                                  const std::vector<int>& fixed_vertices, const MetricField& metric,
                                                  const internal::Reference_surface& reference, const NP& np,
                                                  internal::Surface_remeshing_statistics* stats, bool freeze_border,
                                                  std::vector<int>* fixed_origin)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  internal::Optimizer_options o = internal::options_from_np(np);
  o.freeze_border = freeze_border;
  o.protect_constraints = choose_parameter(get_parameter(np, CGAL::internal_np::protect_constraints), false);
  const std::size_t target = choose_parameter(get_parameter(np, internal_np::number_of_vertices), std::size_t(0));
  internal::check_vertex_target(target, o.max_vertices); // before the simplification or the refinement allocates
  // the geometric error control inserts vertices: with a vertex budget it is off unless asked for
  const bool project = choose_parameter(get_parameter(np, CGAL::internal_np::do_project), true);
  // without projection the error splits could not lower the error: the error control is off
  const double rel_tol =
    project ? choose_parameter(get_parameter(np, internal_np::geometric_tolerance), target > 0 ? 0. : internal::defaults::surface_geometric_tolerance) : 0.;
  if(!(rel_tol >= 0)) throw Invalid_input_error("geometric_tolerance must be >= 0");
  internal::validate_surface(points, faces);
  std::vector<char> fixed(points.size(), 0);
  for(int v : fixed_vertices) {
    if(v < 0 || v >= int(points.size())) throw Invalid_input_error("fixed vertex index out of range");
    fixed[v] = 1;
  }
  std::vector<internal::Edge_key> features;
  for(const auto& e : feature_edges) {
    if(e.first < 0 || e.second < 0 || e.first >= int(points.size()) || e.second >= int(points.size()))
      throw Invalid_input_error("feature edge with a vertex index out of range");
    features.push_back(internal::edge_key(e.first, e.second));
  }
  if(o.protect_constraints)
    for(const auto& e : features) fixed[e.first] = fixed[e.second] = 1;
  internal::Surface_remeshing_statistics st;
  st.input_vertices = points.size();
  std::vector<int> input_index(points.size()); // the input vertex of each vertex of the start mesh
  for(std::size_t i = 0; i < points.size(); ++i) input_index[i] = int(i);
  if(target > 0 && target < points.size()) {
    // the paper's initial mesh: the reference simplified to the vertex count
    Real_timer t;
    t.start();
    internal::simplify_surface(points, faces, features, fixed, target, &input_index);
    st.simplification_seconds = t.time();
  } else if(target > points.size() && !o.refine) {
    throw Invalid_input_error("number_of_vertices above the input's count needs refinement (relaxation_only is set)");
  }
  st.initial_vertices = points.size();
  const std::size_t refine_target = (o.refine && target > 0) ? target : 0;
  internal::Optimizer_statistics os;
  std::vector<int> slots;
  const Mesh_optimization_return_code rc =
    internal::remesh_surface_arrays(points, faces, features, fixed, metric, reference, rel_tol * reference.bbox_diagonal(),
                                    o, refine_target, &os, project, fixed_origin ? &slots : nullptr);
  if(fixed_origin) {
    fixed_origin->assign(points.size(), -1);
    for(std::size_t i = 0; i < slots.size(); ++i) {
      const int s = slots[i]; // the start-mesh index (-1: inserted); a fixed vertex is never removed
      if(s >= 0 && s < int(fixed.size()) && fixed[s]) (*fixed_origin)[i] = input_index[s];
    }
  }
  static_cast<internal::Optimizer_statistics&>(st) = os;
  if(stats) *stats = st;
  feature_edges.assign(features.begin(), features.end());
  return rc;
}

} // namespace internal
} // namespace LCT

namespace Polygon_mesh_processing {

/*!
  \ingroup PkgLCTRef
  Anisotropic remeshing of the triangle surface `pmesh` by LCT (Fu et al.\ 2014), in the style of
  `isotropic_remeshing()`: the triangles follow `metric` (a `MetricField` for surfaces, for
  instance `CGAL::LCT::Curvature_metric_field_3`), vertices stay on the reference surface (AABB tree over a
  copy of its triangles), sharp features are kept as chains of edges.
  `faces` may be all the faces of `pmesh` or a patch of them: then only the patch is remeshed and
  its border (the edges shared with the other faces, and the mesh's border edges in the patch)
  stays exactly as it is, so that the result conforms with the untouched faces; the vertices are
  projected onto the patch (or onto `reference_mesh`). Vertex and face property maps other than
  the points are not kept (the mesh is rebuilt); `edge_is_constrained_map` is updated.

  Named parameters (CGAL's and `CGAL::LCT::parameters`):
  - `number_of_iterations` (outer iterations; default automatic), `maximum_running_time`,
  - `number_of_vertices`: below the input's count the input is first simplified to it (CGAL
    edge collapse, features kept: the paper's initial mesh); above it, the metric is scaled so
    that the regularisation reaches it (within 4%),
  - `relaxation_only` (default false): the vertex count is kept (the paper's comparison mode),
  - `target_edge_length` L (metric units, default 1), `edge_length_ratio` \f$ \beta \f$ (default 1.3),
  - `geometric_tolerance` \f$ \varepsilon \f$ relative to the reference's bounding-box diagonal (default
    \f$ 10^{-4} \f$; 0 disables the error control),
  - `edge_is_constrained_map` (feature edges, updated on output), else features are the edges
    whose face normals differ by at least `feature_angle` degrees (default 60; 0: none) and the
    border edges; `vertex_is_constrained_map` (fixed vertices); `protect_constraints` (feature
    vertices fixed, feature edges never split or collapsed),
  - `do_project` (default true): false leaves free vertices where the tangent-plane steps and
    the edge midpoints put them, without projecting them onto the reference (feature vertices
    still slide on their curves); the geometric error control is then off,
  - `reference_mesh` (a pointer to the surface to project onto, when it differs from `pmesh`),
  - `visitor` (`after_iteration(const CGAL::LCT::Iteration_info&)`), `quality_guard`,
    `valence_flip_tolerance`, `min_quality_target`, `convergence`, `freeze_bound`, `do_freeze`.

  \returns as CGAL's Mesh_3 optimizers.
  \throws CGAL::LCT::Invalid_input_error on bad input: not a triangle mesh, non-manifold,
  inconsistently oriented, degenerate or self-intersecting faces, a non-finite metric.
*/
template <typename FaceRange, typename MetricField, typename PolygonMesh, typename NP = CGAL::parameters::Default_named_parameters>
Mesh_optimization_return_code anisotropic_remeshing(const FaceRange& face_range, const MetricField& metric, PolygonMesh& pmesh,
                                                    const NP& np = CGAL::parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::vertex_descriptor vd;
  typedef typename GT::edge_descriptor ed;

  typedef typename GT::face_descriptor fd;
  if(num_faces(pmesh) == 0) throw LCT::Invalid_input_error("anisotropic_remeshing: empty mesh");
  if(!CGAL::is_triangle_mesh(pmesh)) throw LCT::Invalid_input_error("anisotropic_remeshing: not a triangle mesh");

  // arrays of the whole mesh (validated as a whole)
  std::vector<Eigen::Vector3d> all_points;
  std::vector<std::array<int, 3>> all_faces;
  LCT::Curvature_metric_field_3::to_arrays(pmesh, all_points, all_faces);
  LCT::internal::validate_surface(all_points, all_faces);
  LCT::internal::check_no_self_intersection(pmesh, "anisotropic_remeshing: the surface");
  std::unordered_map<vd, int> id;
  {
    int k = 0;
    for(vd v : vertices(pmesh)) id[v] = k++;
  }
  // the selection: the whole mesh, or a patch whose border (edges shared with unselected patch_faces,
  // and the mesh's own border edges in it) stays as it is
  std::unordered_map<fd, int> selected;
  for(fd f : face_range) selected.emplace(f, 0);
  if(selected.empty()) throw LCT::Invalid_input_error("anisotropic_remeshing: the face range is empty");
  const bool patch = selected.size() != std::size_t(num_faces(pmesh));
  std::vector<int> local(all_points.size(), -1), global;
  std::vector<Eigen::Vector3d> patch_points;
  std::vector<std::array<int, 3>> patch_faces;
  std::vector<char> face_selected;
  {
    int k = 0;
    for(fd f : faces(pmesh)) {
      const bool sel = selected.count(f) > 0;
      face_selected.push_back(sel ? 1 : 0);
      if(sel) {
        std::array<int, 3> t;
        for(int j = 0; j < 3; ++j) {
          const int g = all_faces[k][j];
          if(local[g] < 0) { local[g] = int(patch_points.size()); patch_points.push_back(all_points[g]); global.push_back(g); }
          t[j] = local[g];
        }
        patch_faces.push_back(t);
      }
      ++k;
    }
  }
  std::vector<std::pair<int, int>> border; // of the patch, in local indices
  if(patch)
    for(fd f : faces(pmesh)) {
      if(!selected.count(f)) continue;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh)) {
        const fd o = face(opposite(h, pmesh), pmesh);
        if(o == GT::null_face() || !selected.count(o))
          border.emplace_back(local[id[source(h, pmesh)]], local[id[target(h, pmesh)]]);
      }
    }
  // features
  std::vector<std::pair<int, int>> features;
  const bool has_ecm = !is_default_parameter<NP, CGAL::internal_np::edge_is_constrained_t>::value;
  auto ecm = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                              CGAL::Static_boolean_property_map<ed, false>());
  std::vector<std::pair<int, int>> kept_features; // global, outside the patch
  if(has_ecm) {
    for(ed e : edges(pmesh)) {
      if(!get(ecm, e)) continue;
      const int a = id[source(e, pmesh)], b = id[target(e, pmesh)];
      const auto h = halfedge(e, pmesh);
      const fd f0 = face(h, pmesh), f1 = face(opposite(h, pmesh), pmesh);
      const bool touches = (f0 != GT::null_face() && selected.count(f0)) || (f1 != GT::null_face() && selected.count(f1));
      if(touches) features.emplace_back(local[a], local[b]);
      else kept_features.emplace_back(a, b);
    }
  } else {
    const double angle = choose_parameter(get_parameter(np, LCT::internal_np::feature_angle), LCT::internal::defaults::feature_angle);
    if(!(angle >= 0 && angle <= 180)) throw LCT::Invalid_input_error("feature_angle must be in [0, 180] degrees");
    for(const auto& e : LCT::internal::detect_feature_edges(patch_points, patch_faces, angle)) features.push_back(e);
  }
  std::set<LCT::internal::Edge_key> given; // the features before the border is added (global indices)
  for(const auto& e : features) given.insert(LCT::internal::edge_key(global[e.first], global[e.second]));
  for(const auto& e : border) features.push_back(e);
  std::vector<int> fixed;
  auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                              CGAL::Static_boolean_property_map<vd, false>());
  for(vd v : vertices(pmesh))
    if(get(vcm, v) && local[id[v]] >= 0) fixed.push_back(local[id[v]]);
  std::vector<char> is_border(patch_points.size(), 0); // by local index
  for(const auto& e : border)
    for(int v : {e.first, e.second}) {
      fixed.push_back(v);
      is_border[v] = 1;
    }
  std::vector<int> origin; // per result vertex: its local input index if it is a fixed vertex

  // the reference: reference_mesh; else the patch (a copy), or the metric's own reference
  // (curvature field) or a copy of the input
  auto run = [&](const LCT::internal::Reference_surface& ref) {
    return LCT::internal::remesh_surface_impl(patch_points, patch_faces, features, fixed, metric, ref, np, nullptr, patch,
                                              &origin);
  };
  Mesh_optimization_return_code rc;
  const PolygonMesh* refmesh = choose_parameter(get_parameter(np, LCT::internal_np::reference_mesh), static_cast<const PolygonMesh*>(nullptr));
  if(refmesh) {
    std::vector<Eigen::Vector3d> rp;
    std::vector<std::array<int, 3>> rf;
    LCT::Curvature_metric_field_3::to_arrays(*refmesh, rp, rf);
    rc = run(LCT::internal::Reference_surface(rp, rf));
  } else if(patch) {
    rc = run(LCT::internal::Reference_surface(patch_points, patch_faces));
  } else {
    if constexpr(LCT::internal::Has_reference<MetricField>::value) rc = run(metric.reference());
    else rc = run(LCT::internal::Reference_surface(patch_points, patch_faces));
  }

  // write back: the vertices and patch_faces outside the patch (its border included), then the result
  std::vector<int> new_id(all_points.size(), -1);
  std::vector<Eigen::Vector3d> out_points;
  for(std::size_t g = 0; g < all_points.size(); ++g)
    if(local[g] < 0) { new_id[g] = int(out_points.size()); out_points.push_back(all_points[g]); }
  // the border vertices of the patch, tracked by index through the remeshing (they never move)
  std::vector<int> border_global(patch_points.size(), -1); // per result vertex: its global index
  for(std::size_t i = 0; i < patch_points.size(); ++i)
    if(origin[i] >= 0 && is_border[origin[i]]) border_global[i] = global[origin[i]];
  for(std::size_t i = 0; i < patch_points.size(); ++i)
    if(border_global[i] >= 0) { new_id[border_global[i]] = int(out_points.size()); out_points.push_back(all_points[border_global[i]]); }
  std::vector<int> result_id(patch_points.size());
  for(std::size_t i = 0; i < patch_points.size(); ++i) {
    if(border_global[i] >= 0) result_id[i] = new_id[border_global[i]];
    else { result_id[i] = int(out_points.size()); out_points.push_back(patch_points[i]); }
  }
  std::vector<std::array<int, 3>> out_faces;
  for(std::size_t k = 0; k < all_faces.size(); ++k)
    if(!face_selected[k]) out_faces.push_back({{new_id[all_faces[k][0]], new_id[all_faces[k][1]], new_id[all_faces[k][2]]}});
  for(const auto& f : patch_faces) out_faces.push_back({{result_id[f[0]], result_id[f[1]], result_id[f[2]]}});
  if constexpr(LCT::internal::Has_clear_keeping_maps<PolygonMesh>::value) pmesh.clear_without_removing_property_maps();
  else CGAL::clear(pmesh);
  auto vpm = get(CGAL::vertex_point, pmesh);
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point_3;
  std::vector<vd> nv;
  nv.reserve(out_points.size());
  for(const auto& p : out_points) {
    const vd v = add_vertex(pmesh);
    put(vpm, v, Point_3(p[0], p[1], p[2]));
    nv.push_back(v);
  }
  for(const auto& f : out_faces) {
    const std::array<vd, 3> vs = {{nv[f[0]], nv[f[1]], nv[f[2]]}};
    if(CGAL::Euler::add_face(vs, pmesh) == GT::null_face())
      throw LCT::Invalid_input_error("anisotropic_remeshing: internal error, the result is not a 2-manifold");
  }
  if constexpr(!std::is_same<decltype(ecm), CGAL::Static_boolean_property_map<ed, false>>::value) {
    for(ed e : edges(pmesh)) put(ecm, e, false);
    auto mark = [&](int a, int b) {
      const auto h = halfedge(nv[a], nv[b], pmesh);
      if(h.second) put(ecm, edge(h.first, pmesh), true);
    };
    for(const auto& e : features) {
      // a border edge of the patch is a feature only if it was one
      const int ga = border_global[e.first], gb = border_global[e.second];
      if(patch && ga >= 0 && gb >= 0 && !given.count(LCT::internal::edge_key(ga, gb))) continue;
      mark(result_id[e.first], result_id[e.second]);
    }
    for(const auto& e : kept_features) mark(new_id[e.first], new_id[e.second]);
  }
  return rc;
}

/*!
  \ingroup PkgLCTRef
  The same with the curvature metric of the reference (`reference_mesh`, else `pmesh` itself):
  `CGAL::LCT::Curvature_metric_field_3`.
*/
template <typename FaceRange, typename PolygonMesh, typename NP = CGAL::parameters::Default_named_parameters>
Mesh_optimization_return_code anisotropic_remeshing(const FaceRange& face_range, PolygonMesh& pmesh,
                                                    const NP& np = CGAL::parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const PolygonMesh* refmesh = choose_parameter(get_parameter(np, LCT::internal_np::reference_mesh), static_cast<const PolygonMesh*>(nullptr));
  const LCT::Curvature_metric_field_3 metric(refmesh ? *refmesh : pmesh);
  return anisotropic_remeshing(face_range, metric, pmesh, np);
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_ANISOTROPIC_REMESHING_H
