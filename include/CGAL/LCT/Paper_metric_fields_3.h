// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_PAPER_METRIC_FIELDS_3_H
#define CGAL_LCT_PAPER_METRIC_FIELDS_3_H

// The analytic 3D metrics of Fu et al. 2014, Section 4.3 (Figs. 14, 15, 16 and 1-right), as
// specified in issue #3 of this package.

#include <CGAL/LCT/Exceptions.h>
#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <string>

namespace CGAL {
namespace LCT {
namespace paper {

typedef Eigen::Vector3d Point_3;
typedef Eigen::Matrix3d Tensor_3;

/// Fig. 14 on [0.1, 1.1]^3: M = diag(h^-2, 25, 25), h = 0.0025 + 0.2 (1 - exp(-|x - 0.6|))
struct Fig14_metric
{
  Tensor_3 operator()(const Point_3& p) const
  {
    const double h = 0.0025 + 0.2 * (1. - std::exp(-std::abs(p[0] - 0.6)));
    return Eigen::Vector3d(1. / (h * h), 25., 25.).asDiagonal();
  }
};

/// Fig. 15 on [1, 11]^3: M = lambda^2 e_r e_r^T + e_theta e_theta^T + e_z e_z^T, e_r = (x, y, 0)/r,
/// lambda = 2 / (0.1 + 2 (1 - exp(-0.01 |x^2 + y^2 - 49|)))
struct Fig15_metric
{
  Tensor_3 operator()(const Point_3& p) const
  {
    const double r2 = p[0] * p[0] + p[1] * p[1];
    const double l = 2. / (0.1 + 2. * (1. - std::exp(-0.01 * std::abs(r2 - 49.))));
    if(r2 <= 0) return Tensor_3::Identity();
    const Point_3 e(p[0] / std::sqrt(r2), p[1] / std::sqrt(r2), 0.);
    return Tensor_3::Identity() + (l * l - 1.) * e * e.transpose();
  }
};

/// Fig. 16 on the unit ball: M = 1000 q q^T + 10 (I - q q^T), q = (2 cos 6x, 1, 0) / ||.||
struct Fig16_metric
{
  Tensor_3 operator()(const Point_3& p) const
  {
    Point_3 q(2. * std::cos(6. * p[0]), 1., 0.);
    q.normalize();
    return 10. * Tensor_3::Identity() + 990. * q * q.transpose();
  }
};

/// Fig. 1-right on [1, 11]^3: M = lambda^2 e e^T + (I - e e^T), e = x/||x||,
/// lambda = 1 / (0.025 + 1 - exp(-0.01 | ||x||^2 - 49 |))
struct Fig1r_metric
{
  Tensor_3 operator()(const Point_3& p) const
  {
    const double n2 = p.squaredNorm();
    const double l = 1. / (0.025 + 1. - std::exp(-0.01 * std::abs(n2 - 49.)));
    if(n2 <= 0) return Tensor_3::Identity();
    const Point_3 e = p / std::sqrt(n2);
    return Tensor_3::Identity() + (l * l - 1.) * e * e.transpose();
  }
};

/// A type-erased 3D metric field with the paper's domain box
struct Any_metric_field_3
{
  static constexpr int dimension = 3;
  typedef Point_3 Point;
  typedef Tensor_3 Tensor;
  std::function<Tensor_3(const Point_3&)> metric;
  double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1}; // bounding box of the paper's domain
  bool ball = false;                          // Fig. 16: the unit ball
  Tensor_3 operator()(const Point_3& p) const { return metric(p); }
};

/// names: fig14, fig15, fig16, fig1r, uniform (the identity on the unit cube), the metric times `scale`
inline Any_metric_field_3 named_metric_3(const std::string& name, double scale = 1.)
{
  if(!(scale > 0) || !std::isfinite(scale))
    throw Invalid_input_error("metric scale must be positive and finite");
  Any_metric_field_3 r;
  auto box = [&](double a, double b) { for(int i = 0; i < 3; ++i) { r.lo[i] = a; r.hi[i] = b; } };
  if(name == "fig14") { Fig14_metric m; r.metric = [m, scale](const Point_3& p) { return Tensor_3(scale * m(p)); }; box(0.1, 1.1); }
  else if(name == "fig15") { Fig15_metric m; r.metric = [m, scale](const Point_3& p) { return Tensor_3(scale * m(p)); }; box(1, 11); }
  else if(name == "fig16") { Fig16_metric m; r.metric = [m, scale](const Point_3& p) { return Tensor_3(scale * m(p)); }; box(-1, 1); r.ball = true; }
  else if(name == "fig1r") { Fig1r_metric m; r.metric = [m, scale](const Point_3& p) { return Tensor_3(scale * m(p)); }; box(1, 11); }
  else if(name == "uniform") { r.metric = [scale](const Point_3&) { return Tensor_3(scale * Tensor_3::Identity()); }; box(0, 1); }
  else throw Invalid_input_error("unknown metric name '" + name + "' (known: fig14, fig15, fig16, fig1r, uniform)");
  return r;
}

} // namespace paper
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_PAPER_METRIC_FIELDS_3_H
