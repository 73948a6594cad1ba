// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_HESSIAN_RECOVERY_H
#define CGAL_LCT_HESSIAN_RECOVERY_H

// Hessian recovery of a P1 field (values at the vertices) by least squares on vertex patches:
// at each vertex v, u is fitted by a full cubic polynomial over the vertices of the k-ring of v
// (k grown until the patch holds twice as many points as the cubic has coefficients and its
// least-squares system is well conditioned; at least 3 rings on the boundary), and the
// Hessian at v is that of the cubic at v. Exact on quadratics (and cubics) on any mesh;
// measured second order in h on smooth fields on jittered meshes, interior and boundary
// vertices alike (a quadratic fit, the usual choice, is first order: its Hessian is constant
// over the patch); see the user manual, "Metrics from a solution".

#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/internal/core.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// neighbours of every vertex through the simplices (each list sorted, without the vertex)
template <int K>
std::vector<std::vector<int>> vertex_neighbours(std::size_t n, const std::vector<std::array<int, K>>& simplices)
{
  std::vector<std::vector<int>> nb(n);
  for(const auto& s : simplices)
    for(int i = 0; i < K; ++i)
      for(int j = 0; j < K; ++j)
        if(i != j) nb[s[i]].push_back(s[j]);
  for(auto& l : nb) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  return nb;
}

/// the vertices of the facets (K-1 vertices) that belong to one simplex only
template <int K>
std::vector<char> boundary_vertex_flags(std::size_t n, const std::vector<std::array<int, K>>& simplices)
{
  std::map<std::array<int, K - 1>, int> count;
  for(const auto& s : simplices)
    for(int skip = 0; skip < K; ++skip) {
      std::array<int, K - 1> f;
      int m = 0;
      for(int k = 0; k < K; ++k)
        if(k != skip) f[m++] = s[k];
      std::sort(f.begin(), f.end());
      ++count[f];
    }
  std::vector<char> b(n, 0);
  for(const auto& fc : count)
    if(fc.second == 1)
      for(int v : fc.first) b[v] = 1;
  return b;
}

/// a non-empty mesh whose simplices' vertex indices are in [0, n); `who` names the caller
template <int K>
void check_simplices(std::size_t n, const std::vector<std::array<int, K>>& simplices, const std::string& who)
{
  if(n == 0 || simplices.empty()) throw Invalid_input_error(who + ": empty mesh");
  for(std::size_t t = 0; t < simplices.size(); ++t)
    for(int k = 0; k < K; ++k)
      if(simplices[t][k] < 0 || simplices[t][k] >= int(n))
        throw Invalid_input_error(who + ": simplex " + std::to_string(t) + " has a vertex index out of range");
}

/// checks sizes, indices and finiteness of a P1 field on a simplicial mesh; `who` names the caller
template <int DP, int K>
void check_p1_field(const std::vector<Eigen::Matrix<double, DP, 1>>& points,
                    const std::vector<std::array<int, K>>& simplices, const std::vector<double>& values,
                    const std::string& who)
{
  check_simplices<K>(points.size(), simplices, who);
  if(values.size() != points.size())
    throw Invalid_input_error(who + ": " + std::to_string(values.size()) + " values for " +
                              std::to_string(points.size()) + " vertices");
  for(std::size_t i = 0; i < points.size(); ++i) {
    if(!points[i].allFinite()) throw Invalid_input_error(who + ": vertex " + std::to_string(i) + " is not finite");
    if(!std::isfinite(values[i]))
      throw Invalid_input_error(who + ": the value at vertex " + std::to_string(i) + " is not finite");
  }
}

/// per-vertex tangent frames of a triangle surface (normal: the area-weighted mean of the
/// incident face normals); `degenerate[v]` set where there is no normal (the frame is then
/// that of the z axis)
inline std::vector<Eigen::Matrix<double, 3, 2>> surface_frames(const std::vector<Eigen::Vector3d>& points,
                                                               const std::vector<std::array<int, 3>>& triangles,
                                                               std::vector<char>* degenerate = nullptr)
{
  std::vector<Eigen::Vector3d> n(points.size(), Eigen::Vector3d::Zero());
  for(const auto& t : triangles) {
    const Eigen::Vector3d a = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
    for(int k = 0; k < 3; ++k) n[t[k]] += a;
  }
  std::vector<Eigen::Matrix<double, 3, 2>> B(points.size());
  if(degenerate) degenerate->assign(points.size(), 0);
  for(std::size_t v = 0; v < points.size(); ++v) {
    const bool ok = n[v].norm() > 0;
    if(!ok && degenerate) (*degenerate)[v] = 1;
    B[v] = tangent_basis(ok ? Eigen::Vector3d(n[v].normalized()) : Eigen::Vector3d(0, 0, 1));
  }
  return B;
}

/// the vertices within `rings` rings of v (v first)
inline void k_ring(int v, int rings, const std::vector<std::vector<int>>& nb, std::vector<int>& out,
                   std::vector<int>& mark, int stamp)
{
  out.assign(1, v);
  mark[v] = stamp;
  std::size_t begin = 0;
  for(int r = 0; r < rings; ++r) {
    const std::size_t end = out.size();
    for(std::size_t i = begin; i < end; ++i)
      for(int w : nb[out[i]])
        if(mark[w] != stamp) { mark[w] = stamp; out.push_back(w); }
    begin = end;
  }
}

/// the number of coefficients of a polynomial of degree 2 or 3 in D variables
template <int D>
constexpr int polynomial_size(int degree)
{
  return degree == 2 ? 1 + D + D * (D + 1) / 2 : 1 + D + D * (D + 1) / 2 + D * (D + 1) * (D + 2) / 6;
}

/// least-squares fit of a polynomial of degree 2 (a + g.x + x^T H x / 2) or 3 (plus the cubic
/// terms) to the values at the points x (in R^D, centred on the patch's vertex); H is its
/// Hessian at the vertex. Returns false when the points do not determine the polynomial, or
/// its least-squares system is worse conditioned than `min_conditioning` (the ratio of the last
/// to the first diagonal entry of the pivoted QR factor).
template <int D>
bool fit_polynomial_hessian(const std::vector<Vec<D>>& x, const std::vector<double>& u, int degree, Mat<D>& H,
                           double min_conditioning = 1e-3)
{
  const int m = polynomial_size<D>(degree);
  const int n = int(x.size());
  if(n < m) return false;
  // the fit runs in whitened coordinates q = W x (W^T W = inverse of the second moments of the
  // patch about the vertex): on an anisotropic mesh the patch is stretched, and in its own
  // coordinates the least-squares system would be ill-conditioned by the stretching squared
  Mat<D> C = Mat<D>::Zero();
  for(const auto& p : x) C += p * p.transpose();
  C /= double(n);
  Eigen::SelfAdjointEigenSolver<Mat<D>> es(C);
  if(!(es.eigenvalues().minCoeff() > 1e-24 * es.eigenvalues().maxCoeff())) return false; // flat patch
  const Mat<D> W = es.eigenvalues().cwiseSqrt().cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
  Eigen::MatrixXd A(n, m);
  Eigen::VectorXd b(n);
  for(int r = 0; r < n; ++r) {
    const Vec<D> q = W * x[r];
    int c = 0;
    A(r, c++) = 1.;
    for(int i = 0; i < D; ++i) A(r, c++) = q[i];
    for(int i = 0; i < D; ++i)
      for(int j = i; j < D; ++j) A(r, c++) = i == j ? 0.5 * q[i] * q[i] : q[i] * q[j];
    if(degree == 3)
      for(int i = 0; i < D; ++i)
        for(int j = i; j < D; ++j)
          for(int k = j; k < D; ++k) A(r, c++) = q[i] * q[j] * q[k];
    b[r] = u[r] - u[0];
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  // refuse an ill-conditioned patch (for instance a boundary vertex's 1-ring spans only two
  // layers of points along the normal, where z, z^2 and z^3 are nearly dependent): the caller
  // grows the patch
  const double r0 = std::abs(qr.matrixQR()(0, 0)), rm = std::abs(qr.matrixQR()(m - 1, m - 1));
  if(!(rm > min_conditioning * r0)) return false;
  const Eigen::VectorXd c = qr.solve(b);
  int k = 1 + D;
  Mat<D> Hq;
  for(int i = 0; i < D; ++i)
    for(int j = i; j < D; ++j) { Hq(i, j) = Hq(j, i) = c[k++]; }
  H = W.transpose() * Hq * W; // u(x) = v(W x): the Hessian in x
  return true;
}

/// the patch fit at every vertex; `local(v, patch, x)` writes the patch's points in the fit's
/// coordinates (R^D, centred on v)
template <int D, int K, typename Local>
std::vector<Mat<D>> recover_on_patches(std::size_t n, const std::vector<std::array<int, K>>& simplices,
                                       const std::vector<double>& values, const Local& local,
                                       const std::string& who)
{
  const auto nb = vertex_neighbours<K>(n, simplices);
  const auto on_boundary = boundary_vertex_flags<K>(n, simplices);
  std::vector<Mat<D>> H(n, Mat<D>::Zero());
  std::vector<int> mark(n, -1), patch;
  int stamp = 0;
  std::vector<Vec<D>> x;
  std::vector<double> u;
  for(std::size_t v = 0; v < n; ++v) {
    if(nb[v].empty()) continue; // a vertex of no simplex: nothing to recover (Hessian 0)
    // a cubic fit (a quadratic where the patch cannot determine one, on tiny meshes); a boundary
    // vertex's patch is one-sided: at least 3 rings, so that it spans enough layers inward
    // last resort: the quadratic on the widest patch, any conditioning (only an exactly
    // degenerate patch fails)
    bool ok = false;
    for(int attempt = 0; attempt < 3 && !ok; ++attempt) {
      const int degree = attempt == 0 ? 3 : 2;
      const int m = polynomial_size<D>(degree);
      for(int rings = attempt == 2 ? 6 : on_boundary[v] ? 3 : 1; rings <= 6 && !ok; ++rings) {
        k_ring(int(v), rings, nb, patch, mark, ++stamp);
        if(int(patch.size()) < 2 * m && rings < 6) continue;
        local(int(v), patch, x);
        u.resize(patch.size());
        for(std::size_t i = 0; i < patch.size(); ++i) u[i] = values[patch[i]];
        ok = fit_polynomial_hessian<D>(x, u, degree, H[v], attempt == 2 ? 1e-12 : 1e-3);
      }
    }
    if(!ok)
      throw Invalid_input_error(who + ": the neighbourhood of vertex " + std::to_string(v) +
                                " does not determine a quadratic (too few vertices, or aligned ones)");
  }
  return H;
}

} // namespace internal

/*!
  \ingroup PkgLCTClasses
  Recovers the Hessian of a P1 field (one value per vertex) on a triangle mesh (`D` = 2) or a
  tetrahedral mesh (`D` = 3), one symmetric tensor per vertex, by a least-squares cubic fit on
  vertex patches (the k-ring of each vertex, k grown until the patch holds at least twice as
  many vertices as a cubic has coefficients and the fit is well conditioned; boundary vertices
  use at least their 3-ring; a quadratic fit where no cubic can be). Exact (to rounding) when
  the field is a quadratic; second order in the mesh size on smooth fields on unstructured
  meshes, boundary vertices included. Vertices in no simplex get 0.
  \throws Invalid_input_error on an empty mesh, a size mismatch, an index out of range, a
  non-finite value or point, or a patch too degenerate to determine a quadratic (named).
*/
template <int D>
std::vector<Eigen::Matrix<double, D, D>> recover_hessians(const std::vector<Eigen::Matrix<double, D, 1>>& points,
                                                          const std::vector<std::array<int, D + 1>>& simplices,
                                                          const std::vector<double>& values)
{
  static_assert(D == 2 || D == 3, "recover_hessians: dimension 2 or 3");
  const std::string who = "recover_hessians";
  internal::check_p1_field<D, D + 1>(points, simplices, values, who);
  auto local = [&](int v, const std::vector<int>& patch, std::vector<internal::Vec<D>>& x) {
    x.resize(patch.size());
    for(std::size_t i = 0; i < patch.size(); ++i) x[i] = points[patch[i]] - points[v];
  };
  return internal::recover_on_patches<D, D + 1>(points.size(), simplices, values, local, who);
}

/*!
  \ingroup PkgLCTClasses
  Recovers the tangential Hessian of a P1 field on a triangle surface in \f$ \mathbb{R}^3 \f$, one
  3x3 tensor per vertex: \f$ T\,H_T\,T^T \f$, where \f$ T \f$ is an orthonormal basis of the tangent
  plane (normal: the area-weighted mean of the incident face normals) and \f$ H_T \f$ the Hessian of
  the least-squares cubic fit of the field over the patch projected on that plane. The
  tensors are zero along the normal. On a planar surface this is exact on quadratics; on a curved
  one it converges to the Riemannian Hessian of the field on the surface.
  \throws Invalid_input_error as `recover_hessians()`.
*/
inline std::vector<Eigen::Matrix3d> recover_surface_hessians(const std::vector<Eigen::Vector3d>& points,
                                                             const std::vector<std::array<int, 3>>& triangles,
                                                             const std::vector<double>& values)
{
  const std::string who = "recover_surface_hessians";
  internal::check_p1_field<3, 3>(points, triangles, values, who);
  std::vector<char> degenerate;
  const auto basis = internal::surface_frames(points, triangles, &degenerate);
  auto local = [&](int v, const std::vector<int>& patch, std::vector<internal::Vec<2>>& x) {
    if(degenerate[v])
      throw Invalid_input_error(who + ": the faces around vertex " + std::to_string(v) + " are degenerate (no normal)");
    x.resize(patch.size());
    for(std::size_t i = 0; i < patch.size(); ++i) x[i] = basis[v].transpose() * (points[patch[i]] - points[v]);
  };
  const auto H2 = internal::recover_on_patches<2, 3>(points.size(), triangles, values, local, who);
  std::vector<Eigen::Matrix3d> H(points.size());
  for(std::size_t v = 0; v < points.size(); ++v) H[v] = basis[v] * H2[v] * basis[v].transpose();
  return H;
}

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_HESSIAN_RECOVERY_H
