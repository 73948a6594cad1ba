// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_HESSIAN_METRIC_FIELD_H
#define CGAL_LCT_HESSIAN_METRIC_FIELD_H

#include <CGAL/LCT/internal/metric_tensors.h>
#include <utility>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTClasses
  The metric induced by the Hessian of a function \f$ u \f$ (Eq.\ 1 of Fu et al.\ 2014):
  \f$ M = Q|\Lambda|Q^T + \delta I \f$ (the majorant of \f$ \partial^2 u = Q\Lambda Q^T \f$), normalised
  for the \f$ L^p \f$ interpolation error as \f$ \mathbf{M} = \det(M)^{-1/(2p+d)} M \f$.
  With \f$ p = 1, d = 2 \f$ this is \f$ \det(M)^{-1/4} M \f$. Model of `MetricField`.
  \tparam D the dimension
  \tparam HessianFunctor `Eigen::Matrix<double,D,D> operator()(const Eigen::Matrix<double,D,1>&)`
          returning the exact Hessian of \f$ u \f$.
*/
template <int D, typename HessianFunctor>
class Hessian_metric_field
{
public:
  static constexpr int dimension = D;
  typedef Eigen::Matrix<double, D, 1> Point;
  typedef Eigen::Matrix<double, D, D> Tensor;

  /// \param h the functor returning the exact Hessian of \f$ u \f$
  /// \param delta the regularisation \f$ \delta \f$ of Eq. 1 (the paper: 1e-8)
  /// \param p the exponent of the \f$ L^p \f$ norm (the paper: 1)
  explicit Hessian_metric_field(HessianFunctor h, double delta = 1e-8, double p = 1.)
    : m_h(std::move(h)), m_delta(delta), m_p(p)
  {
    if(!(delta > 0) || !(p > 0))
      throw Invalid_input_error("Hessian_metric_field: delta and p must be positive");
  }

  Tensor operator()(const Point& x) const
  {
    const Tensor H = m_h(x);
    if(!H.allFinite())
      throw Invalid_input_error("Hessian_metric_field: Hessian at point " + internal::point_to_string<D>(x) +
                                " is not finite (NaN or inf)");
    return internal::normalise_hessian_metric<D>(internal::majorant<D>(H, m_delta), m_p);
  }

  const HessianFunctor& hessian() const { return m_h; }

private:
  HessianFunctor m_h;
  double m_delta, m_p;
};

/// \ingroup PkgLCTClasses
/// helper to deduce the Hessian functor type
template <int D, typename HessianFunctor>
Hessian_metric_field<D, HessianFunctor> make_hessian_metric_field(HessianFunctor h, double delta = 1e-8, double p = 1.)
{
  return Hessian_metric_field<D, HessianFunctor>(std::move(h), delta, p);
}

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_HESSIAN_METRIC_FIELD_H
