// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_IO_SVG_H
#define CGAL_LCT_IO_SVG_H

#include <CGAL/LCT/Exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {
namespace IO {

/*!
  \ingroup PkgLCTIO
  Options of `write_svg_chi()`.
  The colour of a triangle is t in [0, 1] through a blue -> cyan -> yellow -> red ramp, where
  t = min(log2(chi) / log2(chi_max), 1) for chi >= 1 and
  t = min(log2(chi) / log2(chi_min), 1) for chi < 1 if 0 < chi_min < 1, otherwise
  t = min(|log2(chi)| / log2(chi_max), 1) (symmetric in log scale: chi and 1/chi get the same colour).
  With the defaults (chi_min = 0, chi_max = 2) this is t = clamp(|log2 chi|, 0, 1).
*/
struct Svg_options
{
  double width_px = 900;
  std::string title;
  bool draw_legend = true;
  double chi_min = 0.0; ///< red saturation below 1; <= 0 or >= 1 means 1/chi_max
  double chi_max = 2.0; ///< red saturation above 1; must be > 1 (otherwise 2 is used)
  double stroke_px = 0.3;
};

namespace internal {

// fixed-point with at most `decimals` decimals (default 2), locale independent, trailing zeros
// trimmed
inline std::string svg_num(double x, int decimals = 2)
{
  if(!std::isfinite(x))
    x = 0;
  long long scale = 1;
  for(int i = 0; i < decimals; ++i) scale *= 10;
  const double r = std::round(x * double(scale));
  if(std::fabs(r) > 9.0e15)
    return "0";
  long long v = static_cast<long long>(r);
  std::string s;
  if(v < 0) {
    s += '-';
    v = -v;
  }
  s += std::to_string(v / scale);
  long long f = v % scale;
  if(f != 0) {
    std::string digits;
    for(long long k = scale / 10; k >= 1; k /= 10) {
      digits += static_cast<char>('0' + f / k);
      f %= k;
    }
    while(!digits.empty() && digits.back() == '0') digits.pop_back();
    s += '.';
    s += digits;
  }
  if(s == "-0")
    s = "0";
  return s;
}

inline std::string svg_escape(const std::string& s)
{
  std::string r;
  for(char c : s) {
    switch(c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default:
        r += (static_cast<unsigned char>(c) < 32) ? ' ' : c;
    }
  }
  return r;
}

// blue -> cyan -> yellow -> red, t in [0, 1]
inline std::array<int, 3> svg_ramp(double t)
{
  static const double stops[4][3] = {{0, 0, 150}, {0, 230, 255}, {255, 235, 0}, {210, 0, 0}};
  if(!(t > 0))
    t = 0;
  if(t > 1)
    t = 1;
  const double u = t * 3.0;
  int k = static_cast<int>(u);
  if(k > 2)
    k = 2;
  const double a = u - k;
  std::array<int, 3> c;
  for(int j = 0; j < 3; ++j)
    c[static_cast<std::size_t>(j)] = static_cast<int>(std::lround(stops[k][j] * (1 - a) + stops[k + 1][j] * a));
  return c;
}

inline std::string svg_hex(const std::array<int, 3>& c)
{
  static const char* digits = "0123456789abcdef";
  std::string s = "#";
  for(int v : c) {
    v = std::max(0, std::min(255, v));
    s += digits[v / 16];
    s += digits[v % 16];
  }
  return s;
}

struct Svg_scale
{
  double log_hi; // log2 of the saturation above 1 (> 0)
  double log_lo; // |log2| of the saturation below 1 (> 0)

  explicit Svg_scale(const Svg_options& opt)
  {
    const double hi = (opt.chi_max > 1 && std::isfinite(opt.chi_max)) ? opt.chi_max : 2.0;
    log_hi = std::log2(hi);
    log_lo = (opt.chi_min > 0 && opt.chi_min < 1) ? -std::log2(opt.chi_min) : log_hi;
  }

  // colour parameter; negative for NaN
  double t(double chi) const
  {
    if(std::isnan(chi))
      return -1;
    if(chi <= 0)
      return 1;
    const double l = std::log2(chi);
    const double r = (l >= 0) ? l / log_hi : -l / log_lo;
    return std::min(1.0, r);
  }

  std::string colour(double chi) const
  {
    const double u = t(chi);
    if(u < 0)
      return "#808080";
    return svg_hex(svg_ramp(u));
  }
};

// tick label: up to 2 decimals, trailing zeros trimmed
inline std::string svg_label(double x)
{
  return svg_num(x);
}

inline std::string svg_shell_quote(const std::string& s)
{
#if defined(_WIN32)
  std::string r = "\"";
  for(char c : s)
    if(c != '"')
      r += c;
  r += "\"";
  return r;
#else
  std::string r = "'";
  for(char c : s) {
    if(c == '\'')
      r += "'\\''";
    else
      r += c;
  }
  r += "'";
  return r;
#endif
}

inline bool svg_file_nonempty(const std::string& f)
{
  std::ifstream in(f, std::ios::in | std::ios::binary);
  if(!in)
    return false;
  char c;
  return static_cast<bool>(in.get(c));
}

} // namespace internal

/*!
  \ingroup PkgLCTIO
  Writes an SVG picture of a 2D triangle mesh with each triangle filled by the colour of its
  area quality `chi[i]` (1 is optimal, drawn dark blue; deviations go through cyan and yellow to
  red, see `Svg_options`), thin dark edges, y axis pointing up, an optional title and a legend.
  Triangles with NaN chi are grey; chi <= 0 (inverted) is saturated red.
  \throws Invalid_input_error if `chi.size() != triangles.size()` or a vertex index is out of range.
  \throws File_format_error(filename, 0, "cannot open for writing") when the file cannot be written.
*/
inline void write_svg_chi(const std::string& filename,
                          const std::vector<std::array<double, 2>>& points,
                          const std::vector<std::array<int, 3>>& triangles,
                          const std::vector<double>& chi,
                          const Svg_options& opt = Svg_options())
{
  using internal::svg_num;
  if(chi.size() != triangles.size())
    throw Invalid_input_error("write_svg_chi: " + std::to_string(chi.size()) + " chi values for " +
                              std::to_string(triangles.size()) + " triangles");
  const std::size_t np = points.size();
  for(std::size_t i = 0; i < triangles.size(); ++i)
    for(int v : triangles[i])
      if(v < 0 || static_cast<std::size_t>(v) >= np)
        throw Invalid_input_error("write_svg_chi: triangle " + std::to_string(i) + " has vertex index " +
                                  std::to_string(v) + " out of range (" + std::to_string(np) + " points)");

  // bounding box of the finite points
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin;
  double xmax = -xmin, ymax = -xmin;
  for(const auto& p : points) {
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]))
      continue;
    xmin = std::min(xmin, p[0]);
    xmax = std::max(xmax, p[0]);
    ymin = std::min(ymin, p[1]);
    ymax = std::max(ymax, p[1]);
  }
  if(!(xmin <= xmax)) {
    xmin = ymin = 0;
    xmax = ymax = 1;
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

  const double W = (opt.width_px >= 50 && std::isfinite(opt.width_px)) ? opt.width_px : 900.0;
  const double margin = std::max(8.0, 0.03 * W);
  const double title_h = opt.title.empty() ? 0.0 : std::max(16.0, 0.03 * W) + 8.0;
  const double font = std::max(9.0, std::min(16.0, 0.016 * W));
  const double legend_h = opt.draw_legend ? 5.5 * font + 18.0 : 0.0;
  // fit the width; a very tall domain is limited to twice the width
  const double scale = std::min((W - 2 * margin) / bw, (2 * W - 2 * margin) / bh);
  const double draw_w = bw * scale, draw_h = bh * scale;
  const double x0 = 0.5 * (W - draw_w);
  const double y0 = title_h + margin;
  const double H = y0 + draw_h + margin + legend_h;

  auto px = [&](double x) { return svg_num(x0 + (x - xmin) * scale); };
  auto py = [&](double y) { return svg_num(y0 + (ymax - y) * scale); }; // y axis up

  std::ofstream out(filename, std::ios::out | std::ios::trunc);
  if(!out)
    throw File_format_error(filename, 0, "cannot open for writing");

  const internal::Svg_scale cs(opt);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << svg_num(W) << "\" height=\""
      << svg_num(H) << "\" viewBox=\"0 0 " << svg_num(W) << ' ' << svg_num(H) << "\">\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << svg_num(W) << "\" height=\"" << svg_num(H) << "\" fill=\"#ffffff\"/>\n";
  if(!opt.title.empty())
    out << "<text x=\"" << svg_num(0.5 * W) << "\" y=\"" << svg_num(margin + title_h - 8.0)
        << "\" font-family=\"sans-serif\" font-size=\"" << svg_num(title_h - 8.0)
        << "\" text-anchor=\"middle\" fill=\"#000000\">" << internal::svg_escape(opt.title) << "</text>\n";

  const double stroke = (opt.stroke_px >= 0 && std::isfinite(opt.stroke_px)) ? opt.stroke_px : 0.3;
  out << "<g id=\"mesh\" stroke=\"#202020\" stroke-width=\"" << (stroke > 0 ? svg_num(std::max(0.01, stroke)) : "0")
      << "\" stroke-linejoin=\"round\">\n";
  for(std::size_t i = 0; i < triangles.size(); ++i) {
    const auto& t = triangles[i];
    out << "<polygon points=\"";
    for(int k = 0; k < 3; ++k) {
      const auto& p = points[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
      out << (k ? " " : "") << px(p[0]) << ',' << py(p[1]);
    }
    out << "\" fill=\"" << cs.colour(chi[i]) << "\"/>\n";
  }
  out << "</g>\n";

  if(opt.draw_legend) {
    const double lx = std::max(margin, 0.15 * W), lw = W - 2 * lx;
    const double ly = y0 + draw_h + margin + 1.4 * font, lh = 1.2 * font;
    const double chi_lo = std::exp2(-cs.log_lo), chi_hi = std::exp2(cs.log_hi);
    // left half: chi from chi_lo to 1, right half: 1 to chi_hi, each linear in log2(chi)
    out << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"" << svg_num(font) << "\" fill=\"#000000\">\n"
        << "<defs><linearGradient id=\"chi_ramp\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\">";
    const double offs[7] = {0, 1.0 / 6, 1.0 / 3, 0.5, 2.0 / 3, 5.0 / 6, 1};
    const double ts[7] = {1, 2.0 / 3, 1.0 / 3, 0, 1.0 / 3, 2.0 / 3, 1};
    for(int k = 0; k < 7; ++k)
      out << "<stop offset=\"" << svg_num(offs[k] * 100) << "%\" stop-color=\""
          << internal::svg_hex(internal::svg_ramp(ts[k])) << "\"/>";
    out << "</linearGradient></defs>\n"
        << "<text x=\"" << svg_num(0.5 * W) << "\" y=\"" << svg_num(ly - 0.4 * font) << "\" text-anchor=\"middle\">"
        << "area quality chi (1 = optimal)</text>\n"
        << "<rect x=\"" << svg_num(lx) << "\" y=\"" << svg_num(ly) << "\" width=\"" << svg_num(lw) << "\" height=\""
        << svg_num(lh) << "\" fill=\"url(#chi_ramp)\" stroke=\"#202020\" stroke-width=\"0.5\"/>\n";
    // ticks at t = 0, 0.5, 1 on both sides, unlabeled minor ticks at 0.25, 0.75
    for(int side = -1; side <= 1; side += 2) {
      for(int q = 0; q <= 4; ++q) {
        if(side > 0 && q == 0)
          continue; // chi = 1 only once
        const double tq = q / 4.0;
        const double x = lx + lw * (0.5 + 0.5 * side * tq);
        const bool major = (q % 2 == 0);
        out << "<line x1=\"" << svg_num(x) << "\" y1=\"" << svg_num(ly + lh) << "\" x2=\"" << svg_num(x)
            << "\" y2=\"" << svg_num(ly + lh + (major ? 0.45 : 0.25) * font)
            << "\" stroke=\"#202020\" stroke-width=\"0.8\"/>\n";
        if(major) {
          const double c = (side < 0) ? std::exp2(-tq * cs.log_lo) : std::exp2(tq * cs.log_hi);
          std::string lab = internal::svg_label(c);
          if(q == 4)
            lab = (side < 0 ? "\xe2\x89\xa4" : "\xe2\x89\xa5") + lab; // <= / >= (saturated)
          out << "<text x=\"" << svg_num(x) << "\" y=\"" << svg_num(ly + lh + 1.45 * font)
              << "\" text-anchor=\"middle\">" << lab << "</text>\n";
        }
      }
    }
    // stated mapping
    std::string mapping;
    const std::string shi = internal::svg_label(chi_hi), slo = internal::svg_label(chi_lo);
    if(std::fabs(cs.log_hi - cs.log_lo) < 1e-12)
      mapping = "colour t = clamp(|log2 chi| / " + internal::svg_label(cs.log_hi) +
                ", 0, 1): blue (t=0) \xe2\x86\x92 cyan \xe2\x86\x92 yellow \xe2\x86\x92 red (t=1)";
    else
      mapping = "colour t = clamp(log2 chi / log2 " + shi + ") above 1, clamp(log2 chi / log2 " + slo +
                ") below 1: blue (t=0) \xe2\x86\x92 cyan \xe2\x86\x92 yellow \xe2\x86\x92 red (t=1)";
    double cmin = std::numeric_limits<double>::infinity(), cmax = -cmin;
    std::size_t n_nan = 0;
    for(double c : chi) {
      if(std::isnan(c)) {
        ++n_nan;
        continue;
      }
      cmin = std::min(cmin, c);
      cmax = std::max(cmax, c);
    }
    std::string stats = std::to_string(triangles.size()) + " triangles";
    if(cmin <= cmax) {
      char buf[96];
      auto g3 = [&buf](double v) {
        std::snprintf(buf, sizeof(buf), "%.3g", v);
        std::string r(buf);
        for(char& c : r)
          if(c == ',')
            c = '.'; // a locale with decimal comma
        return r;
      };
      stats += ", chi in [" + g3(cmin) + ", " + g3(cmax) + "]";
    }
    if(n_nan > 0)
      stats += ", " + std::to_string(n_nan) + " undefined (grey)";
    out << "<text x=\"" << svg_num(0.5 * W) << "\" y=\"" << svg_num(ly + lh + 2.75 * font)
        << "\" text-anchor=\"middle\" font-size=\"" << svg_num(0.85 * font) << "\">" << internal::svg_escape(mapping)
        << "</text>\n"
        << "<text x=\"" << svg_num(0.5 * W) << "\" y=\"" << svg_num(ly + lh + 3.9 * font)
        << "\" text-anchor=\"middle\" font-size=\"" << svg_num(0.85 * font) << "\">" << internal::svg_escape(stats)
        << "</text>\n"
        << "</g>\n";
  }
  out << "</svg>\n";
  out.flush();
  if(!out)
    throw File_format_error(filename, 0, "write error");
}

/*!
  \ingroup PkgLCTIO
  Converts an SVG file to PNG with `rsvg-convert` or, failing that, ImageMagick's `convert`, run
  through `std::system`. Returns `false` when neither is available or the conversion fails;
  never throws.
*/
inline bool svg_to_png(const std::string& svg, const std::string& png)
{
  try {
    if(std::system(nullptr) == 0)
      return false;
    const std::string in = internal::svg_shell_quote(svg), out = internal::svg_shell_quote(png);
#if defined(_WIN32)
    const char* devnull = " >NUL 2>&1";
    const std::string rsvg_probe = "where rsvg-convert >NUL 2>&1";
    const std::string convert_probe = "where convert >NUL 2>&1";
#else
    const char* devnull = " >/dev/null 2>&1";
    const std::string rsvg_probe = "command -v rsvg-convert >/dev/null 2>&1";
    const std::string convert_probe = "command -v convert >/dev/null 2>&1";
#endif
    if(std::system(rsvg_probe.c_str()) == 0) {
      std::remove(png.c_str());
      const std::string cmd = "rsvg-convert -f png -o " + out + " " + in + devnull;
      if(std::system(cmd.c_str()) == 0 && internal::svg_file_nonempty(png))
        return true;
    }
    if(std::system(convert_probe.c_str()) == 0) {
      std::remove(png.c_str());
      const std::string cmd = "convert " + in + " " + out + devnull;
      if(std::system(cmd.c_str()) == 0 && internal::svg_file_nonempty(png))
        return true;
    }
    return false;
  } catch(...) {
    return false;
  }
}

} // namespace IO
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_IO_SVG_H
