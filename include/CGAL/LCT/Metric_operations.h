// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_METRIC_OPERATIONS_H
#define CGAL_LCT_METRIC_OPERATIONS_H

// Metrics made from data, one dimension-generic header for 2D, volumes and surfaces: the metric
// of a recovered Hessian for the L^p interpolation error at a target complexity (continuous-mesh
// normalisation, Loseille & Alauzet 2011) or for an L^inf error tolerance, size and anisotropy
// bounds, intersection (simultaneous reduction), gradation in metric space (Alauzet 2010), and
// log-Euclidean interpolation. Surfaces: 3x3 tensors that are zero along the normal, handled in
// each vertex's tangent frame.

#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/Hessian_recovery.h>
#include <CGAL/LCT/Interpolated_metric_field.h>
#include <CGAL/LCT/Named_function_parameters.h>
#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/internal/Simplex_locator.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTClasses
  The intersection of two metrics by simultaneous reduction: with \f$ P \f$ the basis in which
  both are diagonal (\f$ P^T M_1 P = I,\ P^T M_2 P = \mathrm{diag}(\mu) \f$),
  \f$ M_1 \cap M_2 = P^{-T} \mathrm{diag}(\max(1, \mu_i)) P^{-1} \f$. Its unit ball lies inside both
  unit balls, and it is the larger metric (the smaller ball) when one contains the other.
*/
template <int D>
Eigen::Matrix<double, D, D> intersect_metrics(const Eigen::Matrix<double, D, D>& M1, const Eigen::Matrix<double, D, D>& M2)
{
  typedef Eigen::Matrix<double, D, D> Mat;
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat> es(M2, M1); // M2 v = mu M1 v, V^T M1 V = I
  const Mat V = es.eigenvectors();
  Eigen::Matrix<double, D, 1> mu = es.eigenvalues().cwiseMax(1.);
  const Mat Vi = V.inverse();
  Mat M = Vi.transpose() * mu.asDiagonal() * Vi;
  return 0.5 * (M + M.transpose());
}

/*!
  \ingroup PkgLCTClasses
  Bounds a metric: the sizes \f$ h_i = \lambda_i^{-1/2} \f$ along its eigenvectors are clamped to
  [`hmin`, `hmax`], then the largest-to-smallest size ratio to `max_anisotropy` (by growing the
  smallest eigenvalues). `hmin` = 0, `hmax` or `max_anisotropy` infinite: no bound.
*/
template <int D>
Eigen::Matrix<double, D, D> bound_metric(const Eigen::Matrix<double, D, D>& M, double hmin, double hmax,
                                         double max_anisotropy = std::numeric_limits<double>::infinity())
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es(0.5 * (M + M.transpose()));
  Eigen::Matrix<double, D, 1> l = es.eigenvalues();
  const double lmax = hmin > 0 ? 1. / (hmin * hmin) : std::numeric_limits<double>::infinity();
  const double lmin = std::isfinite(hmax) ? 1. / (hmax * hmax) : 0.;
  for(int i = 0; i < D; ++i) l[i] = std::min(std::max(l[i], lmin), lmax);
  if(std::isfinite(max_anisotropy)) {
    const double floor = l.maxCoeff() / (max_anisotropy * max_anisotropy);
    for(int i = 0; i < D; ++i) l[i] = std::max(l[i], floor);
  }
  const Eigen::Matrix<double, D, D> R = es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
  return 0.5 * (R + R.transpose());
}

namespace internal {

/// the largest generalised eigenvalue of (A, B), B SPD: how much A exceeds B (<= 1: B >= A)
template <int D>
double excess(const Mat<D>& A, const Mat<D>& B)
{
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat<D>> es(A, B, Eigen::EigenvaluesOnly | Eigen::Ax_lBx);
  return es.eigenvalues().maxCoeff();
}

/// the distinct edges of a simplicial mesh
template <int K>
std::vector<std::array<int, 2>> simplex_edges(const std::vector<std::array<int, K>>& simplices)
{
  std::vector<std::array<int, 2>> e;
  e.reserve(simplices.size() * K * (K - 1) / 2);
  for(const auto& s : simplices)
    for(int i = 0; i < K; ++i)
      for(int j = i + 1; j < K; ++j) e.push_back({{std::min(s[i], s[j]), std::max(s[i], s[j])}});
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

/// the volume (area) of simplex s with vertices in R^DP (DP >= K - 1)
template <int DP, int K>
double simplex_measure(const std::vector<Eigen::Matrix<double, DP, 1>>& p, const std::array<int, K>& s)
{
  Eigen::Matrix<double, DP, K - 1> E;
  for(int k = 1; k < K; ++k) E.col(k - 1) = p[s[k]] - p[s[0]];
  const double g = (E.transpose() * E).determinant();
  return std::sqrt(std::max(0., g)) / factorial(K - 1);
}

/// the complexity: the integral of sqrt(det M), sqrt(det M) linear on each simplex
template <int D, int DP, int K>
double complexity_of(const std::vector<Eigen::Matrix<double, DP, 1>>& points, const std::vector<std::array<int, K>>& simplices,
                     const std::vector<Mat<D>>& M)
{
  double c = 0;
  for(const auto& t : simplices) {
    double r = 0;
    for(int k = 0; k < K; ++k) r += std::sqrt(std::max(0., M[t[k]].determinant()));
    c += simplex_measure<DP, K>(points, t) * r / K;
  }
  return c;
}

/// metric-space gradation (Alauzet 2010) over the edges, in the vertex frames: metrics are DxD in
/// the frame F[v] (DP x D, orthonormal columns; identity when DP == D). Returns the sweep count.
template <int D, int DP>
int grade_in_frames(const std::vector<Eigen::Matrix<double, DP, 1>>& p, const std::vector<std::array<int, 2>>& edges,
                    const std::vector<Eigen::Matrix<double, DP, D>>& F, std::vector<Mat<D>>& M, double ratio,
                    int max_sweeps)
{
  const double lb = std::log(ratio);
  int sweep = 0;
  for(bool changed = true; changed && sweep < max_sweeps; ++sweep) {
    changed = false;
    for(const auto& e : edges)
      for(int dir = 0; dir < 2; ++dir) {
        const int a = e[dir], b = e[1 - dir];
        const Eigen::Matrix<double, DP, 1> ab = p[b] - p[a];
        const Vec<D> ea = F[a].transpose() * ab;
        const double l = std::sqrt(std::max(0., ea.dot(M[a] * ea)));
        const double eta = 1. + l * lb;
        // the metric of a spanned to b, in b's frame
        const Eigen::Matrix<double, D, D> T = F[b].transpose() * F[a];
        const Mat<D> S = (T * M[a] * T.transpose()) / (eta * eta);
        if(excess<D>(S, M[b]) <= 1. + 1e-9) continue;
        M[b] = intersect_metrics<D>(M[b], S);
        changed = true;
      }
  }
  return sweep;
}

/// the size bounds and the gradation of the named parameters, checked
struct Metric_bounds
{
  double hmin = 0, hmax = std::numeric_limits<double>::infinity();
  double anisotropy = std::numeric_limits<double>::infinity();
  double gradation = 0; // 0: none

  template <typename NP, int DP>
  Metric_bounds(const NP& np, const std::vector<Eigen::Matrix<double, DP, 1>>& points, const std::string& who)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    using parameters::is_default_parameter;
    Eigen::Matrix<double, DP, 1> lo = points[0], hi = points[0];
    for(const auto& x : points) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
    hmin = choose_parameter(get_parameter(np, internal_np::minimum_size), 0.);
    hmax = choose_parameter(get_parameter(np, internal_np::maximum_size), (hi - lo).norm());
    anisotropy = choose_parameter(get_parameter(np, internal_np::maximum_anisotropy), anisotropy);
    gradation = choose_parameter(get_parameter(np, internal_np::gradation), 0.);
    if(!(hmin >= 0) || !(hmax > 0) || !(hmin < hmax) || std::isnan(hmax))
      throw Invalid_input_error(who + ": the size bounds must satisfy 0 <= minimum_size < maximum_size");
    if(!(anisotropy >= 1)) throw Invalid_input_error(who + ": maximum_anisotropy must be at least 1");
    if(!is_default_parameter<NP, internal_np::gradation_t>::value && !(gradation > 1 && std::isfinite(gradation)))
      throw Invalid_input_error(who + ": gradation must be greater than 1");
  }

  /// the bounds, then the gradation (which may refine past minimum_size: bounded again)
  template <int D, int DP>
  void apply(const std::vector<Eigen::Matrix<double, DP, 1>>& points, const std::vector<std::array<int, 2>>& edges,
             const std::vector<Eigen::Matrix<double, DP, D>>& F, std::vector<Mat<D>>& M) const
  {
    for(auto& m : M) m = bound_metric<D>(m, hmin, hmax, anisotropy);
    if(gradation > 1) {
      grade_in_frames<D, DP>(points, edges, F, M, gradation, 1000);
      for(auto& m : M) m = bound_metric<D>(m, hmin, hmax, anisotropy);
    }
  }
};

/// s A (bounded and graded) with s such that its complexity is N
template <int D, int DP, int K>
std::vector<Mat<D>> scale_to_complexity_in_frames(const std::vector<Eigen::Matrix<double, DP, 1>>& points,
                                                  const std::vector<std::array<int, K>>& simplices,
                                                  const std::vector<Mat<D>>& A,
                                                  const std::vector<Eigen::Matrix<double, DP, D>>& F, double N,
                                                  const Metric_bounds& bounds, const std::string& who)
{
  if(!(N > 0 && std::isfinite(N))) throw Invalid_input_error(who + ": target_complexity must be positive");
  const auto edges = bounds.gradation > 1 ? simplex_edges<K>(simplices) : std::vector<std::array<int, 2>>();
  std::vector<Mat<D>> M(A.size());
  auto build = [&](double s) {
    for(std::size_t v = 0; v < A.size(); ++v) M[v] = s * A[v];
    bounds.apply<D, DP>(points, edges, F, M);
    return complexity_of<D, DP, K>(points, simplices, M);
  };
  // the complexity grows with s (like s^(d/2) without bounds): secant steps in log space, kept
  // inside a bracket
  double s = 1, c = build(s);
  double slo = 0, shi = std::numeric_limits<double>::infinity();
  for(int it = 0; it < 60 && std::abs(c / N - 1) > 1e-3; ++it) {
    if(c < N) slo = std::max(slo, s); else shi = std::min(shi, s);
    double next = s * std::pow(N / c, 2. / D);
    if(!(next > slo && next < shi)) next = std::isfinite(shi) && slo > 0 ? std::sqrt(slo * shi) : (c < N ? s * 4 : s / 4);
    if(next == s) break;
    s = next;
    c = build(s);
  }
  if(std::abs(c / N - 1) > 0.01)
    throw Invalid_input_error(who + ": target complexity " + std::to_string(N) + " cannot be reached within the size bounds "
                              "(reached " + std::to_string(c) + ")");
  return M;
}

template <int D, int DP, int K, typename NP>
std::vector<Mat<D>> hessian_metrics_in_frames(const std::vector<Eigen::Matrix<double, DP, 1>>& points,
                                              const std::vector<std::array<int, K>>& simplices,
                                              const std::vector<Mat<D>>& H,
                                              const std::vector<Eigen::Matrix<double, DP, D>>& F,
                                              const NP& np, const std::string& who)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  const std::size_t n = points.size();
  check_simplices<K>(n, simplices, who);
  if(H.size() != n)
    throw Invalid_input_error(who + ": " + std::to_string(H.size()) + " Hessians for " + std::to_string(n) + " vertices");
  for(std::size_t v = 0; v < n; ++v)
    if(!H[v].allFinite()) throw Invalid_input_error(who + ": the Hessian of vertex " + std::to_string(v) + " is not finite");
  const bool by_error = !is_default_parameter<NP, internal_np::interpolation_error_t>::value;
  const bool by_complexity = !is_default_parameter<NP, internal_np::target_complexity_t>::value;
  if(by_error == by_complexity)
    throw Invalid_input_error(who + ": give exactly one of target_complexity and interpolation_error");
  const double N = choose_parameter(get_parameter(np, internal_np::target_complexity), 0.);
  const double eps = choose_parameter(get_parameter(np, internal_np::interpolation_error), 0.);
  const double p = choose_parameter(get_parameter(np, internal_np::norm_exponent), 2.);
  if(by_error && !(eps > 0 && std::isfinite(eps))) throw Invalid_input_error(who + ": interpolation_error must be positive");
  if(!(p >= 1) || !std::isfinite(p)) throw Invalid_input_error(who + ": norm_exponent must be at least 1");
  const Metric_bounds bounds(np, points, who);

  // |H| with its eigenvalues floored at 1e-12 of the largest over the mesh (a region where the
  // field is linear would otherwise ask for infinite sizes; maximum_size bounds them)
  std::vector<Mat<D>> A(n);
  double top = 0;
  for(std::size_t v = 0; v < n; ++v) {
    A[v] = majorant<D>(H[v], 0.);
    top = std::max(top, A[v].norm());
  }
  if(!(top > 0)) top = 1.; // a linear field: a uniform metric, bounded by maximum_size
  for(auto& a : A) a += 1e-12 * top * Mat<D>::Identity();
  if(by_error) { // L^inf: M = c_d / eps |H| (Frey & Alauzet 2005: c_2 = 2/9, c_3 = 9/32)
    const double c = D == 2 ? 2. / 9. : 9. / 32.;
    for(auto& a : A) a *= c / eps;
    bounds.apply<D, DP>(points, bounds.gradation > 1 ? simplex_edges<K>(simplices) : std::vector<std::array<int, 2>>(), F, A);
    return A;
  }
  // L^p, complexity N: M = s det|H|^(-1/(2p+d)) |H|, s such that the complexity of the bounded
  // (and graded) metric is N
  for(auto& a : A) a = normalise_hessian_metric<D>(a, p);
  return scale_to_complexity_in_frames<D, DP, K>(points, simplices, A, F, N, bounds, who);
}

} // namespace internal

/*!
  \ingroup PkgLCTClasses
  The complexity \f$ \mathcal{C}(M) = \int_\Omega \sqrt{\det M} \f$ of a metric given at the vertices of
  a triangle (`D` = 2) or tetrahedral (`D` = 3) mesh, integrated with \f$ \sqrt{\det M} \f$ linear on
  each simplex. A mesh whose elements have unit edges in \f$ M \f$ has about
  \f$ \mathcal{C}/(\sqrt3/4)/2 \approx 1.15\,\mathcal{C} \f$ vertices in 2D and
  \f$ \mathcal{C}/(\sqrt2/12)/5.2 \approx 1.6\,\mathcal{C} \f$ in 3D.
*/
template <int D>
double metric_complexity(const std::vector<Eigen::Matrix<double, D, 1>>& points,
                         const std::vector<std::array<int, D + 1>>& simplices,
                         const std::vector<Eigen::Matrix<double, D, D>>& metrics)
{
  if(metrics.size() != points.size())
    throw Invalid_input_error("metric_complexity: " + std::to_string(metrics.size()) + " metrics for " +
                              std::to_string(points.size()) + " vertices");
  internal::check_simplices<D + 1>(points.size(), simplices, "metric_complexity");
  return internal::complexity_of<D, D, D + 1>(points, simplices, metrics);
}

/*!
  \ingroup PkgLCTClasses
  Gradation of a metric given at the vertices of a mesh, in metric space (Alauzet 2010): along
  every edge \f$ pq \f$ the metric of \f$ p \f$ spans to \f$ q \f$ as
  \f$ M_p / (1 + \ell_{M_p}(pq) \ln\beta)^2 \f$ and \f$ M_q \f$ is intersected with it, both ways, in
  sweeps until nothing changes. Anisotropy is kept (the spanned metric is a scaled copy), the
  metric only grows (\f$ M' \ge M \f$: it only refines), and afterwards the size at \f$ q \f$ in every
  direction is at most \f$ 1 + \ell \ln\beta \le \beta^{\ell} \f$ times that at \f$ p \f$ (at most
  \f$ \beta \f$ along a unit edge). `ratio` \f$ = \beta > 1 \f$, MMG's `-hgrad`. Returns the number
  of sweeps.
*/
template <int D, int K>
int grade_metrics(const std::vector<Eigen::Matrix<double, D, 1>>& points, const std::vector<std::array<int, K>>& simplices,
                  std::vector<Eigen::Matrix<double, D, D>>& metrics, double ratio)
{
  if(!(ratio > 1) || !std::isfinite(ratio)) throw Invalid_input_error("grade_metrics: the ratio must be greater than 1");
  if(metrics.size() != points.size()) throw Invalid_input_error("grade_metrics: one metric per vertex is needed");
  internal::check_simplices<K>(points.size(), simplices, "grade_metrics"); // the edges index the arrays
  const std::vector<Eigen::Matrix<double, D, D>> F(points.size(), Eigen::Matrix<double, D, D>::Identity());
  return internal::grade_in_frames<D, D>(points, internal::simplex_edges<K>(simplices), F, metrics, ratio, 100000);
}

/*!
  \ingroup PkgLCTClasses
  The metric at the vertices of a triangle (`D` = 2) or tetrahedral (`D` = 3) mesh from the
  Hessians recovered there (`recover_hessians()`): the majorant \f$ |H| \f$ (Eq. 1) made
  \f$ L^p \f$-optimal, \f$ M = s\,\det|H|^{-1/(2p+d)}|H| \f$, with \f$ s \f$ such that the complexity
  of the final metric (`metric_complexity()`, after the bounds and the gradation) is the target;
  or, with an error tolerance, the \f$ L^\infty \f$ metric \f$ M = (c_d/\varepsilon)|H| \f$
  (\f$ c_2 = 2/9, c_3 = 9/32 \f$).

  \cgalNamedParamsBegin
    \cgalParamNBegin{target_complexity} \cgalParamDescription{the complexity \f$ N \f$ to reach (within 0.1%)}
      \cgalParamType{double} \cgalParamNEnd
    \cgalParamNBegin{interpolation_error} \cgalParamDescription{the \f$ L^\infty \f$ interpolation error
      \f$ \varepsilon \f$ (exactly one of the two)} \cgalParamType{double} \cgalParamNEnd
    \cgalParamNBegin{norm_exponent} \cgalParamDescription{\f$ p \f$ of the \f$ L^p \f$ norm}
      \cgalParamType{double} \cgalParamDefault{2} \cgalParamNEnd
    \cgalParamNBegin{minimum_size} \cgalParamDescription{hmin} \cgalParamDefault{0 (none)} \cgalParamNEnd
    \cgalParamNBegin{maximum_size} \cgalParamDescription{hmax}
      \cgalParamDefault{the bounding-box diagonal} \cgalParamNEnd
    \cgalParamNBegin{maximum_anisotropy} \cgalParamDescription{the largest ratio of the sizes along
      the eigenvectors} \cgalParamDefault{none} \cgalParamNEnd
    \cgalParamNBegin{gradation} \cgalParamDescription{the ratio \f$ \beta \f$ of `grade_metrics()`}
      \cgalParamDefault{none} \cgalParamNEnd
  \cgalNamedParamsEnd
  \throws Invalid_input_error on bad parameters, a size mismatch, a non-finite Hessian, or a complexity the bounds cannot reach.
*/
template <int D, typename CGAL_NP_TEMPLATE_PARAMETERS>
std::vector<Eigen::Matrix<double, D, D>> hessian_metrics(const std::vector<Eigen::Matrix<double, D, 1>>& points,
                                                         const std::vector<std::array<int, D + 1>>& simplices,
                                                         const std::vector<Eigen::Matrix<double, D, D>>& hessians,
                                                         const CGAL_NP_CLASS& np = parameters::default_values())
{
  static_assert(D == 2 || D == 3, "hessian_metrics: dimension 2 or 3");
  const std::vector<Eigen::Matrix<double, D, D>> F(points.size(), Eigen::Matrix<double, D, D>::Identity());
  return internal::hessian_metrics_in_frames<D, D, D + 1>(points, simplices, hessians, F, np, "hessian_metrics");
}

/*!
  \ingroup PkgLCTClasses
  The same on a triangle surface: `hessians` are the 3x3 tangential Hessians of
  `recover_surface_hessians()`; every operation runs in the vertex's tangent frame (the gradation
  carries a metric from one tangent plane to the next by projection), with \f$ d = 2 \f$ and
  \f$ c_2 \f$, and the complexity is the surface integral. The result is zero along the normals,
  as `Curvature_metric_field_3`'s tensors.
*/
template <typename CGAL_NP_TEMPLATE_PARAMETERS>
std::vector<Eigen::Matrix3d> surface_hessian_metrics(const std::vector<Eigen::Vector3d>& points,
                                                     const std::vector<std::array<int, 3>>& triangles,
                                                     const std::vector<Eigen::Matrix3d>& hessians,
                                                     const CGAL_NP_CLASS& np = parameters::default_values())
{
  const auto F = internal::surface_frames(points, triangles);
  if(hessians.size() != points.size())
    throw Invalid_input_error("surface_hessian_metrics: " + std::to_string(hessians.size()) + " Hessians for " +
                              std::to_string(points.size()) + " vertices");
  std::vector<Eigen::Matrix2d> H(points.size());
  for(std::size_t v = 0; v < points.size(); ++v) H[v] = F[v].transpose() * hessians[v] * F[v];
  const auto M = internal::hessian_metrics_in_frames<2, 3, 3>(points, triangles, H, F, np, "surface_hessian_metrics");
  std::vector<Eigen::Matrix3d> R(points.size());
  for(std::size_t v = 0; v < points.size(); ++v) R[v] = F[v] * M[v] * F[v].transpose();
  return R;
}

/*!
  \ingroup PkgLCTClasses
  Scales a metric given at the vertices of a mesh to a target complexity, after the size bounds
  and the gradation: \f$ s\,M \f$ bounded (and graded), \f$ s \f$ found such that its
  `metric_complexity()` is the target within 0.1%. For instance after `intersect_metrics()` of the
  metrics of several fields, each made for the same complexity. Named parameters:
  `target_complexity` (required), `minimum_size`, `maximum_size`, `maximum_anisotropy`,
  `gradation`, as `hessian_metrics()`.
*/
template <int D, typename CGAL_NP_TEMPLATE_PARAMETERS>
std::vector<Eigen::Matrix<double, D, D>> scale_metrics_to_complexity(const std::vector<Eigen::Matrix<double, D, 1>>& points,
                                                                     const std::vector<std::array<int, D + 1>>& simplices,
                                                                     const std::vector<Eigen::Matrix<double, D, D>>& metrics,
                                                                     const CGAL_NP_CLASS& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const std::string who = "scale_metrics_to_complexity";
  internal::check_simplices<D + 1>(points.size(), simplices, who);
  if(metrics.size() != points.size()) throw Invalid_input_error(who + ": one metric per vertex is needed");
  for(std::size_t v = 0; v < metrics.size(); ++v)
    if(!internal::is_spd<D>(metrics[v]))
      throw Invalid_input_error(who + ": the metric of vertex " + std::to_string(v) + " is not SPD");
  const std::vector<Eigen::Matrix<double, D, D>> F(points.size(), Eigen::Matrix<double, D, D>::Identity());
  return internal::scale_to_complexity_in_frames<D, D, D + 1>(
    points, simplices, metrics, F, choose_parameter(get_parameter(np, internal_np::target_complexity), 0.),
    internal::Metric_bounds(np, points, who), who);
}

/*!
  \ingroup PkgLCTClasses
  Transfers a P1 field from a triangle (`D` = 2) or tetrahedral (`D` = 3) mesh to other points:
  linear interpolation in the simplex that contains each point, or at the closest point of the
  mesh for a point outside it.
*/
template <int D>
std::vector<double> transfer_field(const std::vector<Eigen::Matrix<double, D, 1>>& points,
                                   const std::vector<std::array<int, D + 1>>& simplices, const std::vector<double>& values,
                                   const std::vector<Eigen::Matrix<double, D, 1>>& targets)
{
  internal::check_p1_field<D, D + 1>(points, simplices, values, "transfer_field");
  const internal::Simplex_locator<D> loc(points, simplices);
  std::vector<double> r(targets.size());
  for(std::size_t i = 0; i < targets.size(); ++i) {
    int t;
    std::array<double, D + 1> b;
    loc.locate(targets[i], t, b);
    r[i] = 0;
    for(int k = 0; k <= D; ++k) r[i] += b[k] * values[simplices[t][k]];
  }
  return r;
}

/*!
  \ingroup PkgLCTClasses
  Transfers a metric from the vertices of a mesh to other points by log-Euclidean interpolation
  (`log_euclidean_interpolation()` with the barycentric coordinates as weights), for the next
  iteration of an adaptive loop.
*/
template <int D>
std::vector<Eigen::Matrix<double, D, D>> transfer_metrics(const std::vector<Eigen::Matrix<double, D, 1>>& points,
                                                          const std::vector<std::array<int, D + 1>>& simplices,
                                                          const std::vector<Eigen::Matrix<double, D, D>>& metrics,
                                                          const std::vector<Eigen::Matrix<double, D, 1>>& targets)
{
  const Interpolated_metric_field<D> f(points, simplices, metrics, Interpolated_metric_field<D>::LOG_EUCLIDEAN);
  std::vector<Eigen::Matrix<double, D, D>> r(targets.size());
  for(std::size_t i = 0; i < targets.size(); ++i) r[i] = f(targets[i]);
  return r;
}

/*!
  \ingroup PkgLCTClasses
  Log-Euclidean interpolation of SPD tensors, \f$ \exp(\sum_i w_i \log M_i) \f$ (Arsigny et al.
  2006): with weights summing to 1 it keeps the determinant's geometric mean and does not swell
  as the linear mean does; it is the transfer of a metric to the vertices of another mesh.
*/
template <int D>
Eigen::Matrix<double, D, D> log_euclidean_interpolation(const std::vector<Eigen::Matrix<double, D, D>>& tensors,
                                                        const std::vector<double>& weights)
{
  if(tensors.size() != weights.size() || tensors.empty())
    throw Invalid_input_error("log_euclidean_interpolation: as many weights as tensors, and at least one");
  Eigen::Matrix<double, D, D> L = Eigen::Matrix<double, D, D>::Zero();
  for(std::size_t i = 0; i < tensors.size(); ++i) {
    if(!internal::is_spd<D>(tensors[i]))
      throw Invalid_input_error("log_euclidean_interpolation: tensor " + std::to_string(i) + " is not SPD");
    L += weights[i] * internal::spd_logarithm<D>(tensors[i]);
  }
  return internal::spd_exponential<D>(L);
}

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_METRIC_OPERATIONS_H
