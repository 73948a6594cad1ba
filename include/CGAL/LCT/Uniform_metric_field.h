// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_UNIFORM_METRIC_FIELD_H
#define CGAL_LCT_UNIFORM_METRIC_FIELD_H

#include <CGAL/LCT/internal/metric_tensors.h>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTClasses
  A constant metric \f$ M(x) = M_0 \f$. Model of `MetricField`.
  \tparam D the dimension (2 or 3)
*/
template <int D>
class Uniform_metric_field
{
public:
  static constexpr int dimension = D;
  typedef Eigen::Matrix<double, D, 1> Point;
  typedef Eigen::Matrix<double, D, D> Tensor;

  /// the identity metric (isotropic, unit edge length 1)
  Uniform_metric_field() : m_M(Tensor::Identity()) {}
  /// \pre `M` is symmetric positive definite (else `Invalid_input_error`)
  explicit Uniform_metric_field(const Tensor& M) : m_M(M)
  {
    internal::check_spd<D>(M, Point::Zero(), "Uniform_metric_field");
  }
  Tensor operator()(const Point&) const { return m_M; }

private:
  Tensor m_M;
};

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_UNIFORM_METRIC_FIELD_H
