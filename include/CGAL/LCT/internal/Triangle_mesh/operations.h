// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TRIANGLE_MESH_OPERATIONS_H
#define CGAL_LCT_INTERNAL_TRIANGLE_MESH_OPERATIONS_H

// Triangle_mesh: the topological operations (edge flip, edge and face splits, edge collapse with
// its link condition). Included by Triangle_mesh.h.

#include <CGAL/LCT/internal/Triangle_mesh.h>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

template <int N>
bool Triangle_mesh<N>::flip_is_topologically_valid(int t, int i) const
{
  const int t2 = n[t][i];
  if(t2 < 0 || eseg[t][i] >= 0) return false;
  const int i2 = neighbor_index(t2, t);
  const int a = v[t][i], d = v[t2][i2];
  if(a == d) return false;
  // the new edge a-d must not already exist
  star(a, m_scratch);
  for(int tt : m_scratch) for(int k = 0; k < 3; ++k) if(v[tt][k] == d) return false;
  return true;
}

template <int N>
void Triangle_mesh<N>::flip(int t, int i)
{
  const int t2 = n[t][i];
  const int i2 = neighbor_index(t2, t);
  const int a = v[t][i], b = v[t][next3(i)], c = v[t][prev3(i)];
  const int d = v[t2][i2];
  // outer neighbours and constraint flags
  const int n_ab = n[t][prev3(i)], s_ab = eseg[t][prev3(i)];   // edge a-b opposite c
  const int n_ca = n[t][next3(i)], s_ca = eseg[t][next3(i)];   // edge c-a opposite b
  const int ic2 = index_in(t2, c), ib2 = index_in(t2, b);
  const int n_bd = n[t2][ic2], s_bd = eseg[t2][ic2];   // edge b-d opposite c
  const int n_dc = n[t2][ib2], s_dc = eseg[t2][ib2];   // edge d-c opposite b
  // new t = (a, b, d): opposite a: (b,d); opposite b: (d,a) = shared; opposite d: (a,b)
  v[t] = {{a, b, d}};
  // new t2 = (d, c, a): opposite d: (c,a); opposite c: (a,d) = shared; opposite a: (d,c)
  v[t2] = {{d, c, a}};
  n[t] = {{n_bd, t2, n_ab}}; eseg[t] = {{s_bd, -1, s_ab}};
  n[t2] = {{n_ca, t, n_dc}}; eseg[t2] = {{s_ca, -1, s_dc}};
  fix_back_link(n_bd, t2, t);
  fix_back_link(n_ca, t, t2);
  vtri[a] = t; vtri[b] = t; vtri[d] = t; vtri[c] = t2;
  log_flip(t, t2);
}

template <int N>
int Triangle_mesh<N>::split_edge(int t, int i, const Point& p, const Tensor& M)
{
  cells_reset = true;
  const int t2 = n[t][i];
  const int s = eseg[t][i];
  const int a = v[t][i], b = v[t][next3(i)], c = v[t][prev3(i)];
  const int n_ab = n[t][prev3(i)], s_ab = eseg[t][prev3(i)];
  const int n_ca = n[t][next3(i)], s_ca = eseg[t][next3(i)];
  const int m = add_vertex(p, M, s >= 0 ? SEGMENT_VERTEX : FREE_VERTEX, s);
  v[t] = {{a, b, m}};
  const int tn = add_triangle(a, m, c, ref[t]);
  int t2n = -1, d = -1, n_dc = -1, s_dc = -1, n_bd = -1, s_bd = -1;
  if(t2 >= 0) {
    const int i2 = neighbor_index(t2, t);
    d = v[t2][i2];
    const int ib2 = index_in(t2, b), ic2 = index_in(t2, c);
    n_dc = n[t2][ib2]; s_dc = eseg[t2][ib2];
    n_bd = n[t2][ic2]; s_bd = eseg[t2][ic2];
    v[t2] = {{d, c, m}};
    t2n = add_triangle(d, m, b, ref[t2]);
  }
  n[t] = {{t2n, tn, n_ab}};   eseg[t] = {{s, -1, s_ab}};
  n[tn] = {{t2, n_ca, t}};    eseg[tn] = {{s, s_ca, -1}};
  fix_back_link(n_ca, t, tn);
  if(t2 >= 0) {
    n[t2] = {{tn, t2n, n_dc}};  eseg[t2] = {{s, -1, s_dc}};
    n[t2n] = {{t, n_bd, t2}};   eseg[t2n] = {{s, s_bd, -1}};
    fix_back_link(n_bd, t2, t2n);
    vtri[d] = t2; vtri[c] = t2; vtri[b] = t2n;
  } else {
    vtri[c] = tn;
  }
  vtri[a] = t; vtri[m] = t; if(t2 < 0) vtri[b] = t;
  return m;
}

template <int N>
int Triangle_mesh<N>::split_face(int t, const Point& p, const Tensor& M)
{
  cells_reset = true;
  const int a = v[t][0], b = v[t][1], c = v[t][2];
  const int n0 = n[t][0], n1 = n[t][1], n2 = n[t][2];
  const int s0 = eseg[t][0], s1 = eseg[t][1], s2 = eseg[t][2];
  const int m = add_vertex(p, M, FREE_VERTEX, -1);
  v[t] = {{a, b, m}};
  const int t1 = add_triangle(b, c, m, ref[t]);
  const int t2 = add_triangle(c, a, m, ref[t]);
  n[t] = {{t1, t2, n2}};  eseg[t] = {{-1, -1, s2}};
  n[t1] = {{t2, t, n0}};  eseg[t1] = {{-1, -1, s0}};
  n[t2] = {{t, t1, n1}};  eseg[t2] = {{-1, -1, s1}};
  fix_back_link(n0, t, t1);
  fix_back_link(n1, t, t2);
  vtri[a] = t; vtri[b] = t; vtri[m] = t; vtri[c] = t1;
  return m;
}

template <int N>
bool Triangle_mesh<N>::collapse_is_topologically_valid(int a, int b, std::vector<int>& sbuf,
                                                       std::vector<int>& na, std::vector<int>& nb) const
{
  neighbors(a, sbuf, na);
  neighbors(b, sbuf, nb);
  int apexes = 0;
  star(a, sbuf);
  bool has_edge = false;
  for(int t : sbuf) if(index_in(t, b) >= 0) { has_edge = true; ++apexes; }
  if(!has_edge) return false;
  int common = 0;
  for(int x : na) if(std::find(nb.begin(), nb.end(), x) != nb.end()) ++common;
  if(common != apexes) return false;
  // an interior edge joining two boundary vertices would pinch the domain
  const bool a_open = !star(a, sbuf);
  const bool b_open = !star(b, sbuf);
  if(a_open && b_open && apexes == 2) return false;
  // some triangle must survive
  std::size_t remaining = 0;
  star(a, sbuf);
  remaining += sbuf.size();
  star(b, sbuf);
  remaining += sbuf.size();
  if(remaining <= std::size_t(2 * apexes)) return false;
  return true;
}

template <int N>
void Triangle_mesh<N>::fix_back_link(int nb, int old_t, int new_t)
{
  if(nb < 0) return;
  for(int k = 0; k < 3; ++k) if(n[nb][k] == old_t) { n[nb][k] = new_t; return; }
}

template <int N>
void Triangle_mesh<N>::collapse(int a, int b, const Point& target, const Tensor& M)
{
  cells_reset = true;
  std::vector<int> s;
  star(a, s);
  // triangles containing both a and b die; their outer neighbours across the edges opposite a and
  // opposite b are linked together
  for(int t : s) {
    const int ia = index_in(t, a);
    const int ib = index_in(t, b);
    if(ib < 0) continue;
    const int ic = 3 - ia - ib;
    const int na = n[t][ia], sa = eseg[t][ia]; // edge (b, c) opposite a
    const int nb = n[t][ib], sb = eseg[t][ib]; // edge (a, c) opposite b
    const int c = v[t][ic];
    // after the collapse edge (a,c) becomes (b,c): link na and nb
    const int ka = na >= 0 ? neighbor_index(na, t) : -1;
    const int kb = nb >= 0 ? neighbor_index(nb, t) : -1;
    if(na >= 0) { n[na][ka] = nb; }
    if(nb >= 0) { n[nb][kb] = na; }
    // keep a constraint flag if either edge was constrained
    const int sc = sa >= 0 ? sa : sb;
    if(na >= 0) eseg[na][ka] = sc;
    if(nb >= 0) eseg[nb][kb] = sc;
    vtri[c] = na >= 0 ? na : nb;
    kill_triangle(t);
  }
  for(int t : s) {
    if(!alive[t]) continue;
    const int ia = index_in(t, a);
    v[t][ia] = b;
    vtri[b] = t;
  }
  point[b] = target;
  tensor[b] = M;
  kill_vertex(a);
  // repair vtri of vertices whose recorded triangle died
  for(int t : s) {
    if(!alive[t]) continue;
    for(int k = 0; k < 3; ++k) vtri[v[t][k]] = t;
  }
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TRIANGLE_MESH_OPERATIONS_H
