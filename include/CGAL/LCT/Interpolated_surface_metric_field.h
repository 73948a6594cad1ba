// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERPOLATED_SURFACE_METRIC_FIELD_H
#define CGAL_LCT_INTERPOLATED_SURFACE_METRIC_FIELD_H

#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/internal/Surface_geometry.h>

#include <Eigen/Dense>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTClasses
  A metric field on a triangle surface given by 3x3 tensors at its vertices, for instance those
  of `surface_hessian_metrics()` (zero along the normals, positive on the tangent planes), or a
  surface metric read from a `.sol` file. At any point of space the tensor is interpolated
  barycentrically at the closest point of the surface (CGAL AABB tree), as
  `Curvature_metric_field_3` does with its curvature tensors. A model of `MetricField` for
  surfaces; `reference()` is the surface `anisotropic_remeshing()` then projects onto (when no
  `reference_mesh` is given). Copies share the surface.
*/
class Interpolated_surface_metric_field
{
public:
  static constexpr int dimension = 3;
  typedef Eigen::Vector3d Point;
  typedef Eigen::Matrix3d Tensor;

  /// \throws Invalid_input_error if the counts differ, a tensor is not finite or not symmetric,
  /// an index is out of range, or every face is degenerate
  Interpolated_surface_metric_field(const std::vector<Point>& points, const std::vector<std::array<int, 3>>& faces,
                                    std::vector<Tensor> tensors)
  {
    if(tensors.size() != points.size())
      throw Invalid_input_error("Interpolated_surface_metric_field: " + std::to_string(tensors.size()) + " tensors for " +
                                std::to_string(points.size()) + " vertices");
    for(std::size_t v = 0; v < tensors.size(); ++v) {
      const Tensor& M = tensors[v];
      if(!M.allFinite() || (M - M.transpose()).norm() > 1e-9 * M.norm())
        throw Invalid_input_error("Interpolated_surface_metric_field: the tensor of vertex " + std::to_string(v) +
                                  (M.allFinite() ? " is not symmetric" : " is not finite"));
    }
    m_ref = std::make_shared<internal::Reference_surface>(points, faces, std::move(tensors));
  }

  Tensor operator()(const Point& x) const { return m_ref->tensor(x); }
  /// the surface with its vertex tensors (closest-point queries, interpolation)
  const internal::Reference_surface& reference() const { return *m_ref; }
  /// a P1 field given at the vertices, interpolated at the closest point of `x` on the surface
  double interpolate(const std::vector<double>& values, const Point& x) const
  {
    if(values.size() != m_ref->points().size())
      throw Invalid_input_error("Interpolated_surface_metric_field::interpolate: " + std::to_string(values.size()) +
                                " values for " + std::to_string(m_ref->points().size()) + " vertices");
    const auto l = m_ref->locate(x);
    const auto& f = m_ref->faces()[std::size_t(l.face)];
    return l.barycentric[0] * values[f[0]] + l.barycentric[1] * values[f[1]] + l.barycentric[2] * values[f[2]];
  }

private:
  std::shared_ptr<internal::Reference_surface> m_ref;
};

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERPOLATED_SURFACE_METRIC_FIELD_H
