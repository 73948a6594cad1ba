// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_CORE_H
#define CGAL_LCT_INTERNAL_CORE_H

// The dimension-generic LCT core (Fu et al. 2014, Sections 3.2-3.3).
// Pure functions on fixed-size Eigen arrays; no mesh type appears here.
//
// Notation: a simplex has D+1 vertices p_0..p_D in R^D, H is its (SPD) simplex metric tensor.
//   E_tau = |tau| * F / ((D+1)(D+2)),  F = 1/2 sum_{j<k} (p_j-p_k)^T H (p_j-p_k)        (Eq. 5)
//   dE/dp_k = (|tau| s_k + F n_k) / ((D+1)(D+2)),  s_k = H sum_{j!=k}(p_k-p_j), n_k = d|tau|/dp_k
// Hessian used for the Newton step (departure from the paper, see doc): the paper drops the
// off-diagonal terms and keeps |tau| H / ((D+1)(D+2)). Summed over a star with a uniform H the
// exact Hessian of the star energy is |Omega_p| H / (D+1) (the star energy is then exactly
// quadratic in p: it is the ODT energy of u = x^T H x / 2), i.e. (D+2) times the paper's value.
// We therefore use h_tau = |tau| H_tau / (D+1): positive definite, and the Newton step is exact
// in one step for a uniform metric.

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace CGAL {
namespace LCT {
namespace internal {

template <int D> using Vec = Eigen::Matrix<double, D, 1>;
template <int D> using Mat = Eigen::Matrix<double, D, D>;
template <int D> using Simplex_points = std::array<Vec<D>, D + 1>;
template <int D> using Simplex_tensors = std::array<Mat<D>, D + 1>;

constexpr double factorial(int d) { return d <= 1 ? 1. : d * factorial(d - 1); }

/// signed volume (area in 2D) of the simplex: det[p1-p0, ..., pD-p0] / D!
template <int D>
inline double signed_volume(const Simplex_points<D>& p)
{
  Mat<D> A;
  for(int i = 0; i < D; ++i) A.col(i) = p[i + 1] - p[0];
  return A.determinant() / factorial(D);
}

template <int D>
inline Mat<D> cofactor_matrix(const Mat<D>& A);

template <>
inline Mat<2> cofactor_matrix<2>(const Mat<2>& A)
{
  Mat<2> C;
  C << A(1, 1), -A(1, 0), -A(0, 1), A(0, 0);
  return C;
}

template <>
inline Mat<3> cofactor_matrix<3>(const Mat<3>& A)
{
  Mat<3> C;
  C.col(0) = A.col(1).cross(A.col(2));
  C.col(1) = A.col(2).cross(A.col(0));
  C.col(2) = A.col(0).cross(A.col(1));
  return C;
}

/// gradient of the signed volume with respect to vertex k (the volume is linear in each vertex)
template <int D>
inline Vec<D> volume_gradient(const Simplex_points<D>& p, int k)
{
  Mat<D> A;
  for(int i = 0; i < D; ++i) A.col(i) = p[i + 1] - p[0];
  const Mat<D> C = cofactor_matrix<D>(A); // d det(A) / d A = cof(A)
  if(k == 0) return -C.rowwise().sum() / factorial(D);
  return C.col(k - 1) / factorial(D);
}

/// the simplex metric tensor: mean of the vertex tensors (the paper's d-point rule)
template <int D>
inline Mat<D> simplex_tensor(const Simplex_tensors<D>& m)
{
  Mat<D> H = m[0];
  for(int i = 1; i <= D; ++i) H += m[i];
  return H / double(D + 1);
}

/// F(tau) = 1/2 sum_{j<k} e_jk^T H e_jk
template <int D>
inline double edge_form(const Simplex_points<D>& p, const Mat<D>& H)
{
  double F = 0.;
  for(int j = 0; j <= D; ++j)
    for(int k = j + 1; k <= D; ++k) {
      const Vec<D> e = p[k] - p[j];
      F += e.dot(H * e);
    }
  return 0.5 * F;
}

/// E_tau (Eq. 5) using the unsigned volume |tau|
template <int D>
inline double simplex_energy(const Simplex_points<D>& p, const Mat<D>& H)
{
  return std::abs(signed_volume<D>(p)) * edge_form<D>(p, H) / double((D + 1) * (D + 2));
}

/// gradient and Newton Hessian contribution of simplex tau with respect to its vertex k.
/// The simplex must be positively oriented (signed volume > 0).
template <int D>
inline void simplex_vertex_derivatives(const Simplex_points<D>& p, const Mat<D>& H, int k,
                                       Vec<D>& g, Mat<D>& h)
{
  const double vol = signed_volume<D>(p);
  const double F = edge_form<D>(p, H);
  Vec<D> s = Vec<D>::Zero();
  for(int j = 0; j <= D; ++j)
    if(j != k) s += p[k] - p[j];
  s = H * s;
  const Vec<D> n = volume_gradient<D>(p, k);
  const double c = 1. / double((D + 1) * (D + 2));
  g += c * (vol * s + F * n);
  h += (vol / double(D + 1)) * H;
}

/// The paper's approximate Hessian |tau| H / ((D+1)(D+2)), kept for reference and tests.
template <int D>
inline Mat<D> paper_vertex_hessian(const Simplex_points<D>& p, const Mat<D>& H)
{
  return std::abs(signed_volume<D>(p)) * H / double((D + 1) * (D + 2));
}

/// Metric length of the segment pq with endpoint tensors Mp, Mq: sqrt(e^T (Mp+Mq)/2 e) (Section 2)
template <int D>
inline double metric_length(const Vec<D>& p, const Vec<D>& q, const Mat<D>& Mp, const Mat<D>& Mq)
{
  const Vec<D> e = q - p;
  return std::sqrt(std::max(0., 0.5 * e.dot((Mp + Mq) * e)));
}

/// Triangle quality xi = 4 sqrt(3) a / (perimeter * longest edge) of the triangle mapped by F,
/// F^T F = H (edge lengths sqrt(e^T H e), area |tau| sqrt(det H)). 1 for equilateral, 0 degenerate.
/// For D = 2 only (surfaces call it with tangent-plane coordinates).
inline double triangle_quality(const Simplex_points<2>& p, const Mat<2>& H, double* min_angle_deg = nullptr)
{
  double l[3];
  for(int i = 0; i < 3; ++i) {
    const Vec<2> e = p[(i + 2) % 3] - p[(i + 1) % 3];
    l[i] = std::sqrt(std::max(0., e.dot(H * e)));
  }
  const double a = signed_volume<2>(p) * std::sqrt(std::max(0., H.determinant()));
  const double per = l[0] + l[1] + l[2];
  const double lmax = std::max(l[0], std::max(l[1], l[2]));
  if(min_angle_deg) {
    // smallest angle is opposite the smallest edge
    int i = 0;
    if(l[1] < l[i]) i = 1;
    if(l[2] < l[i]) i = 2;
    const double b = l[(i + 1) % 3], c = l[(i + 2) % 3];
    double cosv = (b * b + c * c - l[i] * l[i]) / (2 * b * c);
    cosv = std::max(-1., std::min(1., cosv));
    *min_angle_deg = (b > 0 && c > 0) ? std::acos(cosv) * 180. / M_PI : 0.;
  }
  if(per <= 0 || lmax <= 0) return 0.;
  return 4. * std::sqrt(3.) * a / (per * lmax);
}

/// Fused evaluation for triangles: E_tau (Eq. 5) and, if `xi` is given, the metric quality, sharing
/// the metric edge lengths. Requires the triangle to be counter-clockwise for a meaningful xi.
inline double triangle_energy_quality(const Simplex_points<2>& p, const Mat<2>& H, double* xi)
{
  const double area = ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0])) * 0.5;
  double l2[3];
  for(int i = 0; i < 3; ++i) {
    const Vec<2> e = p[(i + 2) % 3] - p[(i + 1) % 3];
    l2[i] = std::max(0., H(0, 0) * e[0] * e[0] + 2. * H(0, 1) * e[0] * e[1] + H(1, 1) * e[1] * e[1]);
  }
  const double E = std::abs(area) * 0.5 * (l2[0] + l2[1] + l2[2]) / 12.;
  if(xi) {
    const double l0 = std::sqrt(l2[0]), l1 = std::sqrt(l2[1]), lc = std::sqrt(l2[2]);
    const double per = l0 + l1 + lc, lmax = std::max(l0, std::max(l1, lc));
    const double detH = H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0);
    *xi = (per > 0 && lmax > 0) ? 4. * std::sqrt(3.) * area * std::sqrt(std::max(0., detH)) / (per * lmax) : 0.;
  }
  return E;
}

/// Mean-ratio quality of a tetrahedron in the metric H: 12 (3 V_H)^(2/3) / sum of squared metric
/// edge lengths; 1 for a regular tetrahedron, 0 when flat, negative when inverted.
inline double tetrahedron_mean_ratio(const Simplex_points<3>& p, const Mat<3>& H)
{
  const double V = signed_volume<3>(p) * std::sqrt(std::max(0., H.determinant()));
  double l2 = 0.;
  for(int i = 0; i < 4; ++i)
    for(int j = i + 1; j < 4; ++j) {
      const Vec<3> e = p[j] - p[i];
      l2 += e.dot(H * e);
    }
  if(!(l2 > 0)) return 0.;
  const double c = std::cbrt(3. * std::abs(V));
  return (V < 0 ? -1. : 1.) * 12. * c * c / l2;
}

/// Newton step for a vertex with gradient g and Hessian h, constrained to the span of the
/// columns of B (B = identity for a free vertex, a tangent line for a boundary vertex).
template <int D, int K>
inline Vec<D> constrained_newton_step(const Vec<D>& g, const Mat<D>& h,
                                      const Eigen::Matrix<double, D, K>& B)
{
  const Eigen::Matrix<double, K, 1> gs = B.transpose() * g;
  const Eigen::Matrix<double, K, K> hs = B.transpose() * h * B;
  const Eigen::Matrix<double, K, 1> x = hs.ldlt().solve(gs);
  return -(B * x);
}

/// an orthonormal basis (u, n x u) of the plane orthogonal to the unit vector n: the tangent plane
/// of a surface vertex (surfaces and volume boundaries)
inline Eigen::Matrix<double, 3, 2> tangent_basis(const Vec<3>& n)
{
  const Vec<3> x = std::abs(n[0]) < 0.9 ? Vec<3>::UnitX() : Vec<3>::UnitY();
  const Vec<3> u = (x - x.dot(n) * n).normalized();
  Eigen::Matrix<double, 3, 2> B;
  B.col(0) = u;
  B.col(1) = n.cross(u);
  return B;
}

/// the six edges of a tetrahedron (v0, v1, v2, v3), as pairs of local vertex indices
constexpr int tetrahedron_edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_CORE_H
