// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_OPTIMIZE_MESH_3_H
#define CGAL_LCT_OPTIMIZE_MESH_3_H

#include <CGAL/lct_optimize_mesh_2.h> // Null_visitor, Iteration_info, options_from_np
#include <CGAL/LCT/Named_function_parameters.h>
#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/internal/Tet_domain_3.h>
#include <CGAL/LCT/internal/Tet_optimizer_3.h>
#include <CGAL/Mesh_optimization_return_code.h>

#include <array>
#include <vector>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTRef
  A tetrahedral mesh as arrays (0-based): the input and output of the array-level volume entry
  points. `boundary_faces` are oriented outwards, with their surface patch in `boundary_patches`;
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
  to.boundary_tolerance = choose_parameter(get_parameter(np, lnp::geometric_tolerance), 1e-3);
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
  m.export_arrays(out.points, out.tetrahedra, &out.subdomains, &out.boundary_faces, &out.boundary_patches, &out.tensors);
}

} // namespace internal

/*!
  \ingroup PkgLCTRef
  LCT optimisation of a tetrahedral mesh given as arrays (Sections 3.3-3.4 of Fu et al. 2014):
  alternating metric edge split/collapse and relaxation (Newton vertex updates with line search,
  energy-decreasing 2-3 flips and edge removals), then the sliver pass. The boundary is the
  mesh's own boundary faces: boundary vertices slide on it (projected through AABB trees), vertices
  on its sharp edges (`feature_angle`, default 60 degrees) slide along them, corners are fixed.
  The result replaces `mesh` (tensors filled in).

  Named parameters: `time_limit`, `max_iteration_number`, `convergence`, `freeze_bound`,
  `do_freeze`, `target_edge_length` (1.07, calibrated to the paper's density), `edge_length_ratio` (beta, 1.5), `relaxation_only`
  (false; true keeps the vertex count: the paper's "MMG3D-LCT" mode), `number_of_vertices`,
  `sliver_bound` (15 degrees; 0 disables the sliver pass), `feature_angle` (60),
  `geometric_tolerance` (1e-3, relative to the bounding-box diagonal: how far a boundary change
  (collapse, 2-2 flip, sliver removal) may move the boundary away from the input surface; looser
  than the surface remesher's 1e-4 so that a boundary finer than the metric can coarsen), `quality_guard` (0.1), `flip_area_floor` (1e-8 of the bounding-box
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

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_OPTIMIZE_MESH_3_H
