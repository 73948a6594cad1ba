// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_METRIC_TENSORS_H
#define CGAL_LCT_INTERNAL_METRIC_TENSORS_H

#include <CGAL/LCT/Exceptions.h>
#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {
namespace LCT {
namespace internal {

template <int D>
std::string point_to_string(const Eigen::Matrix<double, D, 1>& p)
{
  std::ostringstream os;
  os.precision(10);
  os << "(";
  for(int i = 0; i < D; ++i) os << (i ? ", " : "") << p[i];
  os << ")";
  return os.str();
}

/// true if M is finite, symmetric (to 1e-9 relative) and positive definite
template <int D>
bool is_spd(const Eigen::Matrix<double, D, D>& M);

template <>
inline bool is_spd<2>(const Eigen::Matrix<double, 2, 2>& M)
{
  // Sylvester's criterion, written out (this is on the hot path of every line-search trial)
  const double a = M(0, 0), b = M(0, 1), c = M(1, 0), d = M(1, 1);
  if(!(std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d))) return false;
  const double sc = std::max(std::max(std::abs(a), std::abs(d)), std::max(std::abs(b), std::abs(c)));
  if(!(sc > 0) || std::abs(b - c) > 1e-9 * sc) return false;
  return a > 0 && a * d - b * c > 1e-300 && a * d - b * c > 1e-24 * sc * sc;
}

template <int D>
bool is_spd(const Eigen::Matrix<double, D, D>& M)
{
  if(!M.allFinite()) return false;
  const double sc = M.cwiseAbs().maxCoeff();
  if(!(sc > 0)) return false;
  if((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-9 * sc) return false;
  Eigen::LLT<Eigen::Matrix<double, D, D>> llt(M);
  if(llt.info() != Eigen::Success) return false;
  // reject numerically singular tensors
  const double d = llt.matrixL().toDenseMatrix().diagonal().minCoeff();
  return d > 1e-150;
}

/// throws Invalid_input_error naming the point if M is not SPD
template <int D>
void check_spd(const Eigen::Matrix<double, D, D>& M, const Eigen::Matrix<double, D, 1>& p,
               const char* who = "metric field")
{
  if(!is_spd<D>(M)) {
    std::ostringstream os;
    os.precision(10);
    os << who << ": tensor at point " << point_to_string<D>(p)
       << (M.allFinite() ? " is not symmetric positive definite: " : " is not finite (NaN or inf): ");
    for(int i = 0; i < D; ++i)
      for(int j = 0; j < D; ++j) os << M(i, j) << (i == D - 1 && j == D - 1 ? "" : " ");
    throw Invalid_input_error(os.str());
  }
}

/// The majorant Q|Lambda|Q^T + delta I of a symmetric matrix (Eq. 1)
template <int D>
Eigen::Matrix<double, D, D> majorant(const Eigen::Matrix<double, D, D>& H, double delta)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es;
  es.computeDirect(Eigen::Matrix<double, D, D>(0.5 * (H + H.transpose()))); // closed form for 2x2, 3x3
  Eigen::Matrix<double, D, 1> l = es.eigenvalues().cwiseAbs();
  Eigen::Matrix<double, D, D> M = es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
  M += delta * Eigen::Matrix<double, D, D>::Identity();
  return 0.5 * (M + M.transpose());
}

/// det(M)^(-1/(2p+D)) M (Eq. 1), the L^p-optimal normalisation of a Hessian metric
template <int D>
Eigen::Matrix<double, D, D> normalise_hessian_metric(const Eigen::Matrix<double, D, D>& M, double p)
{
  const double det = M.determinant();
  if(p == 1. && D == 2) return (1. / std::sqrt(std::sqrt(det))) * M; // det^(-1/4), the common case
  return std::pow(det, -1. / (2. * p + D)) * M;
}

/// log M of an SPD tensor (through its eigen-decomposition)
template <int D>
Eigen::Matrix<double, D, D> spd_logarithm(const Eigen::Matrix<double, D, D>& M)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es(Eigen::Matrix<double, D, D>(0.5 * (M + M.transpose())));
  const Eigen::Matrix<double, D, 1> l = es.eigenvalues().array().log().matrix();
  const Eigen::Matrix<double, D, D> R = es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
  return 0.5 * (R + R.transpose());
}

/// exp L of a symmetric matrix (closed-form eigen-decomposition: the eigenvalues of a logarithm
/// are of moderate size, so its absolute accuracy is enough; this is on the metric field's path)
template <int D>
Eigen::Matrix<double, D, D> spd_exponential(const Eigen::Matrix<double, D, D>& L)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es;
  es.computeDirect(Eigen::Matrix<double, D, D>(0.5 * (L + L.transpose())));
  const Eigen::Matrix<double, D, 1> l = es.eigenvalues().array().exp().matrix();
  const Eigen::Matrix<double, D, D> R = es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
  return 0.5 * (R + R.transpose());
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_METRIC_TENSORS_H
