// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_IO_SURFACE_RENDER_H
#define CGAL_LCT_IO_SURFACE_RENDER_H

#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/IO/SVG.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {
namespace IO {

/*!
  \ingroup PkgLCTIO
  Options of `write_surface_svg()` and `write_surface_png()`.
  The colour of a triangle is the ramp of `write_svg_chi()` (blue -> cyan -> yellow -> red) at
  t = clamp((value - value_min) / (value_max - value_min), 0, 1), multiplied by the flat Lambert
  shading ambient + (1 - ambient) * cos(angle between the face normal and the view direction)
  of a headlight. NaN values are grey.
*/
struct Surface_render_options
{
  /// direction from the object towards the (orthographic) camera; need not be unit
  Eigen::Vector3d view = Eigen::Vector3d(1.0, 0.7, 1.3);
  /// up direction of the picture; when (nearly) parallel to `view`, Y (then X) is used
  Eigen::Vector3d up = Eigen::Vector3d(0.0, 0.0, 1.0);
  double width_px = 1000;
  double value_min = 0.0; ///< value drawn blue (and everything below)
  double value_max = 1.0; ///< value drawn red (and everything above); must be > value_min
  std::string title;      ///< written above the colour bar
  bool draw_legend = true;
  double stroke_px = 0.15;     ///< width of the mesh edges; 0 draws none (faces outlined in their own colour)
  double stroke_opacity = 0.6; ///< opacity of the mesh edges
  double ambient = 0.25;       ///< shading of a face seen edge-on, in [0, 1]
  /// edges (pairs of vertex indices) drawn in `feature_colour` when they are an edge of a
  /// front-facing triangle, in the painter's order right after the later of their front-facing
  /// triangles (so nearer parts of the surface hide them)
  std::vector<std::pair<int, int>> feature_edges;
  std::string feature_colour = "#ff00ff";
  double feature_stroke_px = 1.5;
};

namespace internal {

// fixed-point with at most 1 decimal (svg_num of SVG.h)
inline std::string render_num(double x) { return svg_num(x, 1); }

inline std::string render_g3(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  std::string r(buf);
  for(char& c : r)
    if(c == ',')
      c = '.'; // a locale with decimal comma
  return r;
}

inline bool render_finite(const Eigen::Vector3d& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

} // namespace internal

/*!
  \ingroup PkgLCTIO
  Writes an SVG picture of a triangle surface mesh: orthographic projection along `opt.view`,
  back faces culled (the faces must be consistently oriented with outward normals: a face is
  drawn when \f$ ((b - a) \times (c - a)) \cdot \mathit{view} > 0 \f$), the others painted back to front by the depth of
  their centroid, each filled with the colour of `face_values[i]` (see `Surface_render_options`)
  times a flat headlight shading, with thin dark edges, optional feature edges and a
  legend (colour bar, `opt.title`, value range). The picture is `opt.width_px` wide and fitted to
  the projected bounding box of the vertices of the faces. Coordinates are written with 1 decimal.
  \throws Invalid_input_error on no points or no faces, `face_values.size() != faces.size()`, a
  vertex index out of range (faces or feature edges), a non-finite vertex coordinate, a zero or
  non-finite view direction, or `!(value_min < value_max)`.
  \throws File_format_error(filename, 0, ...) (an `Invalid_input_error`) when the file cannot be
  written.
*/
inline void write_surface_svg(const std::string& filename,
                              const std::vector<Eigen::Vector3d>& points,
                              const std::vector<std::array<int, 3>>& faces,
                              const std::vector<double>& face_values,
                              const Surface_render_options& opt = {})
{
  using internal::render_num;
  const std::string fn = "write_surface_svg: ";
  if(points.empty())
    throw Invalid_input_error(fn + "no points");
  if(faces.empty())
    throw Invalid_input_error(fn + "no faces");
  if(face_values.size() != faces.size())
    throw Invalid_input_error(fn + std::to_string(face_values.size()) + " face values for " +
                              std::to_string(faces.size()) + " faces");
  const std::size_t np = points.size();
  for(std::size_t i = 0; i < faces.size(); ++i)
    for(int v : faces[i]) {
      if(v < 0 || static_cast<std::size_t>(v) >= np)
        throw Invalid_input_error(fn + "face " + std::to_string(i) + " has vertex index " + std::to_string(v) +
                                  " out of range (" + std::to_string(np) + " points)");
      if(!internal::render_finite(points[static_cast<std::size_t>(v)]))
        throw Invalid_input_error(fn + "vertex " + std::to_string(v) + " of face " + std::to_string(i) +
                                  " has a non-finite coordinate");
    }
  for(std::size_t i = 0; i < opt.feature_edges.size(); ++i)
    for(int v : {opt.feature_edges[i].first, opt.feature_edges[i].second})
      if(v < 0 || static_cast<std::size_t>(v) >= np)
        throw Invalid_input_error(fn + "feature edge " + std::to_string(i) + " has vertex index " +
                                  std::to_string(v) + " out of range (" + std::to_string(np) + " points)");
  if(!(opt.value_min < opt.value_max) || !std::isfinite(opt.value_min) || !std::isfinite(opt.value_max))
    throw Invalid_input_error(fn + "value range [" + internal::render_g3(opt.value_min) + ", " +
                              internal::render_g3(opt.value_max) + "] is empty or not finite");
  if(!internal::render_finite(opt.view) || !(opt.view.norm() > 0))
    throw Invalid_input_error(fn + "view direction is zero or not finite");

  // camera frame: d towards the camera, (r, u) the picture axes, r = u x d
  const Eigen::Vector3d d = opt.view.normalized();
  Eigen::Vector3d r = Eigen::Vector3d(0, 1, 0).cross(d); // replaced below unless up is unusable
  {
    const Eigen::Vector3d candidates[3] = {opt.up, Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0)};
    for(const Eigen::Vector3d& c : candidates) {
      if(!internal::render_finite(c) || !(c.norm() > 0))
        continue;
      r = c.normalized().cross(d);
      if(r.norm() > 1e-6)
        break;
    }
    r.normalize();
  }
  const Eigen::Vector3d u = d.cross(r);

  // projected bounding box of the face vertices
  std::vector<char> used(np, 0);
  for(const auto& f : faces)
    for(int v : f)
      used[static_cast<std::size_t>(v)] = 1;
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin;
  double xmax = -xmin, ymax = -xmin;
  std::vector<std::array<double, 2>> proj(np, std::array<double, 2>{{0.0, 0.0}});
  for(std::size_t i = 0; i < np; ++i) {
    if(!used[i])
      continue;
    proj[i] = {{points[i].dot(r), points[i].dot(u)}};
    xmin = std::min(xmin, proj[i][0]);
    xmax = std::max(xmax, proj[i][0]);
    ymin = std::min(ymin, proj[i][1]);
    ymax = std::max(ymax, proj[i][1]);
  }
  double bw = xmax - xmin, bh = ymax - ymin;
  if(!(bw > 0) && !(bh > 0)) {
    bw = bh = 1;
    xmin -= 0.5;
    ymin -= 0.5;
    ymax += 0.5;
  } else if(!(bw > 0)) {
    bw = bh;
    xmin -= 0.5 * bw;
  } else if(!(bh > 0)) {
    bh = bw;
    ymin -= 0.5 * bh;
    ymax += 0.5 * bh;
  }

  const double W = (opt.width_px >= 50 && std::isfinite(opt.width_px)) ? opt.width_px : 1000.0;
  const double margin = std::max(8.0, 0.03 * W);
  const double font = std::max(9.0, std::min(16.0, 0.016 * W));
  const double legend_h = opt.draw_legend ? (opt.title.empty() ? 0.0 : 1.6 * font) + 4.2 * font + 8.0 : 0.0;
  // fit the width; a very tall picture is limited to twice the width
  const double scale = std::min((W - 2 * margin) / bw, (2 * W - 2 * margin) / bh);
  const double draw_w = bw * scale, draw_h = bh * scale;
  const double x0 = 0.5 * (W - draw_w);
  const double y0 = margin;
  const double H = y0 + draw_h + margin + legend_h;
  auto px = [&](std::size_t v) { return render_num(x0 + (proj[v][0] - xmin) * scale); };
  auto py = [&](std::size_t v) { return render_num(y0 + (ymax - proj[v][1]) * scale); }; // picture y down

  // front-facing faces, their shading and depth
  struct Front
  {
    std::size_t face;
    double depth;
    double cosine;
  };
  std::vector<Front> front;
  front.reserve(faces.size());
  for(std::size_t i = 0; i < faces.size(); ++i) {
    const auto& f = faces[i];
    const Eigen::Vector3d& a = points[static_cast<std::size_t>(f[0])];
    const Eigen::Vector3d& b = points[static_cast<std::size_t>(f[1])];
    const Eigen::Vector3d& c = points[static_cast<std::size_t>(f[2])];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double nd = n.dot(d);
    if(!(nd > 0))
      continue; // back-facing, edge-on or degenerate
    front.push_back({i, (a + b + c).dot(d) / 3.0, std::min(1.0, nd / n.norm())});
  }
  std::stable_sort(front.begin(), front.end(),
                   [](const Front& p, const Front& q) { return p.depth < q.depth; }); // far first

  std::ofstream out(filename, std::ios::out | std::ios::trunc);
  if(!out)
    throw File_format_error(filename, 0, "cannot open for writing");

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << render_num(W) << "\" height=\""
      << render_num(H) << "\" viewBox=\"0 0 " << render_num(W) << ' ' << render_num(H) << "\">\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << render_num(W) << "\" height=\"" << render_num(H)
      << "\" fill=\"#ffffff\"/>\n";

  const double stroke = (opt.stroke_px >= 0 && std::isfinite(opt.stroke_px)) ? opt.stroke_px : 0.15;
  const double opacity =
    (opt.stroke_opacity >= 0 && opt.stroke_opacity <= 1) ? opt.stroke_opacity : 0.6;
  const double ambient = (opt.ambient >= 0 && opt.ambient <= 1) ? opt.ambient : 0.25;
  const double vrange = opt.value_max - opt.value_min;
  // feature edges: each is drawn right after the later of its front-facing triangles in the
  // painter's order, so that nearer triangles paint over it (occlusion as good as the faces')
  std::vector<std::vector<std::size_t>> features_after(front.size());
  if(!opt.feature_edges.empty() && !front.empty()) {
    std::vector<std::pair<std::pair<int, int>, std::size_t>> front_edges; // edge -> draw position
    front_edges.reserve(3 * front.size());
    for(std::size_t k = 0; k < front.size(); ++k) {
      const auto& f = faces[front[k].face];
      for(int j = 0; j < 3; ++j) {
        const int a = f[static_cast<std::size_t>(j)], b = f[static_cast<std::size_t>((j + 1) % 3)];
        front_edges.push_back({{std::min(a, b), std::max(a, b)}, k});
      }
    }
    std::sort(front_edges.begin(), front_edges.end());
    for(std::size_t i = 0; i < opt.feature_edges.size(); ++i) {
      const auto& e = opt.feature_edges[i];
      const std::pair<int, int> key(std::min(e.first, e.second), std::max(e.first, e.second));
      const auto past = std::upper_bound(front_edges.begin(), front_edges.end(),
                                         std::make_pair(key, std::numeric_limits<std::size_t>::max()));
      if(past != front_edges.begin() && std::prev(past)->first == key)
        features_after[std::prev(past)->second].push_back(i); // the last position of this edge
    }
  }
  const double fw =
    (opt.feature_stroke_px > 0 && std::isfinite(opt.feature_stroke_px)) ? opt.feature_stroke_px : 1.5;
  const std::string feature_style = "\" fill=\"none\" stroke=\"" + internal::svg_escape(opt.feature_colour) +
                                    "\" stroke-width=\"" + internal::svg_num(fw) +
                                    "\" stroke-opacity=\"1\" stroke-linecap=\"round\"/>\n";

  // with no mesh edges, each face is outlined in its own colour to hide anti-aliasing seams
  const bool seams = !(stroke > 0);
  if(seams)
    out << "<g id=\"surface\" stroke-width=\"0.5\" stroke-linejoin=\"round\">\n";
  else
    out << "<g id=\"surface\" stroke=\"#202020\" stroke-width=\"" << internal::svg_num(std::max(0.01, stroke))
        << "\" stroke-opacity=\"" << internal::svg_num(opacity) << "\" stroke-linejoin=\"round\">\n";
  for(std::size_t k = 0; k < front.size(); ++k) {
    const Front& fr = front[k];
    const auto& f = faces[fr.face];
    const double val = face_values[fr.face];
    std::array<int, 3> col;
    if(std::isnan(val))
      col = {{128, 128, 128}};
    else
      col = internal::svg_ramp((val - opt.value_min) / vrange);
    const double shade = ambient + (1 - ambient) * fr.cosine;
    for(int& c : col)
      c = static_cast<int>(std::lround(c * shade));
    const std::string hex = internal::svg_hex(col);
    out << "<polygon points=\"";
    for(int j = 0; j < 3; ++j) {
      const std::size_t v = static_cast<std::size_t>(f[static_cast<std::size_t>(j)]);
      out << (j ? " " : "") << px(v) << ',' << py(v);
    }
    out << "\" fill=\"" << hex;
    if(seams)
      out << "\" stroke=\"" << hex;
    out << "\"/>\n";
    if(!features_after[k].empty()) {
      out << "<path d=\"";
      for(std::size_t i : features_after[k]) {
        const std::size_t a = static_cast<std::size_t>(opt.feature_edges[i].first);
        const std::size_t b = static_cast<std::size_t>(opt.feature_edges[i].second);
        out << 'M' << px(a) << ',' << py(a) << 'L' << px(b) << ',' << py(b);
      }
      out << feature_style;
    }
  }
  out << "</g>\n";

  if(opt.draw_legend) {
    const double lx = std::max(margin, 0.2 * W), lw = W - 2 * lx;
    double ly = y0 + draw_h + margin;
    out << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"" << render_num(font) << "\" fill=\"#000000\">\n";
    if(!opt.title.empty()) {
      ly += 1.1 * font;
      out << "<text x=\"" << render_num(0.5 * W) << "\" y=\"" << render_num(ly) << "\" text-anchor=\"middle\">"
          << internal::svg_escape(opt.title) << "</text>\n";
      ly += 0.5 * font;
    }
    const double lh = 1.2 * font;
    out << "<defs><linearGradient id=\"surface_ramp\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\">";
    for(int k = 0; k <= 3; ++k) // the ramp is linear between t = 0, 1/3, 2/3, 1
      out << "<stop offset=\"" << internal::svg_num(k * 100.0 / 3.0) << "%\" stop-color=\""
          << internal::svg_hex(internal::svg_ramp(k / 3.0)) << "\"/>";
    out << "</linearGradient></defs>\n"
        << "<rect x=\"" << render_num(lx) << "\" y=\"" << render_num(ly) << "\" width=\"" << render_num(lw)
        << "\" height=\"" << render_num(lh) << "\" fill=\"url(#surface_ramp)\" stroke=\"#202020\" "
        << "stroke-width=\"0.5\"/>\n";
    for(int q = 0; q <= 2; ++q) {
      const double x = lx + lw * q / 2.0;
      const double value = opt.value_min + vrange * q / 2.0;
      std::string lab = internal::render_g3(value);
      if(q == 0)
        lab = "\xe2\x89\xa4" + lab; // <= (clipped)
      else if(q == 2)
        lab = "\xe2\x89\xa5" + lab; // >= (clipped)
      out << "<line x1=\"" << render_num(x) << "\" y1=\"" << render_num(ly + lh) << "\" x2=\"" << render_num(x)
          << "\" y2=\"" << render_num(ly + lh + 0.4 * font) << "\" stroke=\"#202020\" stroke-width=\"0.8\"/>\n"
          << "<text x=\"" << render_num(x) << "\" y=\"" << render_num(ly + lh + 1.4 * font)
          << "\" text-anchor=\"middle\">" << lab << "</text>\n";
    }
    double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
    std::size_t n_nan = 0;
    for(double v : face_values) {
      if(std::isnan(v)) {
        ++n_nan;
        continue;
      }
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
    }
    std::string stats = std::to_string(faces.size()) + " triangles (" + std::to_string(front.size()) + " drawn)";
    if(vmin <= vmax)
      stats += ", values in [" + internal::render_g3(vmin) + ", " + internal::render_g3(vmax) + "]";
    if(n_nan > 0)
      stats += ", " + std::to_string(n_nan) + " undefined (grey)";
    out << "<text x=\"" << render_num(0.5 * W) << "\" y=\"" << render_num(ly + lh + 2.7 * font)
        << "\" text-anchor=\"middle\" font-size=\"" << render_num(0.85 * font) << "\">"
        << internal::svg_escape(stats) << "</text>\n"
        << "</g>\n";
  }
  out << "</svg>\n";
  out.flush();
  if(!out)
    throw File_format_error(filename, 0, "write error");
}

/*!
  \ingroup PkgLCTIO
  Same as `write_surface_svg()`, then converts the SVG to the PNG `filename` with `svg_to_png()`.
  The SVG is written next to it (`filename` with its `.png` extension replaced by `.svg`, or
  `.svg` appended) and kept.
  \throws the exceptions of `write_surface_svg()`, and File_format_error(filename, 0, ...) when the
  conversion fails (neither `rsvg-convert` nor ImageMagick's `convert` available, or an error).
*/
inline void write_surface_png(const std::string& filename,
                              const std::vector<Eigen::Vector3d>& points,
                              const std::vector<std::array<int, 3>>& faces,
                              const std::vector<double>& face_values,
                              const Surface_render_options& opt = {})
{
  std::string svg = filename;
  const std::size_t n = svg.size();
  if(n >= 4 && svg[n - 4] == '.' && (svg[n - 3] == 'p' || svg[n - 3] == 'P') &&
     (svg[n - 2] == 'n' || svg[n - 2] == 'N') && (svg[n - 1] == 'g' || svg[n - 1] == 'G'))
    svg.resize(n - 4);
  svg += ".svg";
  write_surface_svg(svg, points, faces, face_values, opt);
  if(!svg_to_png(svg, filename))
    throw File_format_error(filename, 0,
                            "cannot convert " + svg + " to PNG (needs rsvg-convert or ImageMagick convert)");
}

} // namespace IO
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_IO_SURFACE_RENDER_H
