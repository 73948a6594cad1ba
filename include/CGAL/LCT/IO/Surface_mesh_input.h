// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_IO_SURFACE_MESH_INPUT_H
#define CGAL_LCT_IO_SURFACE_MESH_INPUT_H

#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/LCT/IO/Gmsh.h>
#include <CGAL/LCT/Curvature_metric_field_3.h>
#include <CGAL/LCT/internal/Surface_domain.h>
#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/IO/Polygon_soup.h>

#include <array>
#include <fstream>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {
namespace IO {

/*!
  \ingroup PkgLCTIO
  Reads a triangle surface (OFF, OBJ, PLY, STL through the package's readers `read_polygon_soup()`,
  or the Triangles of a Medit `.mesh` or a Gmsh `.msh`) into a `Surface_mesh`-like mesh `m` (with
  `clear()`, `add_vertex`, `add_face`, `is_isolated`, `remove_vertex`, `collect_garbage`). The
  soup is validated before the conversion: non-triangle faces, indices out of range, repeated
  vertices, degenerate faces, non-manifold edges or vertices and inconsistent orientation throw
  `Invalid_input_error` naming the file and the element. Isolated vertices are dropped.
*/
template <typename SurfaceMesh>
void read_triangle_surface(const std::string& file, SurfaceMesh& m)
{
  typedef typename SurfaceMesh::Point Point_3;
  std::vector<Eigen::Vector3d> p;
  std::vector<std::array<int, 3>> f;
  {
    std::ifstream test(file);
    if(!test) throw Invalid_input_error("cannot open " + file);
  }
  const std::string low = internal::medit_lower(file);
  if((low.size() >= 5 && low.compare(low.size() - 5, 5, ".mesh") == 0) || is_gmsh_file_name(file)) {
    const Medit_mesh mm = read_mesh_file(file);
    for(const auto& v : mm.vertices) p.emplace_back(v[0], v[1], v[2]);
    f = mm.triangles;
  } else {
    const Polygon_soup soup = read_polygon_soup(file);
    if(soup.points.empty()) throw Invalid_input_error(file + ": no vertex");
    const auto& polys = soup.faces;
    for(const auto& q : soup.points) p.emplace_back(q[0], q[1], q[2]);
    for(std::size_t i = 0; i < polys.size(); ++i) {
      if(polys[i].size() != 3)
        throw Invalid_input_error(file + ": face " + std::to_string(i) + " has " + std::to_string(polys[i].size()) +
                                  " vertices (triangles only)");
      f.push_back({{int(polys[i][0]), int(polys[i][1]), int(polys[i][2])}});
    }
  }
  try {
    LCT::internal::Triangle_mesh<3> check;
    LCT::internal::build_surface_mesh(p, f, {}, {}, check);
  } catch(const Invalid_input_error& e) {
    throw Invalid_input_error(file + ": " + e.what());
  }
  m.clear();
  std::vector<typename SurfaceMesh::Vertex_index> vid;
  for(const auto& x : p) vid.push_back(m.add_vertex(Point_3(x[0], x[1], x[2])));
  for(const auto& t : f)
    if(m.add_face(vid[t[0]], vid[t[1]], vid[t[2]]) == SurfaceMesh::null_face())
      throw Invalid_input_error(file + ": the faces do not form an oriented 2-manifold");
  for(auto v : vid)
    if(m.is_isolated(v)) m.remove_vertex(v);
  m.collect_garbage();
}

/*!
  \ingroup PkgLCTIO
  Marks in `ecm` the edges of `m` that `anisotropic_remeshing()` would detect as features by
  itself: normals differing by at least `angle_deg` degrees (free-hanging chains of fewer than 5
  such edges dropped) and border edges. Returns the number of marked edges.
*/
template <typename SurfaceMesh, typename EdgeMap>
std::size_t mark_feature_edges(const SurfaceMesh& m, EdgeMap& ecm, double angle_deg = 60.)
{
  std::vector<Eigen::Vector3d> p;
  std::vector<std::array<int, 3>> f;
  Curvature_metric_field_3::to_arrays(m, p, f);
  std::size_t n = 0;
  for(const auto& e : LCT::internal::detect_feature_edges(p, f, angle_deg)) {
    const auto h = m.halfedge(typename SurfaceMesh::Vertex_index(e.first), typename SurfaceMesh::Vertex_index(e.second));
    if(h != SurfaceMesh::null_halfedge()) { put(ecm, m.edge(h), true); ++n; }
  }
  return n;
}

} // namespace IO
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_IO_SURFACE_MESH_INPUT_H
