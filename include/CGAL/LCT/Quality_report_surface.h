// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_QUALITY_REPORT_SURFACE_H
#define CGAL_LCT_QUALITY_REPORT_SURFACE_H

#include <CGAL/LCT/Quality_report_2.h>
#include <CGAL/LCT/internal/Surface_geometry.h>

#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTRef
  The quality report of a surface mesh (Fu et al.\ 2014, Table 3): \f$ \theta, \xi, \chi \f$ of each triangle
  in its own plane under the tangent metric \f$ B^T H_\tau B \f$ (\f$ H_\tau \f$ the mean of its vertex
  tensors), %\f$ \theta < 30^\circ \f$, \f$ r_6 \f$, and the Hausdorff distance \f$ D_H \f$ between the mesh and the
  reference relative to the reference's bounding-box diagonal (both one-sided distances, by
  sampling each triangle on a barycentric grid).
*/
struct Quality_report_surface : Quality_report_2
{
  bool has_hausdorff = false;
  double hausdorff = 0.;           // max of the two one-sided distances / diagonal
  double mesh_to_reference = 0.;   // one-sided, / diagonal
  double reference_to_mesh = 0.;   // one-sided, / diagonal
  Eigen::Vector3d hausdorff_location = Eigen::Vector3d::Zero(); // where the larger one-sided distance is reached

  std::string to_json() const
  {
    std::string s = Quality_report_2::to_json();
    const std::size_t k = s.rfind('}');
    std::ostringstream os;
    os.precision(6);
    if(has_hausdorff)
      os << ",\n  \"hausdorff\": " << hausdorff << ",\n  \"mesh_to_reference\": " << mesh_to_reference
         << ",\n  \"reference_to_mesh\": " << reference_to_mesh << "\n";
    else
      os << "\n";
    // drop the trailing "\n}" of the base, append
    std::string head = s.substr(0, k);
    while(!head.empty() && (head.back() == '\n' || head.back() == ' ')) head.pop_back();
    return head + os.str() + "}\n";
  }
};

namespace internal {

/// calls `sample(x)` at the points of the barycentric grid of `n` per edge of triangle t
template <typename Sample>
void for_each_triangle_sample(const std::vector<Vec<3>>& p, const std::array<int, 3>& t, int n, const Sample& sample)
{
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n - i; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      sample(Vec<3>((1. - u - v) * p[t[0]] + u * p[t[1]] + v * p[t[2]]));
    }
}

/// max over samples of the triangles (a, b, c) of the distance to `to`; grid of `n` per edge
inline double one_sided_distance(const std::vector<Vec<3>>& p, const std::vector<std::array<int, 3>>& f,
                                 const Reference_surface& to, int n = 4, Vec<3>* where = nullptr)
{
  double d2 = 0.;
  for(const auto& t : f)
    for_each_triangle_sample(p, t, n, [&](const Vec<3>& x) {
      const double e = to.squared_distance(x);
      if(e > d2) { d2 = e; if(where) *where = x; }
    });
  return std::sqrt(d2);
}

} // namespace internal

/*!
  \ingroup PkgLCTRef
  Where a surface mesh (`points`, `faces`) is far from `reference`: for each triangle, the larger
  of the two one-sided distances it carries, relative to the reference's bounding-box diagonal:
  the distance to the reference of the samples of the triangle (a barycentric grid of `n` per
  side), and the distance to the triangle of the samples of the reference (the same grid on its
  triangles) whose closest point on the mesh lies in it. The largest value is the report's \f$ D_H \f$
  (`compute_quality_report_surface()`, same samples). For `lct_remesh_surface --colour-by distance`.
  \throws Invalid_input_error on a vertex index out of range or `n < 1`.
*/
inline std::vector<double> triangle_distances_to_reference(const std::vector<Eigen::Vector3d>& points,
                                                           const std::vector<std::array<int, 3>>& faces,
                                                           const internal::Reference_surface& reference, int n = 4)
{
  if(n < 1) throw Invalid_input_error("triangle_distances_to_reference: n must be at least 1");
  for(std::size_t t = 0; t < faces.size(); ++t)
    for(int v : faces[t])
      if(v < 0 || v >= int(points.size()))
        throw Invalid_input_error("triangle_distances_to_reference: face " + std::to_string(t) + " has a vertex index out of range");
  std::vector<double> d2(faces.size(), 0.);
  for(std::size_t t = 0; t < faces.size(); ++t)
    internal::for_each_triangle_sample(points, faces[t], n, [&](const Eigen::Vector3d& x) {
      d2[t] = std::max(d2[t], reference.squared_distance(x));
    });
  // the other direction: the reference's samples located on the mesh (its own AABB tree, which
  // leaves the degenerate triangles out: input_face maps back)
  const internal::Reference_surface mesh(points, faces);
  for(const auto& f : reference.faces())
    internal::for_each_triangle_sample(reference.points(), f, n, [&](const Eigen::Vector3d& x) {
      const auto L = mesh.locate(x);
      if(L.face < 0) return;
      double& e = d2[std::size_t(mesh.input_face(L.face))];
      e = std::max(e, (L.point - x).squaredNorm());
    });
  const double diag = reference.bbox_diagonal();
  std::vector<double> out(faces.size());
  for(std::size_t t = 0; t < faces.size(); ++t) out[t] = std::sqrt(d2[t]) / diag;
  return out;
}

/*!
  \ingroup PkgLCTRef
  The report of the surface (`points`, `faces`) under `metric` (3x3 tensors evaluated at the
  vertices); with `reference`, the Hausdorff distance to it.
*/
template <typename MetricField>
Quality_report_surface compute_quality_report_surface(const std::vector<Eigen::Vector3d>& points,
                                                      const std::vector<std::array<int, 3>>& faces,
                                                      const MetricField& metric,
                                                      const internal::Reference_surface* reference = nullptr)
{
  using namespace internal;
  std::vector<Mat<3>> M(points.size());
  for(std::size_t i = 0; i < points.size(); ++i) {
    M[i] = metric(points[i]);
    if(!M[i].allFinite()) throw Invalid_input_error("metric field: non-finite tensor at vertex " + std::to_string(i));
  }
  Quality_report_surface r;
  static_cast<Quality_report_2&>(r) =
    triangle_mesh_report(points.size(), faces, M, [&](std::size_t t, Simplex_points<2>& P, Mat<2>& H) {
      const auto& f = faces[t];
      const Local_triangle L =
        surface_local_triangle(points[f[0]], points[f[1]], points[f[2]], (M[f[0]] + M[f[1]] + M[f[2]]) / 3.);
      P = L.P;
      H = L.H;
    });
  if(reference) {
    const Reference_surface out(points, faces);
    const double diag = reference->bbox_diagonal();
    Vec<3> w1 = Vec<3>::Zero(), w2 = Vec<3>::Zero();
    r.mesh_to_reference = one_sided_distance(points, faces, *reference, 4, &w1) / diag;
    r.reference_to_mesh = one_sided_distance(reference->points(), reference->faces(), out, 4, &w2) / diag;
    r.hausdorff_location = r.mesh_to_reference >= r.reference_to_mesh ? w1 : w2;
    r.hausdorff = std::max(r.mesh_to_reference, r.reference_to_mesh);
    r.has_hausdorff = true;
  }
  return r;
}

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_QUALITY_REPORT_SURFACE_H
