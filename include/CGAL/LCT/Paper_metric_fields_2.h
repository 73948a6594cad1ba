// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_PAPER_METRIC_FIELDS_2_H
#define CGAL_LCT_PAPER_METRIC_FIELDS_2_H

// The analytic 2D metrics of Fu et al. 2014, Section 4.1 (Examples I-IV), with exact Hessians.

#include <CGAL/LCT/Hessian_metric_field.h>
#include <CGAL/LCT/Functor_metric_field.h>
#include <CGAL/LCT/Exceptions.h>
#include <cmath>
#include <string>
#include <vector>
#include <functional>

namespace CGAL {
namespace LCT {
namespace paper {

typedef Eigen::Vector2d Point_2;
typedef Eigen::Matrix2d Tensor_2;

/// Example I: u = exp((x^2+y^2)/10)
struct Ex1_function
{
  double value(const Point_2& p) const { return std::exp((p.squaredNorm()) / 10.); }
  Tensor_2 hessian(const Point_2& p) const
  {
    const double x = p[0], y = p[1], u = value(p);
    Tensor_2 H;
    H << (0.2 + x * x / 25.) * u, x * y / 25. * u, x * y / 25. * u, (0.2 + y * y / 25.) * u;
    return H;
  }
};

/// Example II(a): u = tanh(10(sin 5y - 2x)) + x^2 y + y^3
struct Ex2a_function
{
  double value(const Point_2& p) const
  {
    const double x = p[0], y = p[1];
    return std::tanh(10. * (std::sin(5. * y) - 2. * x)) + x * x * y + y * y * y;
  }
  Tensor_2 hessian(const Point_2& p) const
  {
    const double x = p[0], y = p[1];
    const double s5 = std::sin(5. * y), c5 = std::cos(5. * y);
    const double w = 10. * (s5 - 2. * x);
    const double t = std::tanh(w), s = 1. - t * t; // tanh' = s, tanh'' = -2 t s
    const double wx = -20., wy = 50. * c5, wyy = -250. * s5;
    Tensor_2 H;
    const double hxx = -2. * t * s * wx * wx + 2. * y;
    const double hxy = -2. * t * s * wx * wy + 2. * x;
    const double hyy = -2. * t * s * wy * wy + s * wyy + 6. * y;
    H << hxx, hxy, hxy, hyy;
    return H;
  }
};

/// Example II(b): u = exp(3 cos((x^2+y^2)/5))
struct Ex2b_function
{
  double value(const Point_2& p) const { return std::exp(3. * std::cos(p.squaredNorm() / 5.)); }
  Tensor_2 hessian(const Point_2& p) const
  {
    const double x = p[0], y = p[1], c = p.squaredNorm() / 5.;
    const double u = value(p), sc = std::sin(c), cc = std::cos(c);
    const double gx = -3. * sc * 0.4 * x, gy = -3. * sc * 0.4 * y;
    const double gxx = -3. * cc * 0.16 * x * x - 3. * sc * 0.4;
    const double gyy = -3. * cc * 0.16 * y * y - 3. * sc * 0.4;
    const double gxy = -3. * cc * 0.16 * x * y;
    Tensor_2 H;
    H << u * (gx * gx + gxx), u * (gx * gy + gxy), u * (gx * gy + gxy), u * (gy * gy + gyy);
    return H;
  }
};

/// Example IV: u = exp(sin x + cos y)
struct Ex4_function
{
  double value(const Point_2& p) const { return std::exp(std::sin(p[0]) + std::cos(p[1])); }
  Tensor_2 hessian(const Point_2& p) const
  {
    const double sx = std::sin(p[0]), cx = std::cos(p[0]), sy = std::sin(p[1]), cy = std::cos(p[1]);
    const double u = std::exp(sx + cy);
    Tensor_2 H;
    const double gx = cx, gy = -sy;
    H << u * (gx * gx - sx), u * gx * gy, u * gx * gy, u * (gy * gy - cy);
    return H;
  }
};

/// Example III (not a Hessian metric): M = Q diag(lambda(r)^2, 1) Q^T, Q's first column x/|x|,
/// lambda(r) = 1 + 9 exp(-((r - 50)/10)^2), on [-100, 100]^2.
struct Ex3_metric
{
  Tensor_2 operator()(const Point_2& p) const
  {
    const double r = p.norm();
    const double l = 1. + 9. * std::exp(-((r - 50.) / 10.) * ((r - 50.) / 10.));
    if(r < 1e-300) return Tensor_2::Identity() * (l * l);
    const Point_2 e = p / r;
    return (l * l - 1.) * e * e.transpose() + Tensor_2::Identity();
  }
};

/// A type-erased 2D metric field with an optional scalar function (for ODT error reports)
struct Any_metric_field_2
{
  static constexpr int dimension = 2;
  typedef Point_2 Point;
  typedef Tensor_2 Tensor;
  std::function<Tensor_2(const Point_2&)> metric;
  std::function<double(const Point_2&)> function;      // empty unless a Hessian metric
  std::function<Tensor_2(const Point_2&)> hessian;     // empty unless a Hessian metric
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;       // the paper's domain
  Tensor_2 operator()(const Point_2& p) const { return metric(p); }
};

template <typename Fn>
Any_metric_field_2 make_hessian_example(Fn fn, double scale, double lo, double hi)
{
  Any_metric_field_2 r;
  auto hm = make_hessian_metric_field<2>([fn](const Point_2& p) { return fn.hessian(p); });
  r.metric = [hm, scale](const Point_2& p) { return Tensor_2(scale * hm(p)); };
  r.function = [fn](const Point_2& p) { return fn.value(p); };
  r.hessian = [fn](const Point_2& p) { return fn.hessian(p); };
  r.xmin = r.ymin = lo; r.xmax = r.ymax = hi;
  return r;
}

/// names: ex1, ex2a, ex2b, ex3, ex4 (metric M = scale * det(|H|)^(-1/4) |H| for Hessian ones)
inline Any_metric_field_2 named_metric_2(const std::string& name, double scale = 1.)
{
  if(!(scale > 0) || !std::isfinite(scale))
    throw Invalid_input_error("metric scale must be positive and finite");
  if(name == "ex1") return make_hessian_example(Ex1_function(), scale, -5.5, 5.5);
  if(name == "ex2a") return make_hessian_example(Ex2a_function(), scale, -5.5, 5.5);
  if(name == "ex2b") return make_hessian_example(Ex2b_function(), scale, -5.5, 5.5);
  if(name == "ex4") return make_hessian_example(Ex4_function(), scale, -5.5, 5.5);
  if(name == "ex3") {
    Any_metric_field_2 r;
    Ex3_metric m;
    r.metric = [m, scale](const Point_2& p) { return Tensor_2(scale * m(p)); };
    r.xmin = r.ymin = -100; r.xmax = r.ymax = 100;
    return r;
  }
  if(name == "uniform") {
    Any_metric_field_2 r;
    r.metric = [scale](const Point_2&) { return Tensor_2(scale * Tensor_2::Identity()); };
    r.xmin = r.ymin = 0; r.xmax = r.ymax = 1;
    return r;
  }
  throw Invalid_input_error("unknown metric name '" + name + "' (known: ex1, ex2a, ex2b, ex3, ex4, uniform)");
}

} // namespace paper
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_PAPER_METRIC_FIELDS_2_H
