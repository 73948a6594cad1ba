// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_SCALED_METRIC_FIELD_H
#define CGAL_LCT_SCALED_METRIC_FIELD_H

#include <CGAL/LCT/Exceptions.h>
#include <Eigen/Dense>
#include <cmath>
#include <string>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTClasses
  The metric \f$ s\,M(x) \f$ of another field \f$ M \f$: edge lengths scale by \f$ \sqrt{s} \f$ and the
  number of vertices of a unit mesh by \f$ s^{d/2} \f$. Model of `MetricField`.
  To aim at a number of vertices, use the named parameter `number_of_vertices` of the entry points.
*/
template <typename MetricField>
class Scaled_metric_field
{
public:
  static constexpr int dimension = MetricField::dimension;
  typedef typename MetricField::Point Point;
  typedef typename MetricField::Tensor Tensor;

  Scaled_metric_field(const MetricField& m, double s) : m_m(m), m_s(s)
  {
    if(!(s > 0) || !std::isfinite(s))
      throw Invalid_input_error("Scaled_metric_field: the scale factor must be positive and finite, got " +
                                std::to_string(s));
  }
  Tensor operator()(const Point& p) const { return m_s * m_m(p); }
  double scale() const { return m_s; }
  void set_scale(double s) { m_s = s; }
  const MetricField& base() const { return m_m; }

private:
  MetricField m_m;
  double m_s;
};

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_SCALED_METRIC_FIELD_H
