// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_MESH_DOMAIN_PROJECTION_3_H
#define CGAL_LCT_INTERNAL_MESH_DOMAIN_PROJECTION_3_H

// Projection onto the surface and the curves of a Mesh_3 domain (MeshDomain_3,
// MeshDomainWithFeatures_3), set as the projectors of a Volume_boundary_3 so that boundary
// vertices land on the domain itself rather than on the complex's piecewise-linear facets:
// - a polyhedral domain (Polyhedral_mesh_domain_3 and _with_features_3: `aabb_tree()` and
//   `make_surface_index()`): the closest point of its input faces on the vertex's surface patch
//   (its own AABB tree); another domain with `project_on_surface()`: that point;
// - any other domain (Labeled_mesh_domain_3, implicit functions): the crossing of the labeling
//   on a segment through the point along the facet normal, located with
//   `construct_intersection_object()` (the oracle of make_mesh_3) and polished by bisection on
//   `is_in_domain_object()` to 1e-11 of the bounding-box diagonal (the oracle alone stops at
//   the domain's `relative_error_bound`); when no crossing is found after growing the segment
//   twice, the piecewise-linear projection (counted in `fallbacks`);
// - curves of a domain with features: the point of the domain's curve at the signed geodesic
//   distance of the point from a vertex of the complex on that curve
//   (`signed_geodesic_distance()`, `construct_point_on_curve()`), clamped between the curve's
//   end corners.

#include <CGAL/LCT/internal/Volume_boundary_3.h>

#include <boost/optional.hpp>
#include <boost/variant/get.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <type_traits>
#include <utility>
#include <iterator>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

template <typename D, typename = void> struct has_project_on_surface : std::false_type {};
template <typename D>
struct has_project_on_surface<D, std::void_t<decltype(std::declval<const D&>().project_on_surface(std::declval<typename D::Point_3>()))>>
  : std::true_type {};
template <typename D, typename = void> struct has_intersection_oracle : std::false_type {};
template <typename D>
struct has_intersection_oracle<D, std::void_t<decltype(std::declval<const D&>().construct_intersection_object()(std::declval<typename D::Segment_3>())),
                                              decltype(std::declval<const D&>().is_in_domain_object()(std::declval<typename D::Point_3>()))>>
  : std::true_type {};
template <typename D, typename CI, typename = void> struct has_domain_curves : std::false_type {};
template <typename D, typename CI>
struct has_domain_curves<D, CI, std::void_t<std::enable_if_t<std::is_convertible<CI, typename D::Curve_index>::value>,decltype(std::declval<const D&>().construct_point_on_curve(
                                          std::declval<typename D::Point_3>(), std::declval<typename D::Curve_index>(), 1.)),
                                        decltype(std::declval<const D&>().signed_geodesic_distance(
                                          std::declval<typename D::Point_3>(), std::declval<typename D::Point_3>(),
                                          std::declval<typename D::Curve_index>())),
                                        decltype(std::declval<const D&>().is_loop(std::declval<typename D::Curve_index>()))>>
  : std::true_type {};

template <typename D, typename PI, typename = void> struct has_polyhedral_tree : std::false_type {};
template <typename D, typename PI>
struct has_polyhedral_tree<D, PI, std::void_t<std::enable_if_t<std::is_same<PI, typename D::Surface_patch_index>::value>,
                                              decltype(std::declval<const D&>().make_surface_index(
                                                std::declval<const D&>().aabb_tree().closest_point_and_primitive(
                                                  std::declval<typename D::Point_3>()).second))>>
  : std::true_type {};

inline double mean_edge_length(const Volume_boundary_3& b)
{
  double h = 0.;
  std::size_t n = 0;
  for(const auto& f : b.faces)
    for(int k = 0; k < 3; ++k) { h += (b.points[f[k]] - b.points[f[(k + 1) % 3]]).norm(); ++n; }
  return n ? h / double(n) : 1e-2 * b.diagonal();
}

template <typename P> Vec<3> to_vec3(const P& p) { return Vec<3>(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())); }

/// the crossing of the labeling of `domain` between `a` (label la) and `b` (another label),
/// first from `a`, to `tol`
template <typename D>
Vec<3> domain_crossing(const D& domain, const Vec<3>& a, const Vec<3>& b, double tol)
{
  typedef typename D::Point_3 Point_3;
  const auto in = domain.is_in_domain_object();
  auto label = [&](const Vec<3>& x) { return in(Point_3(x[0], x[1], x[2])); };
  const auto I = domain.construct_intersection_object()(typename D::Segment_3(Point_3(a[0], a[1], a[2]), Point_3(b[0], b[1], b[2])));
  Vec<3> lo = a, hi = b;
  const auto la = label(a);
  if(std::get<2>(I) != 0) {
    // the oracle's point is within its error bound of the crossing: bracket it, then bisect
    const Vec<3> x = to_vec3(std::get<0>(I)), u = (b - a).normalized();
    const double len = (b - a).norm();
    for(double d = tol; d < len; d *= 4.) {
      const Vec<3> l = x - d * u, h = x + d * u;
      if(u.dot(l - a) < 0 || u.dot(h - a) > len) break;
      const auto ll = label(l), lh = label(h);
      if(ll == la && !(lh == la)) { lo = l; hi = h; break; }
    }
  }
  while((hi - lo).norm() > tol) {
    const Vec<3> mid = 0.5 * (lo + hi);
    if(label(mid) == la) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/// the surface projector onto a polyhedral domain: the closest point of the input polyhedra on
/// the patch of r: the domain's closest point when its face is on that patch, else the nearest
/// crossing of the patch's input faces with the normal line (near a sharp edge the closest point
/// may lie on the neighbouring patch)
template <typename D, typename PatchIndex>
void set_polyhedral_surface_projection(Volume_boundary_3& b, const D& domain, const std::map<int, PatchIndex>& patch_of,
                                       std::shared_ptr<std::size_t> fallbacks)
{
  typedef typename D::Point_3 Point_3;
  const auto patches = b.patches;
  const D* d = &domain;
  const double h0 = mean_edge_length(b);
  b.surface_projector = [d, patches, patch_of, h0, fallbacks](int r, const Vec<3>& p) {
    const Vec<3> y = patches[r]->project(p);
    const auto& tree = d->aabb_tree();
    const Point_3 Y(y[0], y[1], y[2]);
    const auto cp = tree.closest_point_and_primitive(Y);
    const auto it = patch_of.find(r);
    if(it == patch_of.end() || d->make_surface_index(cp.second) == it->second) return to_vec3(cp.first);
    const Vec<3> n = patches[r]->normal(p);
    const double h = std::max(3. * (to_vec3(cp.first) - y).norm(), 0.5 * h0);
    typedef typename D::Segment_3 Segment_3;
    const Segment_3 s(Point_3(y[0] - h * n[0], y[1] - h * n[1], y[2] - h * n[2]), Point_3(y[0] + h * n[0], y[1] + h * n[1], y[2] + h * n[2]));
    typedef typename std::decay_t<decltype(tree)>::template Intersection_and_primitive_id<Segment_3>::Type Hit;
    std::vector<Hit> hits;
    tree.all_intersections(s, std::back_inserter(hits));
    bool found = false;
    Vec<3> best = y;
    for(const auto& hit : hits) {
      const Point_3* x = boost::get<Point_3>(&hit.first);
      if(!x || !(d->make_surface_index(hit.second) == it->second)) continue;
      const Vec<3> X = to_vec3(*x);
      if(!found || (X - y).squaredNorm() < (best - y).squaredNorm()) best = X;
      found = true;
    }
    if(!found && fallbacks) ++*fallbacks;
    return best;
  };
}

/// the surface projector of a labeled or implicit domain: where the labeling changes on the
/// normal line through the candidate (bisection with the domain's own labeling function)
template <typename D>
void set_oracle_surface_projection(Volume_boundary_3& b, const D& domain, std::shared_ptr<std::size_t> fallbacks)
{
  typedef typename D::Point_3 Point_3;
  const auto patches = b.patches;
  const double h0 = mean_edge_length(b), diag = b.diagonal();
  const D* d = &domain;
  b.surface_projector = [d, patches, diag, h0, fallbacks](int r, const Vec<3>& p) {
    const Vec<3> y = patches[r]->project(p);
    const Vec<3> nrm = patches[r]->normal(p);
    const auto in = d->is_in_domain_object();
    const auto lp = in(Point_3(p[0], p[1], p[2]));
    const double tol = 1e-11 * diag;
    double h = std::max(3. * (y - p).norm(), 0.5 * h0);
    for(int attempt = 0; attempt < 3; ++attempt, h *= 2.) {
      bool found = false;
      Vec<3> best = p;
      for(double s : {1., -1.}) {
        const Vec<3> e = p + s * h * nrm;
        if(in(Point_3(e[0], e[1], e[2])) == lp) continue;
        const Vec<3> x = domain_crossing(*d, p, e, tol);
        if(!found || (x - p).squaredNorm() < (best - p).squaredNorm()) best = x;
        found = true;
      }
      if(found) return best;
    }
    if(fallbacks) ++*fallbacks;
    return y;
  };
}

/// the curve projector of a domain with features: along the domain's curve from the complex's
/// curve vertex nearest to p, by the signed geodesic distance (clamped to the curve's ends)
template <typename D, typename CurveIndex>
void set_domain_curve_projection(Volume_boundary_3& b, const D& domain, const std::map<int, CurveIndex>& curve_of)
{
  typedef typename D::Point_3 Point_3;
  typedef typename D::Curve_index Curve_index;
  std::map<int, Curve_index> ci;
  for(const auto& kv : curve_of) ci[kv.first] = Curve_index(kv.second);
  if(ci.empty()) return;
  const auto curves = b.curves;
  const D* d = &domain;
  b.curve_projector = [d, curves, ci](int r, const Vec<3>& p) {
    const auto& C = curves[r];
    const auto it = ci.find(r);
    if(it == ci.end() || C.pts.size() < 2) return C.project(p);
    // start: the vertex of the complex's curve nearest to p (on the domain's curve)
    std::size_t q = 0;
    for(std::size_t i = 1; i < C.pts.size(); ++i)
      if((C.pts[i] - p).squaredNorm() < (C.pts[q] - p).squaredNorm()) q = i;
    auto P = [](const Vec<3>& x) { return Point_3(x[0], x[1], x[2]); };
    const Point_3 Q = P(C.pts[q]);
    double t = CGAL::to_double(d->signed_geodesic_distance(Q, P(C.project(p)), it->second));
    if(!d->is_loop(it->second)) {
      const double ta = CGAL::to_double(d->signed_geodesic_distance(Q, P(C.pts.front()), it->second));
      const double tb = CGAL::to_double(d->signed_geodesic_distance(Q, P(C.pts.back()), it->second));
      t = std::max(std::min(ta, tb), std::min(std::max(ta, tb), t));
    }
    return to_vec3(d->construct_point_on_curve(Q, it->second, t));
  };
}

/// Sets the projectors of `b` onto the surface (and, with features, the curves) of `domain`.
/// `patch_of` and `curve_of` map the patches and curves of `b` to the domain's surface patch and
/// curve indices (when known). `fallbacks` counts the projections that fell back to the
/// piecewise-linear surface.
template <typename D, typename PatchIndex, typename CurveIndex>
void set_domain_projection(Volume_boundary_3& b, const D& domain, const std::map<int, PatchIndex>& patch_of,
                           const std::map<int, CurveIndex>& curve_of, std::shared_ptr<std::size_t> fallbacks)
{
  if constexpr(has_polyhedral_tree<D, PatchIndex>::value) {
    set_polyhedral_surface_projection(b, domain, patch_of, fallbacks);
  } else if constexpr(has_project_on_surface<D>::value) {
    typedef typename D::Point_3 Point_3;
    const auto patches = b.patches;
    const D* d = &domain;
    b.surface_projector = [d, patches](int r, const Vec<3>& p) {
      const Vec<3> y = patches[r]->project(p);
      return to_vec3(d->project_on_surface(Point_3(y[0], y[1], y[2])));
    };
  } else if constexpr(has_intersection_oracle<D>::value) {
    set_oracle_surface_projection(b, domain, fallbacks);
  }
  if constexpr(has_domain_curves<D, CurveIndex>::value) set_domain_curve_projection(b, domain, curve_of);
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_MESH_DOMAIN_PROJECTION_3_H
