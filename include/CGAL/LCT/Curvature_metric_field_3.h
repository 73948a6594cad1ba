// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_CURVATURE_METRIC_FIELD_3_H
#define CGAL_LCT_CURVATURE_METRIC_FIELD_3_H

#include <CGAL/LCT/internal/curvature_tensors.h>
#include <CGAL/LCT/internal/Surface_geometry.h>
#include <CGAL/LCT/Exceptions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <memory>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTRef
  The curvature metric of a reference surface (Fu et al.\ 2014, Section 4): at each reference vertex
  \f$ M = Q\,\mathrm{diag}(\hat\kappa_1, \hat\kappa_2, 0)\,Q^T \f$ with \f$ Q = [U_1, U_2, N] \f$ the principal
  frame and \f$ \hat\kappa_i = \max(|\kappa_i|, \kappa_{\min}) \f$ (\f$ \kappa_{\min} = 10^{-4} \f$), the curvature
  tensors estimated per face (Rusinkiewicz 2004) and smoothed by one-ring averaging in a common
  frame; at any point of space the tensors are interpolated barycentrically at the closest point of
  the reference (CGAL AABB tree). A model of `MetricField` for surfaces (3x3 tensors, positive
  definite on the tangent planes). Copies share the reference.
*/
class Curvature_metric_field_3
{
public:
  static constexpr int dimension = 3;
  typedef Eigen::Vector3d Point;
  typedef Eigen::Matrix3d Tensor;

  /// from arrays (0-based triangles)
  Curvature_metric_field_3(const std::vector<Point>& points, const std::vector<std::array<int, 3>>& faces,
                           int smoothing_iterations = 2, double curvature_floor = 1e-4)
  {
    init(points, faces, smoothing_iterations, curvature_floor);
  }

  /// from a triangulated `FaceGraph` (its vertex point map)
  template <typename FaceGraph>
  explicit Curvature_metric_field_3(const FaceGraph& g, int smoothing_iterations = 2, double curvature_floor = 1e-4)
  {
    std::vector<Point> p;
    std::vector<std::array<int, 3>> f;
    to_arrays(g, p, f);
    init(p, f, smoothing_iterations, curvature_floor);
  }

  Tensor operator()(const Point& x) const { return m_ref->tensor(x); }
  /// the reference surface with its vertex tensors (closest-point queries, interpolation)
  const internal::Reference_surface& reference() const { return *m_ref; }
  const std::vector<internal::Curvature_at_vertex>& curvatures() const { return m_curv; }

  template <typename FaceGraph>
  static void to_arrays(const FaceGraph& g, std::vector<Point>& p, std::vector<std::array<int, 3>>& f)
  {
    typedef typename boost::graph_traits<FaceGraph>::vertex_descriptor vd;
    const auto vpm = get(CGAL::vertex_point, g);
    std::unordered_map<vd, int> id;
    for(vd v : vertices(g)) {
      id[v] = int(p.size());
      const auto& q = get(vpm, v);
      p.emplace_back(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    }
    for(auto fd : faces(g)) {
      std::array<int, 3> t;
      int k = 0;
      for(auto h : CGAL::halfedges_around_face(halfedge(fd, g), g)) {
        if(k >= 3) throw Invalid_input_error("the surface is not a triangle mesh: a face has more than three sides");
        t[k++] = id[target(h, g)];
      }
      if(k != 3) throw Invalid_input_error("the surface is not a triangle mesh: a face has fewer than three sides");
      f.push_back(t);
    }
  }

private:
  void init(const std::vector<Point>& p, const std::vector<std::array<int, 3>>& f, int smoothing, double floor)
  {
    if(!(floor > 0) || !std::isfinite(floor)) throw Invalid_input_error("curvature floor must be positive");
    m_curv = internal::estimate_curvature_tensors(p, f, smoothing);
    std::vector<Tensor> T(p.size());
    for(std::size_t i = 0; i < p.size(); ++i) {
      T[i] = internal::curvature_metric(m_curv[i], floor);
      if(!T[i].allFinite()) throw Invalid_input_error("curvature estimation failed at vertex " + std::to_string(i));
    }
    m_ref = std::make_shared<internal::Reference_surface>(p, f, std::move(T));
  }
  std::shared_ptr<internal::Reference_surface> m_ref;
  std::vector<internal::Curvature_at_vertex> m_curv;
};

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_CURVATURE_METRIC_FIELD_3_H
