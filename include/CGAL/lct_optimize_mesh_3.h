// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_OPTIMIZE_MESH_3_H
#define CGAL_LCT_OPTIMIZE_MESH_3_H

#include <CGAL/lct_optimize_mesh_2.h> // Null_visitor, Iteration_info, options_from_np
#include <CGAL/LCT/Named_function_parameters.h>
#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/internal/Mesh_domain_projection_3.h>
#include <CGAL/LCT/internal/Tet_domain_3.h>
#include <CGAL/LCT/internal/Tet_optimizer_3.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/Mesh_3/tet_soup_to_c3t3.h>
#include <CGAL/Triangulation_3.h>

#include <array>
#include <functional>
#include <memory>
#include <type_traits>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTRef
  A tetrahedral mesh as arrays (0-based): the input and output of the array-level volume entry
  points. `boundary_faces` are oriented outwards, with their surface patch in `boundary_patches`
  (output only; they include the faces between two subdomains, oriented outwards from the smaller
  subdomain index);
  `tensors` are the metric tensors at the vertices (output only).
*/
struct Tetrahedral_mesh_3
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 4>> tetrahedra;
  std::vector<int> subdomains; ///< per tetrahedron; empty = all 1
  std::vector<std::array<int, 3>> boundary_faces;
  std::vector<int> boundary_patches;
  std::vector<Eigen::Matrix3d> tensors;
  /// per vertex (output only): 3 interior, 2 on a boundary patch, 1 on a feature curve, 0 corner
  std::vector<int> dimensions;
};

/*!
  \ingroup PkgLCTRef
  What the volume drivers did: the counts of the generic driver and of the volume operations,
  the sliver counts before and after the sliver pass.
*/
struct Volume_statistics
{
  internal::Optimizer_statistics optimizer;
  internal::Tet_statistics tetrahedra;
};

namespace internal {

template <typename NP>
void volume_options_from_np(const NP& np, Optimizer_options& o, Tet_options& to, std::size_t& target_vertices,
                            double& feature_angle)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace lnp = CGAL::LCT::internal_np;
  o = options_from_np(np);
  // calibrated: the paper's vertex density on Figs. 14 and 15 (L = 1 gives about 18% more
  // vertices, mean metric edge length 0.98-1.02); see the manual
  o.target_edge_length = choose_parameter(get_parameter(np, lnp::target_edge_length), 1.07);
  if(!(o.target_edge_length > 0)) throw Invalid_input_error("target_edge_length must be positive");
  o.edge_length_ratio = choose_parameter(get_parameter(np, lnp::edge_length_ratio), 1.5);
  if(!(o.edge_length_ratio > 1)) throw Invalid_input_error("edge_length_ratio must be > 1");
  o.quality_guard = choose_parameter(get_parameter(np, lnp::quality_guard), 0.1);
  if(!(o.quality_guard >= 0 && o.quality_guard <= 1)) throw Invalid_input_error("quality_guard must be in [0, 1]");
  to.sliver_bound = choose_parameter(get_parameter(np, lnp::sliver_bound), 15.);
  if(!(to.sliver_bound >= 0 && to.sliver_bound < 70.6)) throw Invalid_input_error("sliver_bound must be in [0, 70.5] degrees");
  to.sliver_pass = to.sliver_bound > 0;
  to.boundary_tolerance = choose_parameter(get_parameter(np, lnp::geometric_tolerance), 3e-3);
  if(!(to.boundary_tolerance >= 0)) throw Invalid_input_error("geometric_tolerance must be >= 0");
  target_vertices = choose_parameter(get_parameter(np, lnp::number_of_vertices), std::size_t(0));
  feature_angle = choose_parameter(get_parameter(np, lnp::feature_angle), 60.);
}

/// integral of sqrt(det M) over the mesh (four-point rule per tetrahedron)
template <typename MetricField>
double integrate_sqrt_det_3(const Tet_mesh_3& m, const MetricField& metric)
{
  double I = 0.;
  for(int t = 0; t < int(m.tet.size()); ++t) {
    if(!m.alive[t]) continue;
    const auto P = m.points(m.tet[t]);
    const double v = std::abs(signed_volume<3>(P));
    const Vec<3> c = (P[0] + P[1] + P[2] + P[3]) / 4.;
    double s = 0.;
    for(int i = 0; i < 4; ++i) s += std::sqrt(std::max(0., Mat<3>(metric(Vec<3>(0.4 * c + 0.6 * P[i]))).determinant()));
    I += v * s / 4.;
  }
  return I;
}

/// the optimisation of a working mesh, with the vertex-count targeting when asked
template <typename MetricField>
Mesh_optimization_return_code optimize_tet_mesh(Tet_mesh_3& mesh, const Volume_boundary_3& b, const MetricField& metric,
                                                const Optimizer_options& o, const Tet_options& to,
                                                std::size_t target_vertices, Volume_statistics* stats)
{
  auto run = [&](Tet_mesh_3& m, double scale, const Optimizer_options& oa, Optimizer_statistics& st) {
    Tet_optimizer_3<MetricField> opt(m, b, metric, oa, to, scale);
    const Mesh_optimization_return_code rc = opt.run();
    st = opt.statistics();
    if(stats) stats->tetrahedra = opt.tet_statistics();
    return rc;
  };
  if(target_vertices == 0 || !o.refine) {
    Optimizer_statistics st;
    const Mesh_optimization_return_code rc = run(mesh, 1., o, st);
    if(stats) stats->optimizer = st;
    return rc;
  }
  // a regular unit tetrahedron has volume 1/(6 sqrt 2); about 5.5 tetrahedra per vertex
  const double L = o.target_edge_length;
  const double n1 = integrate_sqrt_det_3(mesh, metric) * 6. * std::sqrt(2.) / 5.5 / (L * L * L);
  const double scale0 = std::pow(double(target_vertices) / std::max(1., n1), 2. / 3.);
  Optimizer_statistics st;
  const Mesh_optimization_return_code rc =
    run_with_vertex_target(mesh, scale0, o, target_vertices, &st, run, 2. / 3.);
  if(stats) stats->optimizer = st;
  return rc;
}

inline void export_tet_mesh(const Tet_mesh_3& m, Tetrahedral_mesh_3& out)
{
  std::vector<int> old_index;
  m.export_arrays(out.points, out.tetrahedra, &out.subdomains, &out.boundary_faces, &out.boundary_patches, &out.tensors,
                  &old_index);
  out.dimensions.clear();
  for(int v : old_index) out.dimensions.push_back(3 - int(m.kind[v]));
}

// what the cell and vertex bases of a triangulation offer
template <typename T, typename = void> struct is_c3t3 : std::false_type {};
template <typename T> struct is_c3t3<T, std::void_t<typename T::Cells_in_complex_iterator>> : std::true_type {};
template <typename C, typename = void> struct has_subdomain_index : std::false_type {};
template <typename C>
struct has_subdomain_index<C, std::void_t<decltype(std::declval<C&>().set_subdomain_index(std::declval<const C&>().subdomain_index()))>>
  : std::true_type {};
template <typename V, typename = void> struct has_set_dimension : std::false_type {};
template <typename V> struct has_set_dimension<V, std::void_t<decltype(std::declval<V&>().set_dimension(0))>> : std::true_type {};

/// The subdomains of a triangulation's cells: with a subdomain index in the cell base, the cells
/// of index `Subdomain_index()` are outside and the others get keys 1, 2, ... by index; without,
/// every finite cell is inside with key 1
template <typename Cell, bool = has_subdomain_index<Cell>::value>
struct Cell_subdomains
{
  bool in_domain(const Cell&) const { return true; }
  int key(const Cell&) { return 1; }
  void set(Cell&, int) const {}
};
template <typename Cell>
struct Cell_subdomains<Cell, true>
{
  typedef std::decay_t<decltype(std::declval<Cell&>().subdomain_index())> Subdomain_index;
  std::vector<Subdomain_index> index; // by key - 1
  bool in_domain(const Cell& c) const { return !(c.subdomain_index() == Subdomain_index()); }
  int key(const Cell& c)
  {
    for(std::size_t k = 0; k < index.size(); ++k) if(index[k] == c.subdomain_index()) return int(k) + 1;
    index.push_back(c.subdomain_index());
    return int(index.size());
  }
  void set(Cell& c, int key) const { c.set_subdomain_index(key == 0 ? Subdomain_index() : index.at(std::size_t(key - 1))); }
};

/// the domain cells of a triangulation (see Cell_subdomains) as arrays, positively oriented
template <typename Tr, typename Subdomains>
void domain_cells_to_arrays(const Tr& tr, Subdomains& subdomains, Tetrahedral_mesh_3& mesh)
{
  std::map<typename Tr::Vertex_handle, int> id;
  mesh = Tetrahedral_mesh_3();
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    if(!subdomains.in_domain(*c)) continue;
    std::array<int, 4> t;
    for(int k = 0; k < 4; ++k) {
      const auto v = c->vertex(k);
      auto it = id.find(v);
      if(it == id.end()) {
        const auto& p = tr.point(v);
        mesh.points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
        it = id.emplace(v, int(mesh.points.size()) - 1).first;
      }
      t[k] = it->second;
    }
    if(signed_volume<3>({{mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]}}) < 0) std::swap(t[2], t[3]);
    mesh.tetrahedra.push_back(t);
    mesh.subdomains.push_back(subdomains.key(*c));
  }
}

/// Replaces the cells of `tr` by the tetrahedra `tets` (positively oriented) on the vertices
/// `pts`; the infinite cells close the boundary, as CGAL::build_triangulation() does, for any
/// triangulation (no Mesh_3 cell base needed). `vh[i]` is the handle of `pts[i]`.
template <typename Tr>
void rebuild_triangulation_3(Tr& tr, const std::vector<Eigen::Vector3d>& pts, const std::vector<std::array<int, 4>>& tets,
                             std::vector<typename Tr::Vertex_handle>& vh)
{
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename Tr::Cell_handle Cell_handle;
  typedef typename Tr::Geom_traits::Point_3 Bare_point;
  tr.tds().clear();
  const Vertex_handle inf = tr.tds().create_vertex();
  tr.set_infinite_vertex(inf);
  vh.clear();
  for(const auto& x : pts) {
    const Vertex_handle v = tr.tds().create_vertex();
    v->set_point(typename Tr::Point(Bare_point(x[0], x[1], x[2])));
    vh.push_back(v);
  }
  std::map<std::array<Vertex_handle, 3>, std::vector<std::pair<Cell_handle, int>>> facets;
  auto add = [&](Cell_handle c, int i) {
    std::array<Vertex_handle, 3> f = {{c->vertex((i + 1) % 4), c->vertex((i + 2) % 4), c->vertex((i + 3) % 4)}};
    std::sort(f.begin(), f.end());
    auto& l = facets[f];
    if(l.size() >= 2) throw std::runtime_error("rebuild_triangulation_3: a facet of more than two cells");
    l.emplace_back(c, i);
  };
  for(const auto& t : tets) {
    const Cell_handle c = tr.tds().create_cell(vh[t[0]], vh[t[1]], vh[t[2]], vh[t[3]]);
    for(int j = 0; j < 4; ++j) {
      if(vh[t[j]]->cell() == Cell_handle()) vh[t[j]]->set_cell(c);
      add(c, j);
    }
  }
  std::vector<std::pair<Cell_handle, int>> open;
  for(const auto& kv : facets)
    if(kv.second.size() == 1) open.push_back(kv.second[0]);
  for(const auto& ci : open) {
    const Cell_handle c = ci.first;
    const int i = ci.second;
    // the orientation of CGAL::build_infinite_cells()
    const Cell_handle o = (i == 0 || i == 2)
                            ? tr.tds().create_cell(inf, c->vertex((i + 2) % 4), c->vertex((i + 1) % 4), c->vertex((i + 3) % 4))
                            : tr.tds().create_cell(inf, c->vertex((i + 3) % 4), c->vertex((i + 1) % 4), c->vertex((i + 2) % 4));
    if(inf->cell() == Cell_handle()) inf->set_cell(o);
    for(int j = 0; j < 4; ++j) add(o, j);
  }
  tr.tds().set_dimension(3);
  for(const auto& kv : facets) {
    if(kv.second.size() != 2) throw std::runtime_error("rebuild_triangulation_3: the boundary is not closed");
    tr.tds().set_adjacency(kv.second[0].first, kv.second[0].second, kv.second[1].first, kv.second[1].second);
  }
}

} // namespace internal

/*!
  \ingroup PkgLCTRef
  LCT optimisation of a tetrahedral mesh given as arrays (Sections 3.3-3.4 of Fu et al.\ 2014):
  alternating metric edge split/collapse and relaxation (Newton vertex updates with line search,
  energy-decreasing 2-3 flips and edge removals), then the sliver pass. The boundary is the
  mesh's own boundary faces: boundary vertices slide on it (projected through AABB trees), vertices
  on its sharp edges (`feature_angle`, default 60 degrees) slide along them, corners are fixed.
  With several `subdomains`, the faces between two subdomains (internal interfaces) are
  constrained like the boundary: their vertices slide on them, no flip crosses them, every
  tetrahedron keeps its subdomain, and the edges where the interfaces meet the boundary (or each
  other) are feature curves. The result replaces `mesh` (tensors filled in; interface faces are
  in `boundary_faces`, once, oriented outwards from the smaller subdomain index).

  Named parameters: `time_limit`, `max_iteration_number`, `convergence`, `freeze_bound`,
  `do_freeze`, `target_edge_length` (1.07, calibrated to the paper's density), `edge_length_ratio` (beta, 1.5), `relaxation_only`
  (false; true keeps the vertex count: the paper's "MMG3D-LCT" mode), `number_of_vertices`,
  `sliver_bound` (15 degrees; 0 disables the sliver pass), `feature_angle` (60),
  `geometric_tolerance` (3e-3, relative to the bounding-box diagonal: how far a boundary change
  (collapse, 2-2 flip, sliver removal) may move the boundary away from the input surface; about
  MMG3D's default Hausdorff bound of 0.01 on a unit domain, looser than the surface remesher's
  1e-4 so that a boundary finer than the metric can coarsen), `quality_guard` (0.1), `flip_area_floor` (1e-8 of the bounding-box
  volume), `visitor`.

  \throws Invalid_input_error on an empty mesh, an inverted or degenerate tetrahedron, a
  non-manifold face, an index out of range, a non-finite point or a non-SPD metric
*/
template <typename MetricField, typename CGAL_NP_TEMPLATE_PARAMETERS>
Mesh_optimization_return_code optimize_tetrahedral_mesh(Tetrahedral_mesh_3& mesh, const MetricField& metric,
                                                        const CGAL_NP_CLASS& np = parameters::default_values(),
                                                        Volume_statistics* stats = nullptr)
{
  internal::Optimizer_options o;
  internal::Tet_options to;
  std::size_t target = 0;
  double feature_angle = 60.;
  internal::volume_options_from_np(np, o, to, target, feature_angle);
  internal::Volume_boundary_3 b;
  internal::Tet_mesh_3 m = internal::tet_mesh_from_tetrahedra(mesh.points, mesh.tetrahedra, mesh.subdomains, feature_angle, b);
  const Mesh_optimization_return_code rc = internal::optimize_tet_mesh(m, b, metric, o, to, target, stats);
  internal::export_tet_mesh(m, mesh);
  return rc;
}

/*!
  \ingroup PkgLCTRef
  The cells in a `Mesh_complex_3_in_triangulation_3` as arrays (positively oriented, subdomains
  numbered 1, 2, ... in order of appearance): for instance to compute a quality report with
  `compute_quality_report_3()` or to write a file.
*/
template <typename C3T3>
std::enable_if_t<internal::is_c3t3<C3T3>::value, Tetrahedral_mesh_3> tetrahedral_mesh_of(const C3T3& c3t3)
{
  // a cell is in the complex when its subdomain index is not the default one
  internal::Cell_subdomains<typename C3T3::Triangulation::Cell> cells;
  Tetrahedral_mesh_3 mesh;
  internal::domain_cells_to_arrays(c3t3.triangulation(), cells, mesh);
  return mesh;
}

/*!
  \ingroup PkgLCTRef
  The domain cells of a `Triangulation_3` as arrays: every finite cell, or the cells of non-zero
  subdomain index when the cell base has one (as `lct_optimize_mesh_3()` on a triangulation).
*/
template <typename GT, typename TDS, typename SLDS>
Tetrahedral_mesh_3 tetrahedral_mesh_of(const Triangulation_3<GT, TDS, SLDS>& tr)
{
  internal::Cell_subdomains<typename Triangulation_3<GT, TDS, SLDS>::Cell> cells;
  Tetrahedral_mesh_3 mesh;
  internal::domain_cells_to_arrays(tr, cells, mesh);
  return mesh;
}

} // namespace LCT

/*!
  \ingroup PkgLCTRef
  LCT optimisation of the tetrahedra of a `Mesh_complex_3_in_triangulation_3` (for example the
  result of `make_mesh_3()`), in the style of `odt_optimize_mesh_3()`: the cells in the complex are
  optimised as by `LCT::optimize_tetrahedral_mesh()` (same named parameters) and written back.
  Boundary vertices slide on the surface of `domain` (a `MeshDomain_3`), and the boundary
  vertices that edge splits and sliver perturbations create or move are put on it: for a
  `Polyhedral_mesh_domain_3` or `Polyhedral_mesh_domain_with_features_3` (any domain with
  `project_on_surface()`), the closest point of the input polyhedra; for any other domain
  (`Labeled_mesh_domain_3`, implicit functions, images), the point where the domain's labeling
  changes on a segment through the vertex along the facet normal, found with
  `construct_intersection_object()` and refined by bisection on `is_in_domain_object()` to
  \f$10^{-11}\f$ of the bounding-box diagonal (finer than the domain's `relative_error_bound`);
  where no change is found within a few local edge lengths, the vertex is projected onto the
  complex's boundary facets instead (counted in `projection_fallbacks` of the statistics).
  Vertices of the complex's 1D features slide along the domain's curves when the domain is a
  `MeshDomainWithFeatures_3` (`signed_geodesic_distance()`, `construct_point_on_curve()`), else
  along the polylines of the complex's feature edges, as do vertices of sharp boundary edges that
  are not curves of the complex; corners stay. The boundary facets of the complex (one AABB tree
  per surface patch) give the tangent planes, the tolerance of boundary changes
  (`geometric_tolerance`) is measured to the domain's surface.

  The bookkeeping of the complex is rebuilt: subdomain indices of the cells, surface patch indices
  of the boundary facets (new facets inherit the index of the facet they come from), curve
  indices of the feature edges, corner indices, and the dimension and index of every vertex. As
  after CGAL's `tetrahedral_isotropic_remeshing()`, the triangulation is no longer regular (nor
  Delaunay) afterwards, and it holds the cells of the complex only (the cells outside the domain
  are dropped; the infinite cells close the domain's boundary).

  What holds afterwards (tested): `c3t3.triangulation().tds().is_valid()`, the base class's
  `Triangulation_3::is_valid()` (every finite cell positively oriented), `c3t3.is_valid()`, and
  the complex writes with `CGAL::IO::output_to_medit()` and reads back with
  `CGAL::IO::read_MEDIT()`. Everything that only walks or reads the complex stays available
  (iterators, `output_to_medit()`, `convert_to_triangulation_3()` then
  `tetrahedral_isotropic_remeshing()`, `lct_optimize_mesh_3()` again). What needs the regular
  (weighted Delaunay) property does not: the regular triangulation's own `is_valid()` (it checks
  the power spheres), `insert()`, `remove()`, `move()`, `refine_mesh_3()` and the Mesh_3
  optimisers (`odt_optimize_mesh_3()`, `lloyd_optimize_mesh_3()`, `perturb_mesh_3()`,
  `exude_mesh_3()`): run them before `lct_optimize_mesh_3()`, never after.

  Known limitation: the validity checks of the data structure and of the complex include an
  Euler-characteristic test that assumes the finite cells and the infinite cells closing their
  boundary make a 3-sphere. That holds when the domain is a topological ball, not when it has
  handles or several boundary components (a torus, a ball with a cavity): there
  `tds().is_valid()` and `c3t3.is_valid()` fail on that test (the cells outside the domain are
  dropped; keeping them is future work).

  Complexes of several subdomains are supported: the facets in the complex between two cells in
  the complex (the internal interfaces) are constrained like the outer boundary (their vertices
  slide on them, no flip crosses them, each cell keeps its subdomain), and the edges where three
  or more patches meet are feature curves.

  \throws Invalid_input_error on an empty complex, a non-SPD metric, or any error of
  `LCT::optimize_tetrahedral_mesh()`
*/
template <typename C3T3, typename MeshDomain, typename MetricField, typename CGAL_NP_TEMPLATE_PARAMETERS>
std::enable_if_t<LCT::internal::is_c3t3<C3T3>::value, Mesh_optimization_return_code>
lct_optimize_mesh_3(C3T3& c3t3, const MeshDomain& domain, const MetricField& metric,
                                                  const CGAL_NP_CLASS& np = parameters::default_values(),
                                                  LCT::Volume_statistics* stats = nullptr)
{
  typedef typename C3T3::Triangulation Tr;
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename C3T3::Surface_patch_index Surface_patch_index;
  typedef typename C3T3::Subdomain_index Subdomain_index;
  typedef typename C3T3::Curve_index Curve_index;
  typedef typename C3T3::Corner_index Corner_index;
  typedef typename C3T3::Index Index;
  typedef typename Tr::Geom_traits::Point_3 Bare_point;
  Tr& tr = c3t3.triangulation();
  if(c3t3.number_of_cells_in_complex() == 0) throw LCT::Invalid_input_error("lct_optimize_mesh_3: the complex has no cell");

  LCT::internal::Optimizer_options o;
  LCT::internal::Tet_options to;
  std::size_t target = 0;
  double feature_angle = 60.;
  LCT::internal::volume_options_from_np(np, o, to, target, feature_angle);

  // arrays of the complex
  std::map<Vertex_handle, int> id;
  std::vector<Eigen::Vector3d> pts;
  auto vid = [&](Vertex_handle v) {
    const auto it = id.find(v);
    if(it != id.end()) return it->second;
    const auto& p = tr.point(v);
    pts.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    id[v] = int(pts.size()) - 1;
    return int(pts.size()) - 1;
  };
  std::vector<std::array<int, 4>> tets;
  std::vector<int> subdomain;
  std::map<int, Subdomain_index> subdomain_of;
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    std::array<int, 4> t;
    for(int k = 0; k < 4; ++k) t[k] = vid(c->vertex(k));
    if(LCT::internal::signed_volume<3>({{pts[t[0]], pts[t[1]], pts[t[2]], pts[t[3]]}}) < 0) std::swap(t[2], t[3]);
    tets.push_back(t);
    const Subdomain_index si = c3t3.subdomain_index(c);
    int key = 0;
    for(const auto& kv : subdomain_of) if(kv.second == si) { key = kv.first; break; }
    if(key == 0) { key = int(subdomain_of.size()) + 1; subdomain_of[key] = si; }
    subdomain.push_back(key);
  }
  // boundary facets and their patches
  std::vector<int> compact(pts.size(), -1), bmap;
  std::vector<Eigen::Vector3d> bp;
  std::vector<std::array<int, 3>> bf;
  std::vector<Surface_patch_index> bf_patch;
  std::size_t outer_facets = 0;
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    const auto c = f->first;
    const int i = f->second;
    const auto n = c->neighbor(i);
    const bool in0 = c3t3.is_in_complex(c), in1 = c3t3.is_in_complex(n);
    if(!in0 && !in1) continue; // a facet of the complex not bounding any cell of it
    if(!in0 || !in1) ++outer_facets; // else an internal interface
    std::array<int, 3> g;
    for(int k = 0; k < 3; ++k) {
      const int v = vid(c->vertex((i + 1 + k) % 4));
      if(compact[v] < 0) { compact[v] = int(bp.size()); bp.push_back(pts[v]); bmap.push_back(v); }
      g[k] = compact[v];
    }
    bf.push_back(g);
    bf_patch.push_back(c3t3.surface_patch_index(*f));
  }
  // every face of one tetrahedron must be a facet of the complex (no hole in the boundary)
  {
    const auto faces = LCT::internal::boundary_faces_of(pts, tets);
    if(faces.size() != outer_facets)
      throw LCT::Invalid_input_error("lct_optimize_mesh_3: " + std::to_string(faces.size()) + " boundary faces of the cells in complex, but " +
                                std::to_string(outer_facets) + " boundary facets in the complex");
  }
  // orient the boundary facets outwards (as the soup of the cells' boundary faces); a facet
  // between two cells outwards from the cell of the smaller subdomain key
  {
    std::unordered_map<LCT::internal::Tet_face_key, int, LCT::internal::Tet_face_hash> of;
    for(std::size_t t = 0; t < tets.size(); ++t)
      for(int k = 0; k < 4; ++k) {
        const auto r = of.emplace(LCT::internal::Tet_face_key(tets[t][(k + 1) % 4], tets[t][(k + 2) % 4], tets[t][(k + 3) % 4]), int(4 * t + k));
        if(!r.second && subdomain[t] < subdomain[r.first->second / 4]) r.first->second = int(4 * t + k);
      }
    for(auto& g : bf) {
      const int x = bmap[g[0]], y = bmap[g[1]], z = bmap[g[2]];
      const int tk = of.at(LCT::internal::Tet_face_key(x, y, z));
      const auto& T = tets[tk / 4];
      if(LCT::internal::signed_volume<3>({{pts[x], pts[y], pts[z], pts[T[tk % 4]]}}) > 0) std::swap(g[1], g[2]);
    }
  }
  // features: edges between patches, the complex's curves; corners: the complex's corners
  std::set<LCT::internal::Edge_key> features;
  {
    std::map<LCT::internal::Edge_key, std::vector<int>> ef;
    for(int f = 0; f < int(bf.size()); ++f)
      for(int k = 0; k < 3; ++k) ef[LCT::internal::edge_key(bf[f][k], bf[f][(k + 1) % 3])].push_back(f);
    for(const auto& kv : ef)
      if(kv.second.size() == 2 && !(bf_patch[kv.second[0]] == bf_patch[kv.second[1]])) features.insert(kv.first);
  }
  std::map<LCT::internal::Edge_key, Curve_index> complex_curve;
  for(auto e = c3t3.edges_in_complex_begin(); e != c3t3.edges_in_complex_end(); ++e) {
    const Vertex_handle va = e->first->vertex(e->second), vb = e->first->vertex(e->third);
    const int a = id.count(va) ? compact[id[va]] : -1;
    const int b = id.count(vb) ? compact[id[vb]] : -1;
    if(a < 0 || b < 0) continue;
    features.insert(LCT::internal::edge_key(a, b));
    complex_curve[LCT::internal::edge_key(a, b)] = c3t3.curve_index(*e);
  }
  std::vector<char> fixed(bp.size(), 0);
  std::map<int, Corner_index> corner_of;
  for(auto vit = c3t3.vertices_in_complex_begin(); vit != c3t3.vertices_in_complex_end(); ++vit) {
    const Vertex_handle v = vit;
    const auto it = id.find(v);
    if(it == id.end() || compact[it->second] < 0) continue;
    fixed[compact[it->second]] = 1;
    corner_of[compact[it->second]] = c3t3.corner_index(v);
  }
  LCT::internal::Volume_boundary_3 b = LCT::internal::build_volume_boundary(bp, bf, feature_angle, features, fixed, true);
  // our patch -> the complex's patch, our curve -> the complex's curve (if it is one)
  std::map<int, Surface_patch_index> patch_of;
  for(std::size_t f = 0; f < bf.size(); ++f) patch_of[b.face_patch[f]] = bf_patch[f];
  std::map<int, Curve_index> curve_of;
  for(const auto& e : b.edge_curve) {
    const auto it = complex_curve.find(e.first);
    if(it != complex_curve.end()) curve_of[e.second] = it->second;
  }
  // boundary vertices that move or are created land on the domain's own surface and curves
  const auto fallbacks = std::make_shared<std::size_t>(0);
  LCT::internal::set_domain_projection(b, domain, patch_of, curve_of, fallbacks);
  LCT::internal::Tet_mesh_3 m = LCT::internal::make_tet_mesh(pts, tets, subdomain, b, bmap);
  std::vector<int> original(m.point.size(), -1); // mesh vertex -> boundary vertex (corners)
  for(std::size_t i = 0; i < bmap.size(); ++i) original[bmap[i]] = int(i);
  const Mesh_optimization_return_code rc = LCT::internal::optimize_tet_mesh(m, b, metric, o, to, target, stats);
  if(stats) stats->tetrahedra.projection_fallbacks = *fallbacks;

  // write back
  std::vector<Eigen::Vector3d> P;
  std::vector<std::array<int, 4>> T;
  std::vector<int> S, old_index;
  m.export_arrays(P, T, &S, nullptr, nullptr, nullptr, &old_index);
  std::vector<typename Tr::Point> points;
  for(const auto& x : P) points.push_back(typename Tr::Point(Bare_point(x[0], x[1], x[2])));
  std::vector<std::array<int, 5>> cells;
  for(std::size_t t = 0; t < T.size(); ++t) cells.push_back({{T[t][0], T[t][1], T[t][2], T[t][3], 0}});
  std::vector<int> new_id(m.point.size(), -1);
  for(std::size_t i = 0; i < old_index.size(); ++i) new_id[old_index[i]] = int(i);
  std::map<std::array<int, 3>, Surface_patch_index> border;
  for(const auto& kv : m.boundary_face) {
    std::array<int, 3> f = {{new_id[kv.first.v[0]], new_id[kv.first.v[1]], new_id[kv.first.v[2]]}};
    std::sort(f.begin(), f.end()); // the smallest first: a circular permutation of one orientation
    border[f] = patch_of.at(kv.second);
    border[{{f[0], f[2], f[1]}}] = patch_of.at(kv.second);
  }
  c3t3.clear();
  std::vector<Vertex_handle> vh;
  if(!CGAL::build_triangulation<Tr, true>(tr, points, cells, border, vh))
    throw std::runtime_error("lct_optimize_mesh_3: rebuilding the triangulation failed");
  // subdomain indices (build_triangulation took the int field; set the complex's own)
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) c->set_subdomain_index(Subdomain_index());
  std::map<std::array<Vertex_handle, 4>, int> cell_sub;
  for(std::size_t t = 0; t < T.size(); ++t) {
    std::array<Vertex_handle, 4> key = {{vh[T[t][0] + 1], vh[T[t][1] + 1], vh[T[t][2] + 1], vh[T[t][3] + 1]}};
    std::sort(key.begin(), key.end());
    cell_sub[key] = S[t];
  }
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    std::array<Vertex_handle, 4> key = {{c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)}};
    std::sort(key.begin(), key.end());
    const auto it = cell_sub.find(key);
    if(it != cell_sub.end()) c->set_subdomain_index(subdomain_of.at(it->second));
  }
  c3t3.rescan_after_load_of_triangulation();
  // features and corners, vertex dimensions and indices
  for(const auto& kv : m.feature_edge) {
    const int a = new_id[int(kv.first >> 32)], bb = new_id[int(kv.first & 0xffffffffu)];
    const auto it = curve_of.find(kv.second);
    if(a < 0 || bb < 0 || it == curve_of.end()) continue;
    c3t3.add_to_complex(vh[a + 1], vh[bb + 1], it->second);
  }
  // Mesh_3's protecting balls: c3t3.is_valid() asks the balls (weights) of the two ends of every
  // edge in the complex to intersect, i.e. the balls to cover the curves. One radius for all
  // feature vertices, 0.505 times the longest feature edge, does (the balls no longer keep other
  // vertices out, which only the regular triangulation, not kept anyway, would need).
  {
    double longest = 0.;
    for(auto e = c3t3.edges_in_complex_begin(); e != c3t3.edges_in_complex_end(); ++e)
      longest = (std::max)(longest, std::sqrt(CGAL::to_double(CGAL::squared_distance(
                                      tr.geom_traits().construct_point_3_object()(tr.point(e->first, e->second)),
                                      tr.geom_traits().construct_point_3_object()(tr.point(e->first, e->third))))));
    const double w = 0.505 * longest * 0.505 * longest;
    for(auto e = c3t3.edges_in_complex_begin(); e != c3t3.edges_in_complex_end(); ++e)
      for(const Vertex_handle h : {e->first->vertex(e->second), e->first->vertex(e->third)}) {
        const Bare_point p = tr.geom_traits().construct_point_3_object()(tr.point(h));
        h->set_point(typename Tr::Point(p, w));
      }
  }
  for(std::size_t i = 0; i < old_index.size(); ++i) {
    const int v = old_index[i];
    const Vertex_handle h = vh[i + 1];
    switch(m.kind[v]) {
    case LCT::internal::TET_CORNER: {
      const auto it = corner_of.find(original[v]);
      if(it != corner_of.end()) c3t3.add_to_complex(h, it->second);
      else { c3t3.set_dimension(h, 1); }
      break;
    }
    case LCT::internal::TET_CURVE: {
      c3t3.set_dimension(h, 1);
      const auto it = curve_of.find(m.ref[v]);
      if(it != curve_of.end()) c3t3.set_index(h, Index(it->second));
      break;
    }
    case LCT::internal::TET_SURFACE:
      c3t3.set_dimension(h, 2);
      c3t3.set_index(h, Index(patch_of.at(m.ref[v])));
      break;
    default: {
      c3t3.set_dimension(h, 3);
      // the subdomain of one incident cell
      const auto c = h->cell();
      if(c3t3.is_in_complex(c)) c3t3.set_index(h, Index(c3t3.subdomain_index(c)));
      break;
    }
    }
  }
  return rc;
}

/*!
  \ingroup PkgLCTRef
  LCT optimisation of a plain `Triangulation_3` (a `Delaunay_triangulation_3`, the result of
  `convert_to_triangulation_3()`, or a triangulation built from a tetrahedron soup), in the style
  of `tetrahedral_isotropic_remeshing()` on a triangulation. The domain is the set of finite
  cells, or, when the cell base has a subdomain index (`Remeshing_cell_base_3`,
  `Mesh_cell_base_3`), the finite cells whose index is not the default `Subdomain_index()` (0,
  outside), as in Tetrahedral_remeshing. The boundary is the boundary of that domain (for a
  Delaunay triangulation, its convex hull): with no domain to ask, boundary vertices slide on
  a copy of the boundary facets (piecewise linear, AABB trees per patch), vertices of its sharp
  edges (`feature_angle`) slide along them, corners stay. To keep the vertices on a curved
  surface, optimise the complex with `lct_optimize_mesh_3(c3t3, domain, metric)` instead. Same named parameters as
  `LCT::optimize_tetrahedral_mesh()`.

  Afterwards the triangulation holds the optimised domain cells only (outside cells are dropped;
  the infinite cells close the boundary), it is no longer Delaunay nor regular (do not insert
  points with Delaunay predicates), and when the bases have them, cells keep their subdomain
  index and vertices get their dimension (3 interior, 2 surface, 1 feature curve, 0 corner).
  `tr.tds().is_valid()` and `Triangulation_3::is_valid()` (positive orientation) hold (tested)
  when the domain is a topological ball (see the known limitation of the overload on a complex);
  a `Delaunay_triangulation_3`'s own `is_valid()`, `insert()`, `remove()` and `move()` rely on the
  Delaunay property and must not be called afterwards.

  Neighbouring cells of two subdomains are separated by an internal interface that is
  constrained like the outer boundary (see `lct_optimize_mesh_3()` on a complex).

  \throws Invalid_input_error if the triangulation is not 3-dimensional, has no domain cell, or on
  any error of `LCT::optimize_tetrahedral_mesh()`
*/
template <typename GT, typename TDS, typename SLDS, typename MetricField, typename CGAL_NP_TEMPLATE_PARAMETERS>
Mesh_optimization_return_code lct_optimize_mesh_3(Triangulation_3<GT, TDS, SLDS>& tr, const MetricField& metric,
                                                  const CGAL_NP_CLASS& np = parameters::default_values(),
                                                  LCT::Volume_statistics* stats = nullptr)
{
  typedef Triangulation_3<GT, TDS, SLDS> Tr;
  typedef typename Tr::Vertex_handle Vertex_handle;
  typedef typename Tr::Cell Cell;
  if(tr.dimension() != 3) throw LCT::Invalid_input_error("lct_optimize_mesh_3: the triangulation is not 3-dimensional");
  LCT::Tetrahedral_mesh_3 mesh;
  LCT::internal::Cell_subdomains<Cell> subdomains;
  LCT::internal::domain_cells_to_arrays(tr, subdomains, mesh);
  if(mesh.tetrahedra.empty()) throw LCT::Invalid_input_error("lct_optimize_mesh_3: the triangulation has no cell in the domain");
  const Mesh_optimization_return_code rc = LCT::optimize_tetrahedral_mesh(mesh, metric, np, stats);
  std::vector<Vertex_handle> vh;
  LCT::internal::rebuild_triangulation_3(tr, mesh.points, mesh.tetrahedra, vh);
  if(LCT::internal::has_subdomain_index<Cell>::value) {
    for(auto c = tr.all_cells_begin(); c != tr.all_cells_end(); ++c) subdomains.set(*c, 0);
    std::map<std::array<Vertex_handle, 4>, int> sub;
    for(std::size_t t = 0; t < mesh.tetrahedra.size(); ++t) {
      std::array<Vertex_handle, 4> k;
      for(int j = 0; j < 4; ++j) k[j] = vh[mesh.tetrahedra[t][j]];
      std::sort(k.begin(), k.end());
      sub[k] = mesh.subdomains[t];
    }
    for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
      std::array<Vertex_handle, 4> k = {{c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)}};
      std::sort(k.begin(), k.end());
      subdomains.set(*c, sub.at(k));
    }
  }
  if constexpr(LCT::internal::has_set_dimension<typename Tr::Vertex>::value)
    for(std::size_t i = 0; i < vh.size(); ++i) vh[i]->set_dimension(mesh.dimensions[i]);
  return rc;
}

} // namespace CGAL

#endif // CGAL_LCT_OPTIMIZE_MESH_3_H
