// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_FUNCTOR_METRIC_FIELD_H
#define CGAL_LCT_FUNCTOR_METRIC_FIELD_H

#include <CGAL/LCT/internal/metric_tensors.h>
#include <utility>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTClasses
  A metric field given by a user functor returning the tensor at a point. Every returned tensor
  is checked: a NaN or non-SPD tensor throws `Invalid_input_error` naming the point.
  Model of `MetricField`.
  \tparam D the dimension
  \tparam F a functor `Eigen::Matrix<double,D,D> operator()(const Eigen::Matrix<double,D,1>&)`
*/
template <int D, typename F>
class Functor_metric_field
{
public:
  static constexpr int dimension = D;
  typedef Eigen::Matrix<double, D, 1> Point;
  typedef Eigen::Matrix<double, D, D> Tensor;

  explicit Functor_metric_field(F f) : m_f(std::move(f)) {}
  Tensor operator()(const Point& p) const
  {
    Tensor M = m_f(p);
    internal::check_spd<D>(M, p, "Functor_metric_field");
    return M;
  }

private:
  F m_f;
};

/// \ingroup PkgLCTClasses
/// helper to deduce the functor type
template <int D, typename F>
Functor_metric_field<D, F> make_functor_metric_field(F f) { return Functor_metric_field<D, F>(std::move(f)); }

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_FUNCTOR_METRIC_FIELD_H
