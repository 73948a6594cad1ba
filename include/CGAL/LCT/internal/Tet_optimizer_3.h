// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_H
#define CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_H

// The volume drivers (Sections 3.3-3.4 on tetrahedra): relaxation sweeps with the core vertex
// update (relax_vertex<3, K>: K = 3 interior, 2 tangent plane of a surface patch, 1 feature curve
// tangent; every trial projected back onto the patch or curve), energy flips (2-3 and edge
// removal: 3-2, 4-4, 5-6, 6-8, 7-10 and the boundary 2-2), metric edge split/collapse, the alternating
// outer loop with the stop rules of the 2D driver, and the sliver post-pass.

#include <CGAL/LCT/internal/Tet_mesh_3.h>
#include <CGAL/LCT/internal/Volume_boundary_3.h>
#include <CGAL/LCT/internal/vertex_relaxation.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/internal/Triangle_optimizer.h> // Optimizer_options, Iteration_info, statistics
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/Mesh_optimization_return_code.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

struct Tet_options
{
  double sliver_bound = 15.;        // degrees, smallest metric dihedral angle of a sliver
  bool sliver_pass = true;
  double boundary_tolerance = 3e-3; // relative to the bounding-box diagonal: boundary changes
  int max_ring = 7;                 // largest edge-removal ring (at most 7)
  int sliver_rounds = 6;
  double rho_bound = 1.1;             // radius-edge pass on the tetrahedra above it; 0 disables it
  double rho_perturbation_bound = 1.0; // ... with vertex perturbations above this ratio
  double rho_pass_min_dihedral = 20.; // ... which may not create a tetrahedron below this angle
                                      // (nor below the mesh's smallest one)
  double flip_move_bound = 0.01;    // metric move after which a vertex's star is re-flipped
  double worst_element_bound = 25.; // degrees; 0 disables the worst-element pass
  unsigned seed = 1;
};

struct Tet_statistics
{
  std::size_t flips_23 = 0, edge_removals = 0, flips_22 = 0;
  std::size_t slivers_before = 0, slivers_after = 0;
  std::size_t flip_passes = 0, flip_candidates = 0;
  double post_seconds = 0.; // sliver, worst-element and radius-edge passes
  std::size_t sliver_flips = 0, sliver_collapses = 0, sliver_perturbations = 0, sliver_removals = 0;
  std::size_t projection_fallbacks = 0; // projections onto a domain's surface that used the facets
};

/// smallest dihedral angle (degrees) and radius-edge ratio of a tetrahedron in the metric H
inline double metric_min_dihedral(const Simplex_points<3>& P0, const Mat<3>& H, double* rho = nullptr)
{
  const Mat<3> Lt = Eigen::LLT<Mat<3>>(H).matrixU();
  Simplex_points<3> P;
  for(int i = 0; i < 4; ++i) P[i] = Lt * P0[i];
  if(!rho) return tetrahedron_min_dihedral(P); // the same value, without five acos and the circumcentre
  std::array<double, 6> d;
  tetrahedron_angles(P, d, *rho);
  return *std::min_element(d.begin(), d.end());
}

template <typename MetricField>
class Tet_optimizer_3
{
public:
  typedef Vec<3> Point;
  typedef Mat<3> Tensor;
  typedef std::array<int, 4> Tet;

  Tet_optimizer_3(Tet_mesh_3& m, const Volume_boundary_3& b, const MetricField& metric, const Optimizer_options& o,
                  const Tet_options& to = Tet_options(), double metric_scale = 1.)
    : m_mesh(m), m_b(b), m_opt(o), m_to(to),
      m_field{&metric, metric_scale}, m_rng(to.seed)
  {
    m_floor = o.flip_area_floor * b.bbox_volume();
    m_tol = to.boundary_tolerance * b.diagonal();
  }

  struct Field
  {
    const MetricField* f;
    double s;
    Tensor operator()(const Point& p) const { return s * Tensor((*f)(p)); }
  };

  Tensor metric_at(const Point& p) const
  {
    const Tensor M = m_field(p);
    check_spd<3>(M, p, "metric field");
    return M;
  }

  void update_tensors()
  {
    for(int v = 0; v < int(m_mesh.point.size()); ++v)
      if(m_mesh.vertex_alive[v]) m_mesh.tensor[v] = metric_at(m_mesh.point[v]);
  }

  double total_energy() const
  {
    double e = 0.;
    for(int t = 0; t < int(m_mesh.tet.size()); ++t)
      if(m_mesh.alive[t]) e += m_mesh.energy(m_mesh.tet[t]);
    return e;
  }

  double metric_edge_length(int a, int b) const
  {
    return metric_length<3>(m_mesh.point[a], m_mesh.point[b], m_mesh.tensor[a], m_mesh.tensor[b]);
  }

  // ------------------------------------------------------------------ relaxation
  static Eigen::Matrix<double, 3, 2> tangent_basis(const Vec<3>& N)
  {
    const Vec<3> n = N.normalized();
    Vec<3> u = std::abs(n[0]) < 0.9 ? Vec<3>::UnitX() : Vec<3>::UnitY();
    u = (u - u.dot(n) * n).normalized();
    Eigen::Matrix<double, 3, 2> B;
    B.col(0) = u;
    B.col(1) = n.cross(u);
    return B;
  }

  /// one core vertex update of v; returns its metric move
  double relax_vertex(int v)
  {
    Tet_mesh_3& m = m_mesh;
    if(m.kind[v] == TET_CORNER) return 0.;
    m_star.clear();
    for(int t : m.inc[v]) {
      Star_simplex<3> s;
      int k = 0;
      s.tensor_sum = Tensor::Zero();
      for(int x : m.tet[t])
        if(x != v) { s.q[k++] = m.point[x]; s.tensor_sum += m.tensor[x]; }
      if(signed_volume<3>(s.points(m.point[v])) < 0) std::swap(s.q[1], s.q[2]);
      m_star.push_back(s);
    }
    auto eval = [](const Simplex_points<3>& P, const Tensor& H, double* q) {
      if(q) *q = tetrahedron_mean_ratio(P, H);
      return simplex_energy<3>(P, H);
    };
    ++m_stats.vertex_updates;
    Vertex_update<3> u;
    const double guard = m_opt.quality_guard;
    if(m.kind[v] == TET_INTERIOR) {
      u = internal::relax_vertex<3, 3>(m.point[v], m.tensor[v], m_star, Tensor::Identity(), m_field,
                                       [](const Point& p) { return p; }, eval, guard);
    } else if(m.kind[v] == TET_SURFACE) {
      const Reference_surface& S = *m_b.patches[m.ref[v]];
      const Eigen::Matrix<double, 3, 2> B = tangent_basis(S.normal(m.point[v]));
      u = internal::relax_vertex<3, 2>(m.point[v], m.tensor[v], m_star, B, m_field,
                                       [this, &m, v](const Point& p) { return m_b.project_surface(m.ref[v], p); }, eval, guard);
    } else {
      const Polyline_curve_3& C = m_b.curves[m.ref[v]];
      const Eigen::Matrix<double, 3, 1> B = C.tangent(m.point[v]);
      u = internal::relax_vertex<3, 1>(m.point[v], m.tensor[v], m_star, B, m_field,
                                       [this, &m, v](const Point& p) { return m_b.project_curve(m.ref[v], p); }, eval, guard);
    }
    if(!u.moved) return 0.;
    // a volume move may not leave a tetrahedron below the volume floor
    for(int t : m.inc[v]) {
      Tet T = m.tet[t];
      Simplex_points<3> P = m.points(T);
      for(int i = 0; i < 4; ++i) if(T[i] == v) P[i] = u.p;
      if(!(signed_volume<3>(P) > m_floor)) return 0.;
    }
    ++m_stats.accepted_moves;
    m.point[v] = u.p;
    m.tensor[v] = u.M;
    return u.metric_move;
  }

  double relaxation_sweep()
  {
    Tet_mesh_3& m = m_mesh;
    ++m_stats.relaxation_sweeps;
    return internal::relaxation_sweep(
      m.point.size(), m_opt.do_freeze, m_opt.freeze_bound, m_last, m_order, m_moves,
      [&](int v) { return m.vertex_alive[v] && m.kind[v] != TET_CORNER; }, [&](int v) { return relax_vertex(v); },
      [&](int v, double d) { if(d >= m_to.flip_move_bound) m_moved.push_back(v); },
      [&](int v) -> const std::vector<int>& { m.neighbors(v, m_nbrs); return m_nbrs; });
  }

  void wake(int v)
  {
    if(v >= int(m_last.size())) m_last.resize(v + 1, std::numeric_limits<double>::max());
    m_last[v] = std::numeric_limits<double>::max();
  }

  // ------------------------------------------------------------------ flips
  /// criterion for replacing tetrahedra: by energy (the paper, plus the quality guard), or, in
  /// the sliver pass, by the smallest metric dihedral angle
  /// ENERGY: the LCT energy with the mean-ratio guard; DIHEDRAL: raise the smallest metric
  /// dihedral angle; RADIUS_EDGE: lower the largest metric radius-edge ratio without creating a
  /// tetrahedron below `rho_pass_min_dihedral`
  enum Criterion { ENERGY, DIHEDRAL, RADIUS_EDGE };

  /// the quality maximised by the DIHEDRAL and RADIUS_EDGE criteria (higher is better)
  double shape_quality(const Simplex_points<3>& P0, const Tensor& H, Criterion c) const
  {
    if(c != RADIUS_EDGE) return metric_min_dihedral(P0, H);
    double rho;
    const double dmin = metric_min_dihedral(P0, H, &rho);
    return dmin < m_to.rho_pass_min_dihedral ? -1e3 + dmin : -rho;
  }
  double tet_rho(const Tet& t) const
  {
    return -shape_quality(m_mesh.points(t), m_mesh.simplex_tensor(t), RADIUS_EDGE);
  }

  double tet_min_dihedral(const Tet& t) const
  {
    return metric_min_dihedral(m_mesh.points(t), m_mesh.simplex_tensor(t));
  }

  /// may the tetrahedra `ot` be replaced by `nt` under criterion c?
  bool better(const std::vector<Tet>& nt, const std::vector<Tet>& ot, Criterion c) const
  {
    const Tet_mesh_3& m = m_mesh;
    if(c == ENERGY) {
      double eo = 0., en = 0., qo = 1., qn = 1.;
      for(const Tet& t : ot) eo += m.energy(t);
      for(const Tet& t : nt) en += m.energy(t);
      if(!(en < eo * (1. - 1e-12))) return false;
      if(m_opt.quality_guard <= 0) return true;
      for(const Tet& t : ot) qo = std::min(qo, m.mean_ratio(t));
      for(const Tet& t : nt) qn = std::min(qn, m.mean_ratio(t));
      return qn >= std::min(qo, m_opt.quality_guard);
    }
    double qo = 180., qn = 180.;
    for(const Tet& t : ot) qo = std::min(qo, criterion_quality(t, c));
    for(const Tet& t : nt) qn = std::min(qn, criterion_quality(t, c));
    return qn > qo + 1e-9;
  }

  bool volumes_ok(const std::vector<Tet>& nt, double old_volume) const
  {
    double s = 0.;
    for(const Tet& t : nt) {
      const double v = m_mesh.volume(t);
      if(!(v > m_floor)) return false;
      s += v;
    }
    return std::abs(s - old_volume) <= 1e-9 * old_volume;
  }

  /// 2-3 flip of the face of tet t opposite its vertex k
  bool try_flip_23(int t, int k, Criterion c)
  {
    Tet_mesh_3& m = m_mesh;
    const Tet T = m.tet[t];
    const int d = T[k];
    int a = T[(k + 1) % 4], b = T[(k + 2) % 4], cc = T[(k + 3) % 4];
    if(m.face_patch(a, b, cc) >= 0) return false;
    int u = -1;
    for(int x : m.inc[a])
      if(x != t && Tet_mesh_3::has(m.tet[x], b) && Tet_mesh_3::has(m.tet[x], cc)) { u = x; break; }
    if(u < 0) return false;
    int e = -1;
    for(int x : m.tet[u]) if(x != a && x != b && x != cc) e = x;
    if(m.edge_exists(d, e)) return false;
    if(m.volume({{a, b, cc, d}}) < 0) std::swap(b, cc);
    m_new = {{{a, b, e, d}}, {{b, cc, e, d}}, {{cc, a, e, d}}};
    m_old = {m.tet[t], m.tet[u]};
    if(!volumes_ok(m_new, m.volume(m_old[0]) + m.volume(m_old[1]))) return false;
    if(!better(m_new, m_old, c)) return false;
    m.replace({t, u}, m_new);
    ++m_tstats.flips_23;
    return true;
  }

  /// quality of a tetrahedron for the flip criteria: mean ratio (ENERGY guard) or smallest dihedral
  double criterion_quality(const Tet& t, Criterion c) const
  {
    return c == ENERGY ? m_mesh.mean_ratio(t) : shape_quality(m_mesh.points(t), m_mesh.simplex_tensor(t), c);
  }

  /// Edge removal of (a, b) (Shewchuk 2002): the ring polygon is retriangulated, each triangle
  /// (x, y, z) giving the tetrahedra (x, y, z, b) and (x, z, y, a); the best triangulation is found
  /// by dynamic programming over the polygon (smallest energy sum under the quality guard, or
  /// largest smallest dihedral angle). Closed rings of 3 to 7 vertices: 3-2, 4-4, 5-6, 6-8, 7-10
  /// flips; open rings of 3 (a boundary edge between two coplanar boundary faces): the 2-2 flip.
  bool try_edge_removal(int a, int b, Criterion c)
  {
    Tet_mesh_3& m = m_mesh;
    if(m.edge_curve(a, b) >= 0) return false;
    bool closed;
    if(!m.edge_ring(a, b, m_ring, m_ring_tets, closed)) return false;
    const int n = int(m_ring.size());
    if(n < 3 || n > m_to.max_ring) return false;
    // never through a constrained face (an internal interface): the faces (a, b, ring[i]) inside
    for(int i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i)
      if(m.face_patch(a, b, m_ring[i]) >= 0) return false;
    if(!closed) {
      // boundary 2-2 flip: two tetrahedra, the two boundary faces coplanar on one patch
      if(n != 3) return false;
      const int p0 = m.face_patch(a, b, m_ring[0]), p1 = m.face_patch(a, b, m_ring[2]);
      if(p0 < 0 || p0 != p1) return false;
      const Point mid = 0.5 * (m.point[m_ring[0]] + m.point[m_ring[2]]);
      if(m_b.distance(TET_SURFACE, p0, mid) > m_tol) return false;
    }
    double old_volume = 0., e_old = 0., q_old = c == ENERGY ? 1. : 180.;
    for(int t : m_ring_tets) {
      const Tet& T = m.tet[t];
      old_volume += m.volume(T);
      if(c == ENERGY) e_old += m.energy(T);
      if(c != ENERGY) q_old = std::min(q_old, criterion_quality(T, c));
    }
    double q_min = c == ENERGY ? -1. : q_old; // ENERGY: set below, once the energy test passed
    const double INF = std::numeric_limits<double>::infinity();
    bool chord[8][8];
    for(int i = 0; i < n; ++i)
      for(int j = i + 1; j < n; ++j)
        chord[i][j] = j == i + 1 || (closed && i == 0 && j == n - 1) || !m.edge_exists(m_ring[i], m_ring[j]);
    // cost of triangle (i, j, k), i < j < k: energy sum (ENERGY) or -min dihedral (DIHEDRAL);
    // with ENERGY the guard is checked lazily: first the plain energy optimum, then, if a tet of
    // it violates the guard, again with the guard on every triangle
    double cost[8][8][8];
    double C[8][8];
    int K[8][8];
    auto solve = [&]() {
      for(int len = 1; len < n; ++len)
        for(int i = 0; i + len < n; ++i) {
          const int j = i + len;
          C[i][j] = len == 1 ? (c == ENERGY ? 0. : -INF) : INF;
          K[i][j] = -1;
          for(int k = i + 1; k < j; ++k) {
            if(cost[i][k][j] == INF || C[i][k] == INF || C[k][j] == INF) continue;
            const double v = c == ENERGY ? C[i][k] + C[k][j] + cost[i][k][j]
                                         : std::max(C[i][k], std::max(C[k][j], cost[i][k][j]));
            if(v < C[i][j]) { C[i][j] = v; K[i][j] = k; }
          }
        }
      return C[0][n - 1];
    };
    auto fill = [&](bool guard) {
      for(int i = 0; i < n; ++i)
        for(int j = i + 1; j < n; ++j)
          for(int k = j + 1; k < n; ++k) {
            cost[i][j][k] = INF;
            if(!chord[i][j] || !chord[j][k] || !chord[i][k]) continue;
            const Tet t1 = {{m_ring[i], m_ring[j], m_ring[k], b}}, t2 = {{m_ring[i], m_ring[k], m_ring[j], a}};
            if(!(m.volume(t1) > m_floor) || !(m.volume(t2) > m_floor)) continue;
            double q1 = 1., q2 = 1.;
            if(c != ENERGY || guard) {
              q1 = criterion_quality(t1, c);
              q2 = criterion_quality(t2, c);
              if(c == ENERGY ? std::min(q1, q2) < q_min : std::min(q1, q2) <= q_min + 1e-9) continue;
            }
            cost[i][j][k] = c == ENERGY ? m.energy(t1) + m.energy(t2) : -std::min(q1, q2);
          }
    };
    auto collect = [&]() {
      m_new.clear();
      std::vector<std::pair<int, int>> todo = {{0, n - 1}};
      while(!todo.empty()) {
        const auto ij = todo.back();
        todo.pop_back();
        if(ij.second - ij.first < 2) continue;
        const int k = K[ij.first][ij.second];
        m_new.push_back({{m_ring[ij.first], m_ring[k], m_ring[ij.second], b}});
        m_new.push_back({{m_ring[ij.first], m_ring[ij.second], m_ring[k], a}});
        todo.push_back({ij.first, k});
        todo.push_back({k, ij.second});
      }
    };
    fill(false);
    double best = solve();
    if(best == INF) return false;
    if(c == ENERGY && !(best < e_old * (1. - 1e-12))) return false;
    collect();
    if(c == ENERGY && m_opt.quality_guard > 0) {
      for(int t : m_ring_tets) q_old = std::min(q_old, m.mean_ratio(m.tet[t]));
      q_min = std::min(q_old, m_opt.quality_guard);
      bool ok = true;
      for(const Tet& t : m_new) ok = ok && m.mean_ratio(t) >= q_min;
      if(!ok) {
        fill(true);
        best = solve();
        if(best == INF || !(best < e_old * (1. - 1e-12))) return false;
        collect();
      }
    }
    if(c != ENERGY && !(-best > q_old + 1e-9)) return false;
    if(!volumes_ok(m_new, old_volume)) return false;
    if(!closed) {
      const int p = m.face_patch(a, b, m_ring[0]);
      m.boundary_face.erase(Tet_face_key(a, b, m_ring[0]));
      m.boundary_face.erase(Tet_face_key(a, b, m_ring[2]));
      m.boundary_face[Tet_face_key(a, m_ring[0], m_ring[2])] = p;
      m.boundary_face[Tet_face_key(b, m_ring[0], m_ring[2])] = p;
      ++m_tstats.flips_22;
    } else {
      ++m_tstats.edge_removals;
    }
    m.replace(m_ring_tets, m_new);
    return true;
  }

  /// flips until none applies, starting from the tetrahedra in `stack` (all when empty); an edge
  /// or face that was tried is tried again only once a flip changed a tetrahedron around it
  std::size_t flip_pass(Criterion c = ENERGY, std::vector<int> stack = {})
  {
    Tet_mesh_3& m = m_mesh;
    if(stack.empty())
      for(int t = 0; t < int(m.tet.size()); ++t) if(m.alive[t]) stack.push_back(t);
    if(m_in_stack.size() < m.tet.size()) m_in_stack.resize(m.tet.size(), 0);
    std::vector<int> uniq;
    for(int t : stack) if(!m_in_stack[t]) { m_in_stack[t] = 1; uniq.push_back(t); }
    stack.swap(uniq);
    m_tried_edges.clear();
    m_tried_faces.clear();
    ++m_tstats.flip_passes;
    std::size_t n = 0;
    const std::size_t cap = 50 * (m.number_of_tetrahedra() + 10);
    static const int E[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    while(!stack.empty() && n < cap) {
      const int t = stack.back();
      stack.pop_back();
      if(t < int(m_in_stack.size())) m_in_stack[t] = 0;
      if(!m.alive[t]) continue;
      ++m_tstats.flip_candidates;
      const Tet T = m.tet[t];
      bool done = false;
      for(int k = 0; k < 4 && !done; ++k) {
        const Tet_face_key f(T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]);
        if(m_tried_faces.count(f)) continue;
        done = try_flip_23(t, k, c);
        if(!done) m_tried_faces.insert(f);
      }
      for(int e = 0; e < 6 && !done; ++e) {
        const std::uint64_t key = tet_edge_key(T[E[e][0]], T[E[e][1]]);
        if(m_tried_edges.count(key)) continue;
        done = try_edge_removal(T[E[e][0]], T[E[e][1]], c);
        if(!done) m_tried_edges.insert(key);
      }
      if(!done) continue;
      ++n;
      // every edge and face whose neighbourhood changed is an edge or face of a new tetrahedron
      if(m_in_stack.size() < m.tet.size()) m_in_stack.resize(m.tet.size(), 0);
      for(int x : m.last_added) {
        const Tet& X = m.tet[x];
        for(int e = 0; e < 6; ++e) m_tried_edges.erase(tet_edge_key(X[E[e][0]], X[E[e][1]]));
        for(int k = 0; k < 4; ++k) m_tried_faces.erase(Tet_face_key(X[(k + 1) % 4], X[(k + 2) % 4], X[(k + 3) % 4]));
        if(!m_in_stack[x]) { m_in_stack[x] = 1; stack.push_back(x); }
      }
    }
    for(int t : stack) if(t < int(m_in_stack.size())) m_in_stack[t] = 0;
    m_stats.flips += n;
    return n;
  }

  // ------------------------------------------------------------------ split / collapse
  void edges_by_length(double bound, bool longer, std::vector<std::pair<double, std::pair<int, int>>>& out) const
  {
    const Tet_mesh_3& m = m_mesh;
    out.clear();
    std::vector<int> nb;
    for(int a = 0; a < int(m.point.size()); ++a) {
      if(!m.vertex_alive[a]) continue;
      m.neighbors(a, nb);
      for(int b : nb) {
        if(b < a) continue;
        const double l = metric_edge_length(a, b);
        if(longer ? l > bound : l < bound) out.push_back({l, {a, b}});
      }
    }
    std::sort(out.begin(), out.end(), [longer](const auto& x, const auto& y) { return longer ? x.first > y.first : x.first < y.first; });
  }

  /// the class, constraint and position of the midpoint of edge (a, b)
  void midpoint_class(int a, int b, int& k, int& r, Point& p) const
  {
    const Tet_mesh_3& m = m_mesh;
    p = 0.5 * (m.point[a] + m.point[b]);
    r = m.edge_curve(a, b);
    if(r >= 0) { k = TET_CURVE; p = m_b.project_curve(r, p); return; }
    r = m.edge_patch(a, b);
    if(r >= 0) { k = TET_SURFACE; p = m_b.project_surface(r, p); return; }
    k = TET_INTERIOR;
  }

  bool split(int a, int b)
  {
    Tet_mesh_3& m = m_mesh;
    if(!m.edge_exists(a, b)) return false;
    int k, r;
    Point p;
    midpoint_class(a, b, k, r, p);
    if(m_opt.protect_constraints && k == TET_CURVE) return false;
    const Tensor Mp = metric_at(p);
    m.tets_of_edge(a, b, m_tmp);
    for(int t : m_tmp) {
      for(int side = 0; side < 2; ++side) {
        Simplex_points<3> P = m.points(m.tet[t]);
        for(int i = 0; i < 4; ++i) if(m.tet[t][i] == (side ? a : b)) P[i] = p;
        if(!(signed_volume<3>(P) > m_floor)) return false;
      }
    }
    const int v = m.split_edge(a, b, p, Mp, k, r);
    wake(v); wake(a); wake(b);
    return true;
  }

  std::size_t split_pass()
  {
    const double Lmax = m_opt.edge_length_ratio * m_opt.target_edge_length;
    edges_by_length(Lmax, true, m_cand);
    std::size_t n = 0;
    for(const auto& c : m_cand) {
      if(time_is_up()) break;
      if(split(c.second.first, c.second.second)) ++n;
    }
    m_stats.splits += n;
    return n;
  }

  /// may vertex r be removed by collapsing it into k along edge (r, k)?
  bool collapse_allowed(int r, int k) const
  {
    const Tet_mesh_3& m = m_mesh;
    switch(m.kind[r]) {
    case TET_CORNER: return false;
    case TET_CURVE: return !m_opt.protect_constraints && m.edge_curve(r, k) == m.ref[r];
    case TET_SURFACE: return m.edge_patch(r, k) == m.ref[r];
    default: return true;
    }
  }

  /// checks the star of v (removed or kept) without the tets of edge (v, other), with v at
  /// target; lowers q_new to their smallest quality (mean ratio or dihedral)
  bool collapsed_star_ok(int v, int other, const Point& target, const Tensor& Mt, Criterion c, double& q_new,
                         bool check_lengths) const
  {
    const Tet_mesh_3& m = m_mesh;
    const double Lmax = m_opt.edge_length_ratio * m_opt.target_edge_length;
    for(int t : m.inc[v]) {
      const Tet& T = m.tet[t];
      if(Tet_mesh_3::has(T, other)) continue;
      Simplex_points<3> P = m.points(T);
      Tensor H = Tensor::Zero();
      for(int i = 0; i < 4; ++i) {
        if(T[i] == v) { P[i] = target; H += Mt; }
        else {
          H += m.tensor[T[i]];
          if(check_lengths && metric_length<3>(target, m.point[T[i]], Mt, m.tensor[T[i]]) > Lmax) return false;
        }
      }
      H /= 4.;
      if(!(signed_volume<3>(P) > m_floor)) return false;
      q_new = std::min(q_new, c == ENERGY ? tetrahedron_mean_ratio(P, H) : shape_quality(P, H, c));
      // a new boundary face must stay within the tolerance of its patch
      if(m.kind[v] != TET_INTERIOR)
        for(int k = 0; k < 4; ++k) {
          const Tet_face_key f(T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]);
          if(!f.has(v)) continue;
          const int p = m.face_patch(f.v[0], f.v[1], f.v[2]);
          if(p < 0) continue;
          Point ctr = Point::Zero();
          for(int i = 0; i < 3; ++i) ctr += f.v[i] == v ? target : m.point[f.v[i]];
          if(m_b.distance(TET_SURFACE, p, Point(ctr / 3.)) > m_tol) return false;
        }
    }
    return true;
  }

  bool try_collapse(int a, int b, const Point& target, Criterion c = ENERGY)
  {
    Tet_mesh_3& m = m_mesh;
    if(!m.collapse_is_topologically_valid(a, b)) return false;
    const Tensor Mt = metric_at(target);
    double q_old = c == ENERGY ? 1. : 180., q_new = q_old;
    for(int v : {a, b})
      for(int t : m.inc[v])
        q_old = std::min(q_old, criterion_quality(m.tet[t], c));
    if(!collapsed_star_ok(a, b, target, Mt, c, q_new, c == ENERGY)) return false;
    if(target != m.point[b] && !collapsed_star_ok(b, a, target, Mt, c, q_new, c == ENERGY)) return false;
    if(c == ENERGY) {
      if(m_opt.quality_guard > 0 && q_new < std::min(q_old, m_opt.quality_guard)) return false;
    } else if(!(q_new > q_old + 1e-9)) return false;
    m.collapse(a, b, target, Mt);
    wake(b);
    m.neighbors(b, m_nbrs);
    for(int x : m_nbrs) wake(x);
    return true;
  }

  bool collapse_edge(int a, int b, Criterion c = ENERGY)
  {
    Tet_mesh_3& m = m_mesh;
    if(!m.vertex_alive[a] || !m.vertex_alive[b] || !m.edge_exists(a, b)) return false;
    if(m.kind[a] == TET_INTERIOR && m.kind[b] == TET_INTERIOR && try_collapse(a, b, 0.5 * (m.point[a] + m.point[b]), c))
      return true;
    if(collapse_allowed(a, b) && try_collapse(a, b, m.point[b], c)) return true;
    if(collapse_allowed(b, a) && try_collapse(b, a, m.point[a], c)) return true;
    return false;
  }

  std::size_t collapse_pass()
  {
    const double Lmin = m_opt.target_edge_length / m_opt.edge_length_ratio;
    edges_by_length(Lmin, false, m_cand);
    std::size_t n = 0;
    for(const auto& c : m_cand) {
      if(time_is_up()) break;
      const int a = c.second.first, b = c.second.second;
      if(!m_mesh.vertex_alive[a] || !m_mesh.vertex_alive[b] || !m_mesh.edge_exists(a, b)) continue;
      if(metric_edge_length(a, b) >= Lmin) continue;
      if(collapse_edge(a, b)) ++n;
    }
    m_stats.collapses += n;
    return n;
  }

  // ------------------------------------------------------------------ slivers (Section 3.4)
  std::vector<int> slivers(double bound) const
  {
    std::vector<std::pair<double, int>> s;
    for(int t = 0; t < int(m_mesh.tet.size()); ++t)
      if(m_mesh.alive[t]) {
        const double q = tet_min_dihedral(m_mesh.tet[t]);
        if(q <= bound) s.push_back({q, t});
      }
    std::sort(s.begin(), s.end()); // worst first
    std::vector<int> r;
    for(const auto& x : s) r.push_back(x.second);
    return r;
  }

  double star_min_dihedral(int v, const Point& p, const Tensor& Mp, Criterion c = DIHEDRAL) const
  {
    double q = 180.;
    for(int t : m_mesh.inc[v]) {
      const Tet& T = m_mesh.tet[t];
      Simplex_points<3> P = m_mesh.points(T);
      Tensor H = Tensor::Zero();
      for(int i = 0; i < 4; ++i) {
        if(T[i] == v) { P[i] = p; H += Mp; } else H += m_mesh.tensor[T[i]];
      }
      if(!(signed_volume<3>(P) > m_floor)) return -std::numeric_limits<double>::infinity();
      q = std::min(q, shape_quality(P, H / 4., c));
    }
    return q;
  }

  /// random perturbations of v (in its constraint space, projected back), kept when the smallest
  /// dihedral angle of its star increases (Tournois et al. 2009, in metric space)
  bool perturb(int v, Criterion c = DIHEDRAL)
  {
    Tet_mesh_3& m = m_mesh;
    if(m.kind[v] == TET_CORNER) return false;
    const double q0 = star_min_dihedral(v, m.point[v], m.tensor[v], c);
    double lmin = std::numeric_limits<double>::max();
    m.neighbors(v, m_nbrs);
    for(int x : m_nbrs) lmin = std::min(lmin, (m.point[x] - m.point[v]).norm());
    std::normal_distribution<double> g(0., 1.);
    bool improved = false;
    double q = q0;
    const int trials = c == RADIUS_EDGE ? 8 : 24;
    for(int trial = 0; trial < trials; ++trial) {
      const double r = lmin * (trial < trials / 2 ? 0.1 : 0.03);
      Point d(g(m_rng), g(m_rng), g(m_rng));
      d = r * d.normalized();
      Point p = m.point[v] + d;
      if(m.kind[v] == TET_SURFACE || m.kind[v] == TET_CURVE) p = m_b.project(m.kind[v], m.ref[v], p);
      const Tensor Mp = metric_at(p);
      const double qn = star_min_dihedral(v, p, Mp, c);
      if(qn > q + 1e-9) { m.point[v] = p; m.tensor[v] = Mp; q = qn; improved = true; }
    }
    return improved;
  }

  /// removes a flat boundary sliver: two of its faces on one patch, the other two become boundary
  bool remove_boundary_sliver(int t)
  {
    Tet_mesh_3& m = m_mesh;
    const Tet T = m.tet[t];
    int bf[4], nb = 0, patch = -1;
    for(int k = 0; k < 4; ++k) {
      const int p = m.face_patch(T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]);
      if(p >= 0) {
        if(m.opposite_tet(t, k) >= 0) return false; // an internal interface face
        bf[nb++] = k;
        if(patch >= 0 && p != patch) return false;
        patch = p;
      }
      if(m.kind[T[k]] == TET_INTERIOR) return false;
    }
    if(nb != 2) return false;
    // the two boundary faces are opposite vertices T[bf0], T[bf1]; they share the edge of the
    // other two vertices; the new boundary faces share the edge (T[bf0], T[bf1])
    const int x = T[bf[0]], y = T[bf[1]];
    if(m.edge_patch(x, y) >= 0 || m.edge_curve(x, y) >= 0) return false; // would be non-manifold
    int o[2], n = 0;
    for(int k = 0; k < 4; ++k) if(k != bf[0] && k != bf[1]) o[n++] = T[k];
    if(m.edge_curve(o[0], o[1]) >= 0) return false;
    // the new faces (x, y, o_i) must be within the tolerance of the patch
    for(int i = 0; i < 2; ++i) {
      const Point ctr = (m.point[x] + m.point[y] + m.point[o[i]]) / 3.;
      if(m_b.distance(TET_SURFACE, patch, ctr) > m_tol) return false;
    }
    // the faces (x, y, o_i) become boundary faces; the edge (o_0, o_1) leaves the boundary
    m.boundary_face.erase(Tet_face_key(T[(bf[0] + 1) % 4], T[(bf[0] + 2) % 4], T[(bf[0] + 3) % 4]));
    m.boundary_face.erase(Tet_face_key(T[(bf[1] + 1) % 4], T[(bf[1] + 2) % 4], T[(bf[1] + 3) % 4]));
    m.boundary_face[Tet_face_key(x, y, o[0])] = patch;
    m.boundary_face[Tet_face_key(x, y, o[1])] = patch;
    m.remove_tet(t);
    return true;
  }

  /// the sliver pass on the tetrahedra whose smallest metric dihedral angle is at most `bound`
  void sliver_pass(double bound, bool with_perturbation = true, int rounds = -1)
  {
    Tet_mesh_3& m = m_mesh;
    if(rounds < 0) rounds = m_to.sliver_rounds;
    for(int round = 0; round < rounds; ++round) {
      const std::vector<int> s = slivers(bound);
      if(s.empty()) break;
      std::size_t changed = 0;
      for(int t : s) {
        if(time_is_up()) return;
        if(!m.alive[t] || tet_min_dihedral(m.tet[t]) > bound) continue;
        const Tet T = m.tet[t];
        // 1. flips that raise the smallest dihedral angle (5-4 flips are among the edge removals
        //    of the sliver's edges and the 2-3 flips of its faces)
        if(flip_pass(DIHEDRAL, {t}) > 0) { ++m_tstats.sliver_flips; ++changed; continue; }
        // 2. collapse of one of its edges, when it raises the smallest dihedral angle around
        bool done = false;
        static const int E[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
        // (not under pure relaxation: the vertex count is kept)
        for(int e = 0; e < 6 && !done && m_opt.refine; ++e) done = collapse_edge(T[E[e][0]], T[E[e][1]], DIHEDRAL);
        if(done) { ++m_tstats.sliver_collapses; ++changed; continue; }
        // 3. flat boundary slivers
        if(remove_boundary_sliver(t)) { ++m_tstats.sliver_removals; ++changed; continue; }
        // 4. perturbation of its vertices, then flips around them
        if(!with_perturbation) continue;
        for(int v : T)
          if(m.vertex_alive[v] && perturb(v)) {
            done = true;
            std::vector<int> st(m.inc[v]);
            flip_pass(DIHEDRAL, st);
          }
        if(done) { ++m_tstats.sliver_perturbations; ++changed; }
      }
      if(changed == 0) break;
    }
  }

  /// flips and collapses that lower the largest radius-edge ratio around the tetrahedra above
  /// `rho_bound` (a departure from the paper, after its sliver pass)
  void radius_edge_pass()
  {
    Tet_mesh_3& m = m_mesh;
    // the pass may not create a tetrahedron below the mesh's current smallest dihedral angle
    // (nor below rho_pass_min_dihedral)
    const double floor0 = m_to.rho_pass_min_dihedral;
    double dmin = 180.;
    for(int t = 0; t < int(m.tet.size()); ++t)
      if(m.alive[t]) dmin = std::min(dmin, tet_min_dihedral(m.tet[t]));
    m_to.rho_pass_min_dihedral = std::max(floor0, dmin);
    static const int E[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for(int round = 0; round < 4; ++round) {
      std::vector<std::pair<double, int>> bad;
      for(int t = 0; t < int(m.tet.size()); ++t)
        if(m.alive[t]) {
          const double r = tet_rho(m.tet[t]);
          if(r > m_to.rho_bound) bad.push_back({-r, t});
        }
      if(bad.empty()) break;
      std::sort(bad.begin(), bad.end());
      std::size_t changed = 0;
      for(const auto& b : bad) {
        const int t = b.second;
        if(time_is_up()) { m_to.rho_pass_min_dihedral = floor0; return; }
        if(!m.alive[t] || tet_rho(m.tet[t]) <= m_to.rho_bound) continue;
        const Tet T = m.tet[t];
        if(flip_pass(RADIUS_EDGE, {t}) > 0) { ++changed; continue; }
        bool done = false;
        // shortest edges first
        std::array<std::pair<double, int>, 6> order;
        for(int e = 0; e < 6; ++e) order[e] = {metric_edge_length(T[E[e][0]], T[E[e][1]]), e};
        std::sort(order.begin(), order.end());
        for(int i = 0; i < 6 && !done && m_opt.refine; ++i)
          done = collapse_edge(T[E[order[i].second][0]], T[E[order[i].second][1]], RADIUS_EDGE);
        if(done) { ++changed; continue; }
        // perturbation of its vertices (lowering the star's largest ratio), for the worst ones
        if(-b.first <= m_to.rho_perturbation_bound) continue;
        for(int v : T)
          if(m.vertex_alive[v] && perturb(v, RADIUS_EDGE)) { done = true; flip_pass(RADIUS_EDGE, std::vector<int>(m.inc[v])); }
        if(done) ++changed;
      }
      if(changed == 0) break;
    }
    m_to.rho_pass_min_dihedral = floor0;
  }

  // ------------------------------------------------------------------ outer loop
  bool time_is_up() const { return m_opt.time_limit > 0 && m_timer.time() >= m_opt.time_limit; }

  Mesh_optimization_return_code run()
  {
    m_timer.start();
    update_tensors();
    flip_pass();
    const int max_outer = m_opt.max_iterations > 0 ? m_opt.max_iterations : 1000;
    Mesh_optimization_return_code rc = MAX_ITERATION_NUMBER_REACHED;
    bool refine = m_opt.refine;
    int quiet = 0;
    std::vector<std::size_t> counts;
    for(int it = 1; it <= max_outer; ++it) {
      Iteration_info info;
      info.iteration = it;
      std::size_t ns = 0, nc = 0;
      if(refine) {
        ns = split_pass();
        nc = collapse_pass();
        const std::size_t few = 2 + m_mesh.number_of_vertices() / 1000;
        quiet = (ns + nc <= few) ? quiet + 1 : 0;
        if(quiet >= 5) { refine = false; ns = nc = 0; }
        if(it >= m_opt.max_regularisation_iterations) refine = false;
        counts.push_back(m_mesh.number_of_vertices());
        if(counts.size() >= 10) {
          const auto lh = std::minmax_element(counts.end() - 10, counts.end());
          if(double(*lh.second - *lh.first) <= 2. + double(m_mesh.number_of_vertices()) / 200.) refine = false;
        }
      }
      const bool topo = ns + nc > 0;
      const int inner = (topo && ns + nc > m_mesh.number_of_vertices() / 50) ? 3 : m_opt.max_inner_iterations;
      const std::size_t f0 = m_stats.flips, m0 = m_stats.accepted_moves;
      if(topo) flip_pass();
      double conv = 0.;
      bool frozen = false;
      for(int k = 0; k < inner; ++k) {
        if(time_is_up()) break;
        const double ts = m_timer.time();
        m_moved.clear();
        conv = relaxation_sweep();
        m_stats.relaxation_seconds += m_timer.time() - ts;
        std::vector<int> st;
        for(int v : m_moved) for(int t : m_mesh.inc[v]) st.push_back(t);
        const std::size_t nf = st.empty() ? 0 : flip_pass(ENERGY, st);
        if(m_order.empty() && nf == 0) { frozen = true; break; }
        if(conv < m_opt.convergence && nf == 0) break;
      }
      ++m_stats.outer_iterations;
      info.vertices = m_mesh.number_of_vertices();
      info.triangles = m_mesh.number_of_tetrahedra();
      info.splits = ns; info.collapses = nc;
      info.flips = m_stats.flips - f0;
      info.moves = m_stats.accepted_moves - m0;
      info.seconds = m_timer.time();
      if(m_opt.visitor) { info.energy = total_energy(); m_opt.visitor(info); }
      if(time_is_up()) { rc = TIME_LIMIT_REACHED; break; }
      if((!topo || !refine) && (conv < m_opt.convergence || frozen)) {
        rc = frozen ? ALL_VERTICES_FROZEN : CONVERGENCE_REACHED;
        break;
      }
    }
    m_tstats.slivers_before = slivers(m_to.sliver_bound).size();
    const double t_post = m_timer.time();
    if(m_to.sliver_pass && !time_is_up()) {
      sliver_pass(m_to.sliver_bound);
      // then the same operations on the worst remaining tetrahedra (a departure from the paper,
      // as the 2D worst-element pass)
      if(m_to.worst_element_bound > m_to.sliver_bound) sliver_pass(m_to.worst_element_bound, false, 2);
      if(m_to.rho_bound > 0) radius_edge_pass();
    }
    m_tstats.slivers_after = slivers(m_to.sliver_bound).size();
    m_tstats.post_seconds = m_timer.time() - t_post;
    m_stats.seconds = m_timer.time();
    return rc;
  }

  const Optimizer_statistics& statistics() const { return m_stats; }
  const Tet_statistics& tet_statistics() const { return m_tstats; }

private:
  Tet_mesh_3& m_mesh;
  const Volume_boundary_3& m_b;
  Optimizer_options m_opt;
  Tet_options m_to;
  Field m_field;
  double m_floor = 0., m_tol = 0.;
  std::mt19937 m_rng;
  std::vector<double> m_last, m_moves;
  std::vector<int> m_order, m_moved, m_nbrs, m_tmp, m_ring, m_ring_tets;
  std::vector<Star_simplex<3>> m_star;
  std::vector<Tet> m_new, m_old;
  std::vector<char> m_in_stack;
  std::unordered_set<std::uint64_t> m_tried_edges;
  std::unordered_set<Tet_face_key, Tet_face_hash> m_tried_faces;
  std::vector<std::pair<double, std::pair<int, int>>> m_cand;
  Optimizer_statistics m_stats;
  Tet_statistics m_tstats;
  Real_timer m_timer;
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_H
