// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_SELF_INTERSECTION_CHECK_H
#define CGAL_LCT_INTERNAL_SELF_INTERSECTION_CHECK_H

// Refusing a self-intersecting surface with the faces named: the count of intersecting face
// pairs and the first few, numbered in the order of faces(pm) (a surface read from a file: the
// file's face order).

#include <CGAL/LCT/Exceptions.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <iterator>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// throws Invalid_input_error("<what> self-intersects: N pairs of faces intersect (faces a and b, ...)")
template <typename PolygonMesh>
void check_no_self_intersection(const PolygonMesh& pm, const std::string& what)
{
  if(!Polygon_mesh_processing::does_self_intersect(pm)) return;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor fd;
  std::vector<std::pair<fd, fd>> pairs;
  Polygon_mesh_processing::self_intersections(pm, std::back_inserter(pairs));
  std::map<fd, std::size_t> index;
  for(fd f : faces(pm)) index.emplace(f, index.size());
  std::vector<std::pair<std::size_t, std::size_t>> named;
  for(const auto& p : pairs) {
    const std::size_t a = index[p.first], b = index[p.second];
    named.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(named.begin(), named.end());
  std::string list;
  for(std::size_t i = 0; i < named.size() && i < 5; ++i)
    list += (i ? ", " : "") + std::to_string(named[i].first) + " and " + std::to_string(named[i].second);
  if(named.size() > 5) list += ", ...";
  throw Invalid_input_error(what + " self-intersects: " + std::to_string(named.size()) +
                            (named.size() == 1 ? " pair" : " pairs") + " of faces intersect (faces " + list +
                            "; faces numbered from 0 in the input's order)");
}

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_SELF_INTERSECTION_CHECK_H
