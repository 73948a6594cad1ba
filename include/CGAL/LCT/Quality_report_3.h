// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_QUALITY_REPORT_3_H
#define CGAL_LCT_QUALITY_REPORT_3_H

#include <CGAL/LCT/Quality_report_2.h>
#include <CGAL/LCT/internal/core.h>
#include <CGAL/LCT/internal/metric_tensors.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {

/*!
  \ingroup PkgLCTRef
  The tetrahedron quality measures of Fu et al.\ 2014 (Section 4) in metric space: each tetrahedron
  is mapped by \f$ F \f$ with \f$ F^TF = H_\tau \f$ (the mean of its four vertex tensors). Per
  tetrahedron: the smallest of its six dihedral angles \f$ \theta \f$ (degrees; optimum
  \f$ \cos^{-1}(1/3) \approx 70.53^\circ \f$) and the radius-edge ratio \f$ \rho \f$ = circumradius /
  shortest edge (optimum \f$ \sqrt{6}/4 \approx 0.612 \f$). A sliver is a tetrahedron whose smallest
  dihedral angle is at most `sliver_bound` (the paper: 15 degrees). `dihedral_histogram` counts all
  dihedral angles in bins of `histogram_bin` degrees over [0, 180].
*/
struct Quality_report_3
{
  std::size_t vertices = 0, tetrahedra = 0;
  Quality_statistics theta, rho;
  Quality_statistics edge_length; ///< metric edge lengths (Section 2's approximation)
  std::size_t slivers = 0, inverted = 0;
  double sliver_bound = 15.;
  double lct_energy = 0.;
  double histogram_bin = 5.;
  std::vector<std::size_t> dihedral_histogram;
  std::vector<double> tet_theta, tet_rho;
  std::size_t worst_tetrahedron = 0; ///< index of the tetrahedron with the smallest dihedral angle

  std::string to_json() const
  {
    std::ostringstream os;
    os.precision(6);
    os << "{\n  \"vertices\": " << vertices << ",\n  \"tetrahedra\": " << tetrahedra << ",\n";
    theta.write_json(os, "dihedral_min");
    rho.write_json(os, "radius_edge");
    edge_length.write_json(os, "edge_length");
    os << "  \"sliver_bound_deg\": " << sliver_bound << ",\n  \"slivers\": " << slivers << ",\n";
    os << "  \"inverted\": " << inverted << ",\n  \"lct_energy\": " << lct_energy << ",\n";
    os << "  \"dihedral_histogram_bin_deg\": " << histogram_bin << ",\n  \"dihedral_histogram\": [";
    for(std::size_t i = 0; i < dihedral_histogram.size(); ++i) os << (i ? ", " : "") << dihedral_histogram[i];
    os << "],\n  \"worst_tetrahedron\": " << worst_tetrahedron << "\n}\n";
    return os.str();
  }
};

namespace internal {

/// the outward unit normals `n[k]` of the faces opposite each vertex k of a tetrahedron; returns
/// six times its signed volume
inline double tetrahedron_face_normals(const Simplex_points<3>& p, Vec<3> n[4])
{
  const double vol6 = (p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0]));
  for(int k = 0; k < 4; ++k) {
    const Vec<3>& a = p[(k + 1) % 4];
    const Vec<3>& b = p[(k + 2) % 4];
    const Vec<3>& c = p[(k + 3) % 4];
    Vec<3> nk = (b - a).cross(c - a);
    // orient away from the opposite vertex p[k]
    if(nk.dot(p[k] - a) > 0) nk = -nk;
    const double l = nk.norm();
    n[k] = l > 0 ? Vec<3>(nk / l) : Vec<3>::Zero();
  }
  return vol6;
}

/// the smallest dihedral angle (degrees) of a tetrahedron (Euclidean): the same value as the
/// smallest of tetrahedron_angles(), with one acos (the angle decreases with the cosine of the
/// normals) and no circumcentre
inline double tetrahedron_min_dihedral(const Simplex_points<3>& p)
{
  Vec<3> n[4];
  if(tetrahedron_face_normals(p, n) == 0.) return 0.;
  double cmin = 1.;
  for(int k = 0; k < 4; ++k)
    for(int l = k + 1; l < 4; ++l) cmin = std::min(cmin, std::max(-1., std::min(1., n[k].dot(n[l]))));
  return 180. - std::acos(cmin) * 180. / M_PI;
}

/// the radius-edge ratio of a tetrahedron (Euclidean): circumradius over shortest edge; infinite
/// when it is flat or has a zero-length edge
inline double tetrahedron_radius_edge(const Simplex_points<3>& p)
{
  const auto& E = internal::tetrahedron_edges;
  double lmin = std::numeric_limits<double>::max();
  for(int e = 0; e < 6; ++e) lmin = std::min(lmin, (p[E[e][0]] - p[E[e][1]]).norm());
  // circumcentre: solve 2 (p_i - p_0) . x = |p_i|^2 - |p_0|^2
  Mat<3> A;
  Vec<3> rhs;
  for(int i = 0; i < 3; ++i) {
    A.row(i) = 2. * (p[i + 1] - p[0]).transpose();
    rhs[i] = p[i + 1].squaredNorm() - p[0].squaredNorm();
  }
  const double det = A.determinant();
  if(det == 0. || lmin == 0.) return std::numeric_limits<double>::infinity();
  const Vec<3> c = A.partialPivLu().solve(rhs);
  return (c - p[0]).norm() / lmin;
}

/// the six dihedral angles (degrees) and the radius-edge ratio of a tetrahedron (Euclidean)
inline void tetrahedron_angles(const Simplex_points<3>& p, std::array<double, 6>& dihedral, double& rho)
{
  Vec<3> n[4];
  const double vol6 = tetrahedron_face_normals(p, n);
  // edge (i, j) lies on the faces opposite the two other vertices k, l
  const auto& E = internal::tetrahedron_edges;
  for(int e = 0; e < 6; ++e) {
    int kl[2], m = 0;
    for(int v = 0; v < 4; ++v)
      if(v != E[e][0] && v != E[e][1]) kl[m++] = v;
    const double c = std::max(-1., std::min(1., n[kl[0]].dot(n[kl[1]])));
    dihedral[e] = vol6 == 0. ? 0. : 180. - std::acos(c) * 180. / M_PI;
  }
  rho = tetrahedron_radius_edge(p);
}

} // namespace internal

/*!
  \ingroup PkgLCTRef
  Computes the quality report of a tetrahedral mesh (0-based indices) under `metric` (a model of
  `MetricField` with dimension 3). Tetrahedra of negative orientation are reported in `inverted`
  (and measured as they are); a non-SPD tensor throws `Invalid_input_error`.
*/
template <typename MetricField>
Quality_report_3 compute_quality_report_3(const std::vector<Eigen::Vector3d>& pts,
                                          const std::vector<std::array<int, 4>>& tets,
                                          const MetricField& metric, double sliver_bound = 15.,
                                          double histogram_bin = 5.)
{
  using namespace internal;
  Quality_report_3 r;
  r.vertices = pts.size();
  r.tetrahedra = tets.size();
  r.sliver_bound = sliver_bound;
  r.histogram_bin = histogram_bin;
  r.dihedral_histogram.assign(std::size_t(std::ceil(180. / histogram_bin)), 0);
  std::vector<Mat<3>> M(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i) {
    M[i] = metric(pts[i]);
    check_spd<3>(M[i], pts[i], "metric field");
  }
  r.tet_theta.resize(tets.size());
  r.tet_rho.resize(tets.size());
  for(std::size_t t = 0; t < tets.size(); ++t) {
    for(int k = 0; k < 4; ++k)
      if(tets[t][k] < 0 || tets[t][k] >= int(pts.size()))
        throw Invalid_input_error("tetrahedron " + std::to_string(t + 1) + " has a vertex index out of range");
    const Mat<3> H = (M[tets[t][0]] + M[tets[t][1]] + M[tets[t][2]] + M[tets[t][3]]) / 4.;
    Simplex_points<3> P = {{pts[tets[t][0]], pts[tets[t][1]], pts[tets[t][2]], pts[tets[t][3]]}};
    if(signed_volume<3>(P) < 0) ++r.inverted;
    r.lct_energy += simplex_energy<3>(P, H);
    // map to isotropic space: x -> L^T x with H = L L^T
    const Mat<3> Lt = Eigen::LLT<Mat<3>>(H).matrixU();
    for(auto& x : P) x = Lt * x;
    std::array<double, 6> dih;
    double rho;
    tetrahedron_angles(P, dih, rho);
    double mn = 180.;
    for(double d : dih) {
      mn = std::min(mn, d);
      const std::size_t bin = std::min(r.dihedral_histogram.size() - 1, std::size_t(std::max(0., d) / histogram_bin));
      r.dihedral_histogram[bin]++;
    }
    r.tet_theta[t] = mn;
    r.tet_rho[t] = rho;
    if(mn <= sliver_bound) ++r.slivers;
  }
  {
    std::vector<std::pair<int, int>> edges;
    for(const auto& t : tets)
      for(int i = 0; i < 4; ++i)
        for(int j = i + 1; j < 4; ++j) edges.push_back({std::min(t[i], t[j]), std::max(t[i], t[j])});
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<double> len;
    len.reserve(edges.size());
    for(const auto& e : edges) len.push_back(metric_length<3>(pts[e.first], pts[e.second], M[e.first], M[e.second]));
    r.edge_length = Quality_statistics::of(len);
  }
  r.theta = Quality_statistics::of(r.tet_theta);
  r.rho = Quality_statistics::of(r.tet_rho);
  if(!tets.empty())
    r.worst_tetrahedron = std::size_t(std::min_element(r.tet_theta.begin(), r.tet_theta.end()) - r.tet_theta.begin());
  return r;
}

} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_QUALITY_REPORT_3_H
