// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_CURVATURE_TENSORS_H
#define CGAL_LCT_INTERNAL_CURVATURE_TENSORS_H

// Groundwork for surface remeshing (issue #4): per-vertex curvature tensors of a triangle mesh by
// Rusinkiewicz's per-face estimation ("Estimating curvatures and their derivatives on triangle
// meshes", 3DPVT 2004), written from the paper:
//  1. vertex normals: face normals weighted by the face angle at the vertex;
//  2. per face, in an orthonormal frame (u_f, v_f) of its plane, the second fundamental form
//     II = [[e, f], [f, g]] by least squares on the three edges: II (e_i . u_f, e_i . v_f)^T =
//     ((n_b - n_a) . u_f, (n_b - n_a) . v_f)^T for the edge e_i = p_b - p_a;
//  3. each face tensor is re-expressed in the tangent frame of each of its vertices (rotating the
//     face frame onto the vertex's tangent plane) and accumulated with the vertex's share of the
//     face area (one third);
//  4. eigen-decomposition: principal curvatures k1 >= k2 and directions.
// A smoothing pass averages the tensors (as 3x3 tangent tensors) over each vertex's one-ring.
// Sign convention: II e = dN along e, so outward normals on a sphere of radius R give
// k1 = k2 = +1/R; the metric uses |k| only.

#include <Eigen/Dense>
#include <CGAL/LCT/Exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

typedef Eigen::Vector3d V3c;
typedef Eigen::Matrix3d M3c;

struct Curvature_at_vertex
{
  double k1 = 0., k2 = 0.;   // principal curvatures, |k1| >= |k2|
  V3c d1 = V3c::UnitX(), d2 = V3c::UnitY(), normal = V3c::UnitZ();
  M3c tensor = M3c::Zero();  // the shape operator as a 3x3 symmetric tangent tensor
};

/// the rotation taking the unit vector a to the unit vector b (Rodrigues; -I for opposite vectors)
inline M3c rotation_between(const V3c& a, const V3c& b)
{
  const V3c axis = a.cross(b);
  const double s = axis.norm(), c = a.dot(b);
  if(s <= 1e-12) return c >= 0 ? M3c::Identity() : M3c(-M3c::Identity());
  const V3c k = axis / s;
  M3c K;
  K << 0, -k[2], k[1], k[2], 0, -k[0], -k[1], k[0], 0;
  return M3c::Identity() + s * K + (1 - c) * K * K;
}

/// 1. vertex normals: face normals weighted by the face angle at the vertex (the z axis where
/// none); `area` receives each vertex's share of the face areas (one third)
inline void angle_weighted_normals(const std::vector<V3c>& p, const std::vector<std::array<int, 3>>& f,
                                   std::vector<V3c>& n, std::vector<double>& area)
{
  const std::size_t nv = p.size();
  n.assign(nv, V3c::Zero());
  area.assign(nv, 0.);
  for(const auto& t : f) {
    const V3c fn = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
    const double a2 = fn.norm();
    if(!(a2 > 0)) continue;
    for(int k = 0; k < 3; ++k) {
      const V3c e1 = (p[t[(k + 1) % 3]] - p[t[k]]).normalized(), e2 = (p[t[(k + 2) % 3]] - p[t[k]]).normalized();
      const double ang = std::acos(std::max(-1., std::min(1., e1.dot(e2))));
      n[t[k]] += ang * fn / a2;
      area[t[k]] += a2 / 6.;
    }
  }
  for(std::size_t i = 0; i < nv; ++i) {
    if(n[i].norm() > 0) n[i].normalize();
    else n[i] = V3c::UnitZ();
  }
}

/// 2-3. per face, the second fundamental form by least squares on its three edges (the normals'
/// change along each), re-expressed in the tangent plane of each of its vertices and averaged
/// there with the faces' area shares
inline std::vector<M3c> face_curvature_tensors(const std::vector<V3c>& p, const std::vector<std::array<int, 3>>& f,
                                               const std::vector<V3c>& n)
{
  const std::size_t nv = p.size();
  std::vector<M3c> T(nv, M3c::Zero());
  std::vector<double> w(nv, 0.);
  for(const auto& t : f) {
    const V3c e[3] = {p[t[2]] - p[t[1]], p[t[0]] - p[t[2]], p[t[1]] - p[t[0]]};
    const V3c fnr = e[0].cross(e[1]);
    const double a2 = fnr.norm();
    if(!(a2 > 0)) continue;
    const V3c fn = fnr / a2;
    const V3c fu = e[0].normalized();
    const V3c fv = fn.cross(fu);
    // least squares: unknowns (e, f, g)
    Eigen::Matrix<double, 6, 3> A = Eigen::Matrix<double, 6, 3>::Zero();
    Eigen::Matrix<double, 6, 1> b;
    for(int k = 0; k < 3; ++k) {
      const double u = e[k].dot(fu), v = e[k].dot(fv);
      // edge k goes from vertex (k+1)%3 to (k+2)%3
      const V3c dn = n[t[(k + 2) % 3]] - n[t[(k + 1) % 3]];
      A(2 * k, 0) = u; A(2 * k, 1) = v;
      A(2 * k + 1, 1) = u; A(2 * k + 1, 2) = v;
      b[2 * k] = dn.dot(fu);
      b[2 * k + 1] = dn.dot(fv);
    }
    const Eigen::Vector3d x = (A.transpose() * A).ldlt().solve(A.transpose() * b);
    // as a 3x3 tensor in world coordinates on the face plane
    const M3c Tf = x[0] * fu * fu.transpose() + x[1] * (fu * fv.transpose() + fv * fu.transpose()) +
                   x[2] * fv * fv.transpose();
    for(int k = 0; k < 3; ++k) {
      const int vi = t[k];
      // rotate the face plane onto the vertex tangent plane (rotation taking fn to n[vi])
      const M3c R = rotation_between(fn, n[vi]);
      const double wt = a2 / 6.;
      T[vi] += wt * (R * Tf * R.transpose());
      w[vi] += wt;
    }
  }
  for(std::size_t i = 0; i < nv; ++i)
    if(w[i] > 0) T[i] /= w[i];
  return T;
}

/// the smoothing: `iterations` one-ring averages of the tangent tensors, each rotated onto the
/// vertex's tangent plane, with bilateral weights
inline void smooth_curvature_tensors(const std::vector<std::array<int, 3>>& f, const std::vector<V3c>& n,
                                     const std::vector<double>& area, std::vector<M3c>& T, int iterations)
{
  const std::size_t nv = n.size();
  // the angle scale of the bilateral weights below (15 degrees; measured on fandisk, fertility
  // and the rocker arm against plain averaging: see the manual)
  const double smoothing_normal_scale = 15. * M_PI / 180.;
  std::vector<std::vector<int>> nb(nv);
  for(const auto& t : f)
    for(int k = 0; k < 3; ++k) {
      nb[t[k]].push_back(t[(k + 1) % 3]);
      nb[t[k]].push_back(t[(k + 2) % 3]);
    }
  for(auto& l : nb) { std::sort(l.begin(), l.end()); l.erase(std::unique(l.begin(), l.end()), l.end()); }
  for(int it = 0; it < iterations; ++it) {
    std::vector<M3c> S(nv);
    for(std::size_t i = 0; i < nv; ++i) {
      M3c acc = area[i] * T[i];
      double wa = area[i];
      for(int j : nb[i]) {
        const M3c R = rotation_between(n[j], n[i]);
        // bilateral weight: neighbours across a tight bend (normals far apart) count less,
        // so that the smoothing removes estimation noise without flattening the curvature
        // peak of a narrow blend
        const double ang = std::acos(std::max(-1., std::min(1., n[j].dot(n[i]))));
        const double s = ang / smoothing_normal_scale;
        const double wj = area[j] * std::exp(-s * s);
        acc += wj * (R * T[j] * R.transpose());
        wa += wj;
      }
      S[i] = wa > 0 ? M3c(acc / wa) : T[i];
    }
    T.swap(S);
  }
}

/// Rusinkiewicz per-face curvature estimation; `smoothing_iterations` one-ring averages of the
/// tangent tensors follow. Throws Invalid_input_error on an index out of range or an empty mesh.
inline std::vector<Curvature_at_vertex> estimate_curvature_tensors(const std::vector<V3c>& p,
                                                                   const std::vector<std::array<int, 3>>& f,
                                                                   int smoothing_iterations = 0)
{
  if(p.empty() || f.empty()) throw Invalid_input_error("curvature estimation: empty mesh");
  const std::size_t nv = p.size();
  for(std::size_t t = 0; t < f.size(); ++t)
    for(int k = 0; k < 3; ++k)
      if(f[t][k] < 0 || f[t][k] >= int(nv))
        throw Invalid_input_error("face " + std::to_string(t + 1) + " has a vertex index out of range");
  std::vector<V3c> n;
  std::vector<double> area;
  angle_weighted_normals(p, f, n, area);
  std::vector<M3c> T = face_curvature_tensors(p, f, n);
  if(smoothing_iterations > 0) smooth_curvature_tensors(f, n, area, T, smoothing_iterations);
  // 4. principal curvatures in any tangent frame
  std::vector<Curvature_at_vertex> out(nv);
  for(std::size_t i = 0; i < nv; ++i) {
    const V3c a = std::abs(n[i][0]) < 0.9 ? V3c::UnitX() : V3c::UnitY();
    const V3c vu = (a - a.dot(n[i]) * n[i]).normalized();
    const V3c vv = n[i].cross(vu);
    Eigen::Matrix2d II;
    II << vu.dot(T[i] * vu), vu.dot(T[i] * vv), vv.dot(T[i] * vu), vv.dot(T[i] * vv);
    II = 0.5 * (II + II.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(II);
    int i1 = std::abs(es.eigenvalues()[1]) >= std::abs(es.eigenvalues()[0]) ? 1 : 0;
    Curvature_at_vertex& c = out[i];
    c.k1 = es.eigenvalues()[i1];
    c.k2 = es.eigenvalues()[1 - i1];
    c.d1 = (es.eigenvectors()(0, i1) * vu + es.eigenvectors()(1, i1) * vv).normalized();
    c.d2 = n[i].cross(c.d1);
    c.normal = n[i];
    c.tensor = 0.5 * (T[i] + T[i].transpose());
  }
  return out;
}

/// The curvature metric of Fu et al. 2014 (Section 4): M = Q diag(|k1|^, |k2|^, 0) Q^T with
/// Q = [d1, d2, N] and |k|^ = max(|k|, floor) (the paper: floor = 1e-4).
inline M3c curvature_metric(const Curvature_at_vertex& c, double floor = 1e-4)
{
  const double a = std::max(std::abs(c.k1), floor), b = std::max(std::abs(c.k2), floor);
  return a * c.d1 * c.d1.transpose() + b * c.d2 * c.d2.transpose();
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_CURVATURE_TENSORS_H
