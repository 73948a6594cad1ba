// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_H
#define CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_H

// The tetrahedral optimizer (Sections 3.3-3.4 on tetrahedra), on the alternating driver
// (Alternating_driver.h: outer loop, stop rules, relaxation sweep, split/collapse candidates,
// visitor): relaxation with the core vertex update (relax_vertex<3, K>: K = 3 interior, 2 tangent
// plane of a surface patch, 1 feature curve tangent; every trial projected back onto the patch or
// curve), energy flips (2-3 and edge removal: 3-2, 4-4, 5-6, 6-8, 7-10 and the boundary 2-2),
// metric edge split/collapse, and the sliver post-pass.
//
// This file holds the class and the plug-in points of the driver; the operations are in
// Tet_optimizer_3/: flips.h (2-3 flips and the flip pass), edge_removal.h (edge removal on the
// dynamic programme of Ring_triangulation_dp.h), split_collapse.h and slivers.h (the sliver,
// worst-element and radius-edge post-passes).

#include <CGAL/LCT/internal/Alternating_driver.h>
#include <CGAL/LCT/internal/Flat_stamp_map.h>
#include <CGAL/LCT/internal/Tet_mesh_3.h>
#include <CGAL/LCT/internal/Volume_boundary_3.h>
#include <CGAL/LCT/internal/vertex_relaxation.h>
#include <CGAL/LCT/internal/metric_tensors.h>
#include <CGAL/LCT/internal/Tet_optimizer_3/Ring_triangulation_dp.h>
#include <CGAL/LCT/Quality_report_3.h>
#include <CGAL/Mesh_optimization_return_code.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

struct Tet_options
{
  double sliver_bound = defaults::sliver_bound;            // degrees, smallest metric dihedral angle of a sliver
  bool sliver_pass = true;
  double boundary_tolerance = defaults::volume_geometric_tolerance; // relative to the bounding-box diagonal: boundary changes
  int max_ring = defaults::max_ring;                       // largest edge-removal ring (at most 7)
  int sliver_rounds = defaults::sliver_rounds;
  double rho_bound = defaults::rho_bound;                  // radius-edge pass on the tetrahedra above it; 0 disables it
  double rho_perturbation_bound = defaults::rho_perturbation_bound; // ... with vertex perturbations above this ratio
  double rho_pass_min_dihedral = defaults::rho_pass_min_dihedral;   // ... which may not create a tetrahedron below this angle
                                                           // (nor below the mesh's smallest one)
  double flip_move_bound = defaults::flip_move_bound;      // metric move after which a vertex's star is re-flipped
  double worst_element_bound = defaults::worst_element_bound; // degrees; 0 disables the worst-element pass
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
  // the smallest of tetrahedron_angles(), without five acos
  if(rho) *rho = tetrahedron_radius_edge(P);
  return tetrahedron_min_dihedral(P);
}

template <typename MetricField>
class Tet_optimizer_3 : public Alternating_driver<Tet_optimizer_3<MetricField>>
{
  typedef Alternating_driver<Tet_optimizer_3<MetricField>> Base;
  friend Base;

public:
  typedef Vec<3> Point;
  typedef Mat<3> Tensor;
  typedef std::array<int, 4> Tet;
  using Base::time_is_up;

  Tet_optimizer_3(Tet_mesh_3& m, const Volume_boundary_3& b, const MetricField& metric, const Optimizer_options& o,
                  const Tet_options& to = Tet_options(), double metric_scale = 1.)
    : Base(o), m_mesh(m), m_b(b), m_to(to),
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
    m_tried_criterion = -1; // every tensor changes: the flips' memory of failures is void (flip_pass)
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
      const Eigen::Matrix<double, 3, 2> B = tangent_basis(S.normal(m.point[v]).normalized());
      u = internal::relax_vertex<3, 2>(m.point[v], m.tensor[v], m_star, B, m_field,
                                       [this, &m, v](const Point& p) { return m_b.project_surface(m.ref[v], p); }, eval, guard);
    } else {
      const Polyline_curve_3& C = m_b.curves[m.ref[v]];
      const Eigen::Matrix<double, 3, 1> B = C.tangent(m.point[v]);
      u = internal::relax_vertex<3, 1>(m.point[v], m.tensor[v], m_star, B, m_field,
                                       [this, &m, v](const Point& p) { return m_b.project_curve(m.ref[v], p); }, eval, guard);
    }
    if(!u.moved) return 0.;
    // a boundary move may not take a boundary face beyond the boundary tolerance
    if(m.kind[v] != TET_INTERIOR && m_tol > 0 && !boundary_faces_within_tolerance(v, u.p)) return 0.;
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
    m.stamp_star(v); // the flips that failed around v may succeed now (flip_pass)
    return u.metric_move;
  }

  // ------------------------------------------------------------------ plug-in points of the driver
  std::size_t number_of_vertex_slots() const { return m_mesh.point.size(); }
  std::size_t number_of_vertices() const { return m_mesh.number_of_vertices(); }
  std::size_t number_of_cells() const { return m_mesh.number_of_tetrahedra(); }
  bool vertex_movable(int v) const { return m_mesh.vertex_alive[v] && m_mesh.kind[v] != TET_CORNER; }
  void vertex_relaxed(int v, double d)
  {
    if(d >= m_to.flip_move_bound) m_moved.push_back(v);
    if(d > 0) mark_error_changed(v);
  }
  const std::vector<int>& vertex_neighbors(int v) { m_mesh.neighbors(v, m_nbrs); return m_nbrs; }
  void vertex_woken(int v) { mark_error_changed(v); }
  void mark_error_changed(int v)
  {
    if(v >= int(m_error_changed.size())) m_error_changed.resize(m_mesh.point.size(), 1);
    m_error_changed[v] = 1;
  }
  /// f(a, b) once per edge: the vertices in order, each with its larger neighbours
  template <typename F> void for_each_edge(F f) const
  {
    const Tet_mesh_3& m = m_mesh;
    std::vector<int> nb;
    for(int a = 0; a < int(m.point.size()); ++a) {
      if(!m.vertex_alive[a]) continue;
      m.neighbors(a, nb);
      for(int b : nb)
        if(b >= a) f(a, b);
    }
  }
  bool edge_exists(int a, int b) const
  {
    return m_mesh.vertex_alive[a] && m_mesh.vertex_alive[b] && m_mesh.edge_exists(a, b);
  }
  void initialise()
  {
    update_tensors();
    flip_pass();
  }
  std::size_t extra_splits() { return error_split_pass(); }
  void after_regularisation() {}
  void before_relaxation(bool topology_changed) { if(topology_changed) flip_pass(); }
  void begin_sweep() { m_moved.clear(); }
  std::size_t flip_after_sweep()
  {
    std::vector<int> st;
    for(int v : m_moved) for(int t : m_mesh.inc[v]) st.push_back(t);
    return st.empty() ? 0 : flip_pass(ENERGY, st);
  }
  std::size_t rescan_when_settled() { return error_split_pass(); }
  void post_passes();
  double post_pass_share() const { return defaults::volume_post_pass_share; }
  std::vector<int> renumber_mesh() { return {}; } // tetrahedral meshes are not renumbered (yet)
  bool sweeps_by_octaves() const { return false; }
  static constexpr bool concurrent_relaxation = false; // the tetrahedral optimizer runs the sequential schedule (yet)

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
  bool better(const std::vector<Tet>& nt, const std::vector<Tet>& ot, Criterion c) const;
  bool volumes_ok(const std::vector<Tet>& nt, double old_volume) const;
  /// 2-3 flip of the face of tet t opposite its vertex k
  bool try_flip_23(int t, int k, Criterion c);
  /// quality of a tetrahedron for the flip criteria: mean ratio (ENERGY guard) or smallest dihedral
  double criterion_quality(const Tet& t, Criterion c) const
  {
    return c == ENERGY ? m_mesh.mean_ratio(t) : shape_quality(m_mesh.points(t), m_mesh.simplex_tensor(t), c);
  }
  /// edge removal of (a, b), the 3-2 ... 7-10 flips and the boundary 2-2 flip (Tet_optimizer_3/edge_removal.h)
  bool try_edge_removal(int a, int b, Criterion c);
  bool edge_removal_ring(int a, int b, bool& closed);
  double solve_edge_removal(int a, int b, bool closed, Criterion c, bool guard, double q_min, double bound,
                            Ring_triangulation_dp& dp) const;
  /// flips until none applies, starting from the tetrahedra in `stack` (all when empty)
  std::size_t flip_pass(Criterion c = ENERGY, std::vector<int> stack = {});

  // ------------------------------------------------------------------ split / collapse (Tet_optimizer_3/split_collapse.h)
  void midpoint_class(int a, int b, int& k, int& r, Point& p) const;
  bool split_edge(int a, int b);
  bool collapse_allowed(int r, int k) const;
  bool collapsed_star_ok(int v, int other, const Point& target, const Tensor& Mt, Criterion c, double& q_new,
                         bool check_lengths) const;
  bool try_collapse(int a, int b, const Point& target, Criterion c = ENERGY);
  bool collapse_edge(int a, int b, Criterion c = ENERGY);
  /// splits of the boundary edges of the faces beyond the boundary tolerance (the error control)
  std::size_t error_split_pass();
  double face_deviation(int patch, const Point& p0, const Point& p1, const Point& p2, int* edge = nullptr) const;

  // ------------------------------------------------------------------ slivers, Section 3.4 (Tet_optimizer_3/slivers.h)
  std::vector<int> slivers(double bound) const;
  /// smallest quality of the star of v moved to p; may stop early once at or below stop_at
  double star_min_dihedral(int v, const Point& p, const Tensor& Mp, Criterion c = DIHEDRAL,
                           double stop_at = -std::numeric_limits<double>::infinity()) const;
  bool perturb(int v, Criterion c = DIHEDRAL);
  /// the distances of edge midpoints to a patch already measured: (x, y, patch) -> distance;
  /// x is v's other end for the edges of v (spokes), with y = -1
  struct Midpoint_distances
  {
    std::vector<std::array<int, 3>> key;
    std::vector<double> d;
    const double* find(int x, int y, int patch) const
    {
      for(std::size_t i = 0; i < key.size(); ++i)
        if(key[i][0] == x && key[i][1] == y && key[i][2] == patch) return &d[i];
      return nullptr;
    }
    void add(int x, int y, int patch, double v) { key.push_back({{x, y, patch}}); d.push_back(v); }
    void clear() { key.clear(); d.clear(); }
  };
  /// `rims`: the distances of the midpoints of the edges opposite v, which do not move with v
  /// (kept over a perturbation's trials)
  double boundary_faces_deviation(int v, const Point& p, Midpoint_distances* rims = nullptr) const;
  /// `current`: a cache of the deviation at v's own position (negative: not yet known); `at_p`:
  /// the deviation at p, computed on the way; `rims` as boundary_faces_deviation()
  bool boundary_faces_within_tolerance(int v, const Point& p, double* current = nullptr, double* at_p = nullptr,
                                       Midpoint_distances* rims = nullptr) const;
  bool remove_boundary_sliver(int t);
  void sliver_pass(double bound, bool with_perturbation = true, int rounds = -1);
  void radius_edge_pass();

  const Tet_statistics& tet_statistics() const { return m_tstats; }

private:
  using Base::m_opt;
  using Base::m_stats;
  using Base::m_timer;
  Tet_mesh_3& m_mesh;
  const Volume_boundary_3& m_b;
  Tet_options m_to;
  Field m_field;
  double m_floor = 0., m_tol = 0.;
  std::mt19937 m_rng;
  std::vector<int> m_moved, m_nbrs, m_tmp, m_ring, m_ring_tets;
  std::vector<Star_simplex<3>> m_star;
  mutable std::size_t m_star_worst = 0; // star_min_dihedral: where the last minimum was
  mutable Midpoint_distances m_spokes;  // boundary_faces_deviation: the midpoints of v's edges
  std::vector<Tet> m_new, m_old;
  std::vector<char> m_in_stack;
  std::vector<char> m_error_changed; // per vertex: moved or re-linked since the last error scan
  // the flips that failed, with the change stamp of the mesh then (Tet_mesh_3::changed_since):
  // an edge or face is tried again only once one of its vertices changed, or the criterion did
  Flat_stamp_map<std::uint64_t, Mixed_uint64_hash> m_tried_edges;
  Flat_stamp_map<Tet_face_key, Tet_face_hash> m_tried_faces;
  int m_tried_criterion = -1;
  double m_tried_floor = 0.;
  Ring_triangulation_dp m_dp;
  Tet_statistics m_tstats;
};

/// the post-passes after the outer loop: slivers, then the worst tetrahedra, then the radius-edge
/// pass (departures from the paper after its sliver pass, see the manual)
template <typename MetricField>
void Tet_optimizer_3<MetricField>::post_passes()
{
  // the error control once more, until it splits nothing (the outer loop may have stopped
  // refining with faces beyond the tolerance); a face whose splits are refused stays beyond it
  // (see the manual); the post-passes take no face beyond it
  for(int round = 0; round < 8 && !time_is_up() && error_split_pass() > 0; ++round) {
    std::vector<int> st;
    for(int v = 0; v < int(m_error_changed.size()); ++v)
      if(m_error_changed[v] && m_mesh.vertex_alive[v]) for(int t : m_mesh.inc[v]) st.push_back(t);
    if(!st.empty()) flip_pass(ENERGY, st);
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
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#include <CGAL/LCT/internal/Tet_optimizer_3/flips.h>
#include <CGAL/LCT/internal/Tet_optimizer_3/edge_removal.h>
#include <CGAL/LCT/internal/Tet_optimizer_3/split_collapse.h>
#include <CGAL/LCT/internal/Tet_optimizer_3/slivers.h>

#endif // CGAL_LCT_INTERNAL_TET_OPTIMIZER_3_H
