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
#include <CGAL/LCT/internal/Triangulation_3_conversion.h>
#include <CGAL/LCT/Tetrahedral_mesh_3.h>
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
  o.max_vertices = choose_parameter(get_parameter(np, lnp::maximum_number_of_vertices), defaults::volume_maximum_number_of_vertices);
  // calibrated: the paper's vertex density on Figs. 14 and 15 (L = 1 gives about 18% more
  // vertices, mean metric edge length 0.98-1.02); see the manual
  o.target_edge_length = choose_parameter(get_parameter(np, lnp::target_edge_length), defaults::volume_target_edge_length);
  if(!(o.target_edge_length > 0)) throw Invalid_input_error("target_edge_length must be positive");
  o.edge_length_ratio = choose_parameter(get_parameter(np, lnp::edge_length_ratio), defaults::volume_edge_length_ratio);
  if(!(o.edge_length_ratio > 1)) throw Invalid_input_error("edge_length_ratio must be > 1");
  o.quality_guard = choose_parameter(get_parameter(np, lnp::quality_guard), defaults::volume_quality_guard);
  if(!(o.quality_guard >= 0 && o.quality_guard <= 1)) throw Invalid_input_error("quality_guard must be in [0, 1]");
  to.sliver_bound = choose_parameter(get_parameter(np, lnp::sliver_bound), defaults::sliver_bound);
  if(!(to.sliver_bound >= 0 && to.sliver_bound < 70.6)) throw Invalid_input_error("sliver_bound must be in [0, 70.5] degrees");
  to.sliver_pass = to.sliver_bound > 0;
  to.boundary_tolerance = choose_parameter(get_parameter(np, lnp::geometric_tolerance), defaults::volume_geometric_tolerance);
  if(!(to.boundary_tolerance >= 0)) throw Invalid_input_error("geometric_tolerance must be >= 0");
  target_vertices = choose_parameter(get_parameter(np, lnp::number_of_vertices), std::size_t(0));
  feature_angle = choose_parameter(get_parameter(np, lnp::feature_angle), defaults::feature_angle);
  if(!(feature_angle >= 0 && feature_angle <= 180)) throw Invalid_input_error("feature_angle must be in [0, 180] degrees");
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
  // a regular unit tetrahedron has volume 1/(6 sqrt 2); about 5.5 tetrahedra per vertex
  const double L = o.target_edge_length;
  const double n1 = integrate_sqrt_det_3(mesh, metric) * 6. * std::sqrt(2.) / 5.5 / (L * L * L);
  check_vertex_target(target_vertices, o.max_vertices);
  // refused before the refinement allocates anything: the metric's own vertex count
  if(target_vertices == 0 && o.refine) check_vertex_estimate(n1, o.max_vertices);
  if(target_vertices == 0 || !o.refine) {
    Optimizer_statistics st;
    const Mesh_optimization_return_code rc = run(mesh, 1., o, st);
    if(stats) stats->optimizer = st;
    return rc;
  }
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
  double feature_angle = internal::defaults::feature_angle;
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
  Delaunay) afterwards. When the domain's boundary is one sphere (a topological ball), the
  triangulation holds the cells of the complex only: the cells outside the domain are dropped and
  the infinite cells close the domain's boundary. Otherwise (a torus, a ball with a cavity,
  several components) the cells outside the domain are rebuilt: the region between the domain's
  boundary and a box 10% larger than its bounding box is tetrahedralised by TetGen with the
  boundary facets kept as they are; these cells and their new vertices (the box's corners and
  TetGen's Steiner points, dimension -1) are not in the complex.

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

  The validity checks hold for every domain topology (tested on an implicit torus and on a cube
  with a cavity). The Medit file holds the complex's cells only, and `read_MEDIT()` closes them
  with infinite cells: reading it back gives a valid triangulation when the domain is a ball, as
  for `make_mesh_3()`'s own output.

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
  if(c3t3.number_of_cells_in_complex() == 0) throw LCT::Invalid_input_error("lct_optimize_mesh_3: the complex has no cell");
  LCT::internal::Optimizer_options o;
  LCT::internal::Tet_options to;
  std::size_t target = 0;
  double feature_angle = LCT::internal::defaults::feature_angle;
  LCT::internal::volume_options_from_np(np, o, to, target, feature_angle);
  LCT::internal::C3t3_import<C3T3> in;
  LCT::internal::Volume_boundary_3 b = LCT::internal::import_c3t3(c3t3, feature_angle, in);
  // boundary vertices that move or are created land on the domain's own surface and curves
  const auto fallbacks = std::make_shared<std::size_t>(0);
  LCT::internal::set_domain_projection(b, domain, in.patch_of, in.curve_of, fallbacks);
  LCT::internal::Tet_mesh_3 m = LCT::internal::make_tet_mesh(in.pts, in.tets, in.subdomain, b, in.bmap);
  const Mesh_optimization_return_code rc = LCT::internal::optimize_tet_mesh(m, b, metric, o, to, target, stats);
  if(stats) stats->tetrahedra.projection_fallbacks = *fallbacks;
  LCT::internal::export_c3t3(m, in, c3t3);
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

  Afterwards the triangulation holds the optimised domain cells (outside cells are dropped and
  the infinite cells close the boundary when it is one sphere; otherwise the cells outside are
  rebuilt, as for the overload on a complex, with subdomain index 0), it is no longer Delaunay
  nor regular (do not insert
  points with Delaunay predicates), and when the bases have them, cells keep their subdomain
  index and vertices get their dimension (3 interior, 2 surface, 1 feature curve, 0 corner).
  `tr.tds().is_valid()` and `Triangulation_3::is_valid()` (positive orientation) hold (tested,
  also on a cube with a cavity);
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
      const auto it = sub.find(k); // not found: a cell outside the domain (Domain_complement_3.h)
      subdomains.set(*c, it != sub.end() ? it->second : 0);
    }
  }
  if constexpr(LCT::internal::has_set_dimension<typename Tr::Vertex>::value)
    for(std::size_t i = 0; i < mesh.points.size(); ++i) vh[i]->set_dimension(mesh.dimensions[i]);
  return rc;
}

} // namespace CGAL

#endif // CGAL_LCT_OPTIMIZE_MESH_3_H
