// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_TETGEN_INTERFACE_H
#define CGAL_LCT_INTERNAL_TETGEN_INTERFACE_H

// TetGen 1.5 (Debian libtet1.5-dev; link with -ltet): constrained Delaunay tetrahedralisation of
// a closed triangle surface with its vertices only on the boundary (switch Y: no Steiner point on
// the boundary), the initial mesh of the paper's volume pipeline (Section 4); and of a piecewise
// linear complex with holes (the cells outside a domain, internal/Domain_complement_3.h).

#ifndef TETLIBRARY
#define TETLIBRARY
#endif
#include <tetgen.h>

#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/internal/core.h>

#include <array>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// Tetrahedralises the piecewise linear complex (points, polygonal facets) with TetGen's switches
/// `switches` (with p), removing the regions of the hole points `holes`. The first points.size()
/// output points are the input points; TetGen may add Steiner points after them. Output
/// tetrahedra are positively oriented.
/// \throws Invalid_input_error when TetGen fails (for example on self-intersecting facets)
inline void tetgen_tetrahedralize_plc(const std::vector<Vec<3>>& points, const std::vector<std::vector<int>>& facets,
                                      const std::vector<Vec<3>>& holes, const std::string& switches,
                                      std::vector<Vec<3>>& out_points, std::vector<std::array<int, 4>>& out_tets)
{
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = int(points.size());
  in.pointlist = new REAL[3 * points.size()];
  for(std::size_t i = 0; i < points.size(); ++i)
    for(int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = points[i][k];
  in.numberoffacets = int(facets.size());
  in.facetlist = new tetgenio::facet[facets.size()];
  in.facetmarkerlist = new int[facets.size()];
  for(std::size_t f = 0; f < facets.size(); ++f) {
    tetgenio::facet& fa = in.facetlist[f];
    tetgenio::init(&fa);
    fa.numberofpolygons = 1;
    fa.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&fa.polygonlist[0]);
    fa.polygonlist[0].numberofvertices = int(facets[f].size());
    fa.polygonlist[0].vertexlist = new int[facets[f].size()];
    for(std::size_t k = 0; k < facets[f].size(); ++k) fa.polygonlist[0].vertexlist[k] = facets[f][k];
    in.facetmarkerlist[f] = 1;
  }
  if(!holes.empty()) {
    in.numberofholes = int(holes.size());
    in.holelist = new REAL[3 * holes.size()];
    for(std::size_t i = 0; i < holes.size(); ++i)
      for(int k = 0; k < 3; ++k) in.holelist[3 * i + k] = holes[i][k];
  }
  std::vector<char> buf(switches.begin(), switches.end());
  buf.push_back('\0');
  try {
    tetrahedralize(buf.data(), &in, &out);
  } catch(int code) {
    throw Invalid_input_error("TetGen could not tetrahedralise the boundary surface (error code " + std::to_string(code) +
                              (code == 3 ? ": the surface self-intersects" : code == 1 ? ": out of memory" : "") + ")");
  }
  if(out.numberoftetrahedra <= 0) throw Invalid_input_error("TetGen produced no tetrahedron: empty domain");
  out_points.resize(out.numberofpoints);
  for(int i = 0; i < out.numberofpoints; ++i)
    out_points[i] = Vec<3>(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  for(std::size_t i = 0; i < points.size() && i < out_points.size(); ++i)
    if((out_points[i] - points[i]).norm() > 0)
      throw Invalid_input_error("TetGen renumbered the input points (duplicate vertices in the surface?)");
  out_tets.resize(out.numberoftetrahedra);
  for(int t = 0; t < out.numberoftetrahedra; ++t) {
    std::array<int, 4> T;
    for(int k = 0; k < 4; ++k) T[k] = out.tetrahedronlist[out.numberofcorners * t + k] - out.firstnumber;
    if(signed_volume<3>({{out_points[T[0]], out_points[T[1]], out_points[T[2]], out_points[T[3]]}}) < 0) std::swap(T[2], T[3]);
    out_tets[t] = T;
  }
}

/// Tetrahedralises the closed surface (points, faces) with switches pYQ (boundary kept as is), or,
/// when `extra_switches` is given, pQ + extra_switches (TetGen's own quality meshing, boundary
/// Steiner points allowed: the benchmark peer). The first points.size() output points are the
/// input points; TetGen may add Steiner points after them. Output tetrahedra are positively
/// oriented.
/// \throws Invalid_input_error when TetGen fails (for example on a self-intersecting surface)
inline void tetgen_tetrahedralize_surface(const std::vector<Vec<3>>& points, const std::vector<std::array<int, 3>>& faces,
                                          std::vector<Vec<3>>& out_points, std::vector<std::array<int, 4>>& out_tets,
                                          const std::string& extra_switches = "")
{
  std::vector<std::vector<int>> facets;
  facets.reserve(faces.size());
  for(const auto& f : faces) facets.push_back({f[0], f[1], f[2]});
  const std::string sw = (extra_switches.empty() ? std::string("pYQ") : std::string("pQ")) + extra_switches;
  tetgen_tetrahedralize_plc(points, facets, {}, sw, out_points, out_tets);
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_TETGEN_INTERFACE_H
