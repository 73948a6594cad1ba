// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_QUALITY_REPORT_2_H
#define CGAL_LCT_QUALITY_REPORT_2_H

#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/internal/Parallel.h>
#include <CGAL/LCT/Exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTRef
  Minimum, average and standard deviation of a per-element measure.
*/
struct Quality_statistics
{
  double min = 0, avg = 0, dev = 0, max = 0;
  static Quality_statistics of(const std::vector<double>& x)
  {
    Quality_statistics s;
    if(x.empty()) return s;
    s.min = *std::min_element(x.begin(), x.end());
    s.max = *std::max_element(x.begin(), x.end());
    double sum = 0;
    for(double v : x) sum += v;
    s.avg = sum / double(x.size());
    double var = 0;
    for(double v : x) var += (v - s.avg) * (v - s.avg);
    s.dev = std::sqrt(var / double(x.size()));
    return s;
  }
  /// `  "name": {"min": ..., "avg": ..., "dev": ..., "max": ...},` and a new line
  void write_json(std::ostream& os, const char* name) const
  {
    os << "  \"" << name << "\": {\"min\": " << min << ", \"avg\": " << avg << ", \"dev\": " << dev
       << ", \"max\": " << max << "},\n";
  }
};

/*!
  \ingroup PkgLCTRef
  The quality measures of Fu et al.\ 2014 (Section 4) for a triangle mesh under a metric. Each
  triangle is mapped to isotropic space by \f$ F \f$ with \f$ F^TF = H_\tau \f$, the mean of its vertex
  tensors: \f$ \theta \f$ is its smallest angle (degrees), \f$ \xi = 4\sqrt{3}\,a/(p\,h) \f$ (area, perimeter,
  longest edge), \f$ \chi = a / \bar a \f$ the area relative to the mean. \f$ r_6 \f$ is the share of interior
  vertices of valence 6. For a Hessian metric of a function \f$ u \f$, `odt_error` is
  \f$ \int |\hat u - u| \f$ and `odt_error_max` its maximum over the triangles.
*/
struct Quality_report_2
{
  std::size_t vertices = 0, triangles = 0;
  Quality_statistics xi, theta, chi;
  double percent_theta_below_30 = 0;
  double r6 = 0;
  double lct_energy = 0;
  bool has_odt_error = false;
  double odt_error = 0, odt_error_max = 0;
  double anisotropy_min = 0, anisotropy_max = 0; // sqrt(lambda_max / lambda_min) over the vertices
  std::vector<double> triangle_xi, triangle_theta, triangle_chi;
  /// index of the triangle with the smallest xi
  std::size_t worst_triangle = 0;

  std::string to_json() const
  {
    std::ostringstream os;
    os.precision(6);
    os << "{\n  \"vertices\": " << vertices << ",\n  \"triangles\": " << triangles << ",\n";
    xi.write_json(os, "xi");
    theta.write_json(os, "theta");
    chi.write_json(os, "chi");
    os << "  \"percent_theta_below_30\": " << percent_theta_below_30 << ",\n";
    os << "  \"r6\": " << r6 << ",\n";
    os << "  \"lct_energy\": " << lct_energy << ",\n";
    os << "  \"anisotropy\": [" << anisotropy_min << ", " << anisotropy_max << "],\n";
    if(has_odt_error) os << "  \"odt_error\": " << odt_error << ",\n  \"odt_error_max\": " << odt_error_max << ",\n";
    os << "  \"worst_triangle\": " << worst_triangle << "\n}\n";
    return os.str();
  }
};

namespace internal {

/// integral over triangle P of |uhat - u| by a 7-point degree-5 rule on a 4x4 subdivision
template <typename Function>
double odt_triangle_error(const Simplex_points<2>& P, const Function& u)
{
  const double u0 = u(P[0]), u1 = u(P[1]), u2 = u(P[2]);
  static const double a1 = 0.059715871789770, b1 = 0.470142064105115;
  static const double a2 = 0.797426985353087, b2 = 0.101286507323456;
  static const double w0 = 0.225, w1 = 0.132394152788506, w2 = 0.125939180544827;
  const double bq[7][3] = {{1. / 3, 1. / 3, 1. / 3}, {a1, b1, b1}, {b1, a1, b1}, {b1, b1, a1},
                           {a2, b2, b2}, {b2, a2, b2}, {b2, b2, a2}};
  const double wq[7] = {w0, w1, w1, w1, w2, w2, w2};
  const int n = 4;
  const double area = std::abs(signed_volume<2>(P));
  double sum = 0;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n - i; ++j)
      for(int up = 0; up < 2; ++up) {
        if(up && i + j >= n - 1) continue;
        // sub-triangle in barycentric grid coordinates (i, j)
        double c[3][2];
        if(!up) { c[0][0] = i; c[0][1] = j; c[1][0] = i + 1; c[1][1] = j; c[2][0] = i; c[2][1] = j + 1; }
        else { c[0][0] = i + 1; c[0][1] = j; c[1][0] = i + 1; c[1][1] = j + 1; c[2][0] = i; c[2][1] = j + 1; }
        for(int q = 0; q < 7; ++q) {
          const double s = (bq[q][0] * c[0][0] + bq[q][1] * c[1][0] + bq[q][2] * c[2][0]) / n;
          const double t = (bq[q][0] * c[0][1] + bq[q][1] * c[1][1] + bq[q][2] * c[2][1]) / n;
          const Vec<2> x = P[0] + s * (P[1] - P[0]) + t * (P[2] - P[0]);
          const double uh = (1 - s - t) * u0 + s * u1 + t * u2;
          sum += wq[q] * std::abs(uh - u(x));
        }
      }
  return sum * area / double(n * n);
}

} // namespace internal

namespace internal {

/// The statistics of a triangle mesh from each triangle's 2D coordinates in its own plane (or in
/// the plane) and its 2x2 simplex metric: `local(t, P, H)` fills them for triangle t.
/// `vertex_tensors` give the anisotropy range.
template <typename Local, typename Tensor>
Quality_report_2 triangle_mesh_report(std::size_t nv, const std::vector<std::array<int, 3>>& tris,
                                      const std::vector<Tensor>& vertex_tensors, const Local& local,
                                      const std::function<double(const Simplex_points<2>&)>& odt_error = {},
                                      int number_of_threads = 1)
{
  // the per-vertex and per-triangle figures on the threads (`local` and `odt_error` are then
  // called concurrently), the sums and extremes in index order: the same report on any thread count
  const Thread_pool pool(number_of_threads);
  Quality_report_2 r;
  r.vertices = nv;
  r.triangles = tris.size();
  r.anisotropy_min = 1e300; r.anisotropy_max = 0;
  std::vector<double> an(vertex_tensors.size());
  pool.for_each_range(vertex_tensors.size(), 4096, [&](std::size_t lo, std::size_t hi, int) {
    for(std::size_t i = lo; i < hi; ++i) {
      Eigen::SelfAdjointEigenSolver<Tensor> es(vertex_tensors[i]);
      const auto ev = es.eigenvalues();
      // the two largest eigenvalues (a surface tensor is 0 along the normal)
      const int d = int(ev.size());
      an[i] = std::sqrt(ev[d - 1] / ev[d - 2]);
    }
  });
  for(double a : an) {
    r.anisotropy_min = std::min(r.anisotropy_min, a);
    r.anisotropy_max = std::max(r.anisotropy_max, a);
  }
  std::vector<double> area(tris.size()), energy(tris.size()), odt(odt_error ? tris.size() : 0);
  r.triangle_xi.resize(tris.size());
  r.triangle_theta.resize(tris.size());
  r.triangle_chi.resize(tris.size());
  pool.for_each_range(tris.size(), 4096, [&](std::size_t lo, std::size_t hi, int) {
    for(std::size_t t = lo; t < hi; ++t) {
      Simplex_points<2> P;
      Mat<2> H;
      local(t, P, H);
      double th;
      r.triangle_xi[t] = triangle_quality(P, H, &th);
      r.triangle_theta[t] = th;
      area[t] = signed_volume<2>(P) * std::sqrt(std::max(0., H.determinant()));
      energy[t] = simplex_energy<2>(P, H);
      if(odt_error) odt[t] = odt_error(P);
    }
  });
  double sum_area = 0;
  std::size_t below30 = 0;
  for(std::size_t t = 0; t < tris.size(); ++t) {
    if(r.triangle_theta[t] < 30.) ++below30;
    sum_area += area[t];
    r.lct_energy += energy[t];
    if(odt_error) {
      r.odt_error += odt[t];
      r.odt_error_max = std::max(r.odt_error_max, odt[t]);
    }
  }
  r.has_odt_error = bool(odt_error);
  const double mean_area = tris.empty() ? 1. : sum_area / double(tris.size());
  for(std::size_t t = 0; t < tris.size(); ++t) r.triangle_chi[t] = area[t] / mean_area;
  r.xi = Quality_statistics::of(r.triangle_xi);
  r.theta = Quality_statistics::of(r.triangle_theta);
  r.chi = Quality_statistics::of(r.triangle_chi);
  r.percent_theta_below_30 = tris.empty() ? 0. : 100. * double(below30) / double(tris.size());
  if(!tris.empty())
    r.worst_triangle = std::size_t(std::min_element(r.triangle_xi.begin(), r.triangle_xi.end()) - r.triangle_xi.begin());
  // valence of interior vertices: boundary vertices are those on an edge used once (the edges as
  // sorted keys: a million triangles in a fraction of a second, issue 15 item 5)
  std::vector<unsigned long long> edges;
  edges.reserve(3 * tris.size());
  for(const auto& t : tris)
    for(int i = 0; i < 3; ++i) {
      const unsigned long long a = unsigned(t[i]), b = unsigned(t[(i + 1) % 3]);
      edges.push_back(std::min(a, b) << 32 | std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  std::vector<int> valence(nv, 0);
  std::vector<char> on_boundary(nv, 0);
  for(std::size_t k = 0; k < edges.size();) {
    std::size_t e = k + 1;
    while(e < edges.size() && edges[e] == edges[k]) ++e;
    const std::size_t a = std::size_t(edges[k] >> 32), b = std::size_t(edges[k] & 0xffffffffULL);
    if(a < nv && b < nv) {
      valence[a]++;
      valence[b]++;
      if(e - k == 1) on_boundary[a] = on_boundary[b] = 1;
    }
    k = e;
  }
  std::size_t interior = 0, six = 0;
  for(std::size_t i = 0; i < nv; ++i)
    if(!on_boundary[i] && valence[i] > 0) {
      ++interior;
      if(valence[i] == 6) ++six;
    }
  r.r6 = interior ? double(six) / double(interior) : 0.;
  return r;
}

} // namespace internal

/*!
  \ingroup PkgLCTRef
  Computes the quality report of a triangle mesh (counter-clockwise triangles, 0-based indices)
  under `metric`. If `function` is given (a Hessian metric's \f$ u \f$), the ODT error is reported too.
  Vertex tensors are evaluated with `metric`; a non-SPD tensor throws `Invalid_input_error`.
  With `number_of_threads` other than 1 (0: every hardware thread) the report is computed on
  threads, and `metric` and `function` are called concurrently; the report is the same.
*/
template <typename MetricField>
Quality_report_2 compute_quality_report_2(const std::vector<Eigen::Vector2d>& pts,
                                          const std::vector<std::array<int, 3>>& tris,
                                          const MetricField& metric,
                                          const std::function<double(const Eigen::Vector2d&)>& function = {},
                                          int number_of_threads = 1)
{
  using namespace internal;
  std::vector<Mat<2>> M(pts.size());
  const Thread_pool pool(number_of_threads);
  pool.for_each_range(pts.size(), 4096, [&](std::size_t lo, std::size_t hi, int) {
    for(std::size_t i = lo; i < hi; ++i) M[i] = metric(pts[i]);
  });
  for(std::size_t i = 0; i < pts.size(); ++i) check_spd<2>(M[i], pts[i], "metric field"); // the first one, in order
  std::function<double(const Simplex_points<2>&)> odt;
  if(function) odt = [&function](const Simplex_points<2>& P) { return odt_triangle_error(P, function); };
  return triangle_mesh_report(pts.size(), tris, M, [&](std::size_t t, Simplex_points<2>& P, Mat<2>& H) {
    P = {{pts[tris[t][0]], pts[tris[t][1]], pts[tris[t][2]]}};
    H = (M[tris[t][0]] + M[tris[t][1]] + M[tris[t][2]]) / 3.;
  }, odt, number_of_threads);
}

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_QUALITY_REPORT_2_H
