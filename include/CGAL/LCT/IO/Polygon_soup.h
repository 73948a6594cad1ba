// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_IO_POLYGON_SOUP_H
#define CGAL_LCT_IO_POLYGON_SOUP_H

// Readers of polygon soups in OFF, OBJ, STL (ASCII and binary) and PLY (ASCII and binary, both
// byte orders). They replace CGAL 5.5's readers in the package's tools because fuzzing found
// undefined behaviour in those on malformed files (a huge OFF index converted to an integer, a
// PLY header with NUL bytes; see the fuzz targets in test/LCT_mesh_optimization/fuzz). Every
// malformed file throws File_format_error naming the file, the line and the problem; nothing is
// allocated from a count the file declares before the data for it has been seen.

#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/IO/Medit.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace LCT {
namespace IO {

/*!
  \ingroup PkgLCTIO
  A polygon soup: points and faces (0-based indices into `points`, any number of vertices).
*/
struct Polygon_soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
};

namespace internal {

typedef LCT::IO::internal::Medit_tokenizer Soup_numbers; // parse_integer, parse_double

inline std::string soup_read_file(const std::string& filename)
{
  std::ifstream in(filename, std::ios::in | std::ios::binary);
  if(!in) throw File_format_error(filename, 0, "cannot open file for reading");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(in.bad()) throw File_format_error(filename, 0, "read error");
  return text;
}

/// the lines of a text, each split into whitespace-separated tokens, '#' comments removed
class Soup_lines
{
public:
  Soup_lines(const std::string& file, const std::string& text, std::size_t pos = 0, long line = 0)
    : m_file(file), m_text(text), m_pos(pos), m_line(line)
  {}

  /// the next line with at least one token; false at the end of the text
  bool next(std::vector<std::string>& tok)
  {
    while(m_pos < m_text.size()) {
      std::size_t e = m_text.find('\n', m_pos);
      if(e == std::string::npos) e = m_text.size();
      ++m_line;
      tok.clear();
      std::size_t i = m_pos;
      m_pos = e + 1;
      while(i < e) {
        const char c = m_text[i];
        if(c == '#') break;
        if(c == '\0') fail("NUL byte in a text file");
        if(c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') { ++i; continue; }
        const std::size_t b = i;
        while(i < e && m_text[i] != ' ' && m_text[i] != '\t' && m_text[i] != '\r' && m_text[i] != '#' &&
              m_text[i] != '\f' && m_text[i] != '\v' && m_text[i] != '\0')
          ++i;
        tok.emplace_back(m_text, b, i - b);
      }
      if(!tok.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& what) const { throw File_format_error(m_file, m_line, what); }
  double number(const std::string& t, const char* what) const
  {
    double v = 0.;
    const int st = Soup_numbers::parse_double(t, v);
    if(st == 0) fail(std::string("expected ") + what + ", found " + LCT::IO::internal::medit_quote(t));
    if(st == 2) fail("non-finite number " + LCT::IO::internal::medit_quote(t) + " where " + what + " was expected");
    return v;
  }
  long long integer(const std::string& t, const char* what) const
  {
    long long v = 0;
    if(!Soup_numbers::parse_integer(t, v)) fail(std::string("expected ") + what + ", found " + LCT::IO::internal::medit_quote(t));
    return v;
  }
  std::size_t index(const std::string& t, std::size_t n) const
  {
    const long long v = integer(t, "a vertex index");
    if(v < 0 || static_cast<unsigned long long>(v) >= n)
      fail("vertex index " + std::to_string(v) + " out of range 0.." + std::to_string(n == 0 ? 0 : n - 1));
    return static_cast<std::size_t>(v);
  }
  long line() const { return m_line; }
  std::size_t position() const { return m_pos; }

private:
  std::string m_file;
  const std::string& m_text;
  std::size_t m_pos;
  long m_line;
};

inline bool soup_equal_ci(const std::string& a, const char* b) { return LCT::IO::internal::medit_lower(a) == b; }

} // namespace internal

/*!
  \ingroup PkgLCTIO
  Reads an ASCII OFF file (keywords `OFF`, `COFF`, `NOFF`, `CNOFF`, `STOFF`, ...; one vertex or
  face per line; what follows the coordinates or the indices on a line, colours for instance, is
  ignored). Binary OFF and `4OFF`/`nOFF` are refused. \throws File_format_error
*/
inline Polygon_soup read_off(const std::string& file)
{
  const std::string text = internal::soup_read_file(file);
  internal::Soup_lines in(file, text);
  std::vector<std::string> t;
  if(!in.next(t)) in.fail("empty file");
  // the keyword, possibly followed by the counts on the same line
  std::string kw = t[0];
  std::size_t first = 1;
  const std::string low = LCT::IO::internal::medit_lower(kw);
  if(low.size() < 3 || low.compare(low.size() - 3, 3, "off") != 0) {
    if(internal::Soup_numbers::looks_numeric(kw)) first = 0; // the keyword is optional
    else in.fail("not an OFF file: first word " + LCT::IO::internal::medit_quote(kw));
  } else {
    const std::string pre = low.substr(0, low.size() - 3);
    for(char c : pre)
      if(c != 's' && c != 't' && c != 'c' && c != 'n')
        in.fail("unsupported OFF variant " + LCT::IO::internal::medit_quote(kw) + " (OFF, COFF, NOFF, STOFF only)");
    if(t.size() > 1 && internal::soup_equal_ci(t[1], "binary")) in.fail("binary OFF is not supported");
  }
  if(first >= t.size()) { // the counts on the next line
    if(!in.next(t)) in.fail("missing vertex and face counts");
    first = 0;
  }
  if(t.size() < first + 2) in.fail("expected the vertex, face (and edge) counts");
  const long long nv = in.integer(t[first], "the vertex count"), nf = in.integer(t[first + 1], "the face count");
  if(nv < 0 || nf < 0) in.fail("negative count");
  Polygon_soup s;
  for(long long i = 0; i < nv; ++i) {
    if(!in.next(t)) in.fail("the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    if(t.size() < 3) in.fail("a vertex needs 3 coordinates");
    s.points.push_back({{in.number(t[0], "a coordinate"), in.number(t[1], "a coordinate"), in.number(t[2], "a coordinate")}});
  }
  for(long long i = 0; i < nf; ++i) {
    if(!in.next(t)) in.fail("the file ends after " + std::to_string(i) + " of " + std::to_string(nf) + " faces");
    const long long k = in.integer(t[0], "the number of vertices of a face");
    if(k < 1 || static_cast<unsigned long long>(k) > t.size() - 1)
      in.fail("face with " + std::to_string(k) + " vertices but " + std::to_string(t.size() - 1) + " numbers on its line");
    std::vector<std::size_t> f;
    for(long long j = 1; j <= k; ++j) f.push_back(in.index(t[std::size_t(j)], s.points.size()));
    s.faces.push_back(std::move(f));
  }
  return s;
}

/*!
  \ingroup PkgLCTIO
  Reads a Wavefront OBJ file: `v x y z [w]` and `f` lines (indices `i`, `i/t`, `i/t/n`, `i//n`,
  negative ones relative to the end); other lines are ignored. \throws File_format_error
*/
inline Polygon_soup read_obj(const std::string& file)
{
  const std::string text = internal::soup_read_file(file);
  internal::Soup_lines in(file, text);
  std::vector<std::string> t;
  Polygon_soup s;
  std::vector<std::pair<std::vector<long long>, long>> faces; // indices as written, and the line
  while(in.next(t)) {
    if(t[0] == "v") {
      if(t.size() < 4) in.fail("a vertex needs 3 coordinates");
      s.points.push_back({{in.number(t[1], "a coordinate"), in.number(t[2], "a coordinate"), in.number(t[3], "a coordinate")}});
    } else if(t[0] == "f") {
      if(t.size() < 2) in.fail("a face without vertices");
      std::vector<std::size_t> f;
      for(std::size_t j = 1; j < t.size(); ++j) {
        const std::string idx = t[j].substr(0, t[j].find('/'));
        const long long v = in.integer(idx, "a vertex index");
        const long long n = static_cast<long long>(s.points.size());
        const long long r = v > 0 ? v - 1 : n + v; // negative: relative to the vertices so far
        if(v == 0 || r < 0 || r >= n)
          in.fail("vertex index " + std::to_string(v) + " out of range (" + std::to_string(n) + " vertices so far)");
        f.push_back(static_cast<std::size_t>(r));
      }
      s.faces.push_back(std::move(f));
    }
  }
  return s;
}

/*!
  \ingroup PkgLCTIO
  Reads an STL file, ASCII or binary (binary when the size is 84 + 50 n for the n written at
  byte 80, or when the file does not start with `solid`). Identical points are merged.
  \throws File_format_error
*/
inline Polygon_soup read_stl(const std::string& file)
{
  const std::string text = internal::soup_read_file(file);
  Polygon_soup s;
  std::map<std::array<double, 3>, std::size_t> id;
  auto vertex = [&](const std::array<double, 3>& p) {
    auto it = id.emplace(p, s.points.size());
    if(it.second) s.points.push_back(p);
    return it.first->second;
  };
  bool binary = text.size() < 5 || LCT::IO::internal::medit_lower(text.substr(0, 5)) != "solid";
  if(text.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, text.data() + 80, 4); // little endian (the STL order) on every platform we build for
    if(text.size() == 84 + 50 * std::uint64_t(n)) binary = true;
  }
  if(binary) {
    if(text.size() < 84) throw File_format_error(file, 0, "binary STL shorter than its 84-byte header");
    std::uint32_t n = 0;
    std::memcpy(&n, text.data() + 80, 4);
    if(text.size() < 84 + 50 * std::uint64_t(n))
      throw File_format_error(file, 0, "binary STL declares " + std::to_string(n) + " triangles but has room for " +
                                           std::to_string((text.size() - 84) / 50));
    for(std::uint32_t i = 0; i < n; ++i) {
      const char* r = text.data() + 84 + 50 * std::size_t(i) + 12; // after the normal
      std::vector<std::size_t> f;
      for(int k = 0; k < 3; ++k) {
        float c[3];
        std::memcpy(c, r + 12 * k, 12);
        const std::array<double, 3> p{{c[0], c[1], c[2]}};
        if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
          throw File_format_error(file, 0, "non-finite coordinate in triangle " + std::to_string(i));
        f.push_back(vertex(p));
      }
      s.faces.push_back(std::move(f));
    }
    return s;
  }
  internal::Soup_lines in(file, text);
  std::vector<std::string> t;
  std::vector<std::size_t> f;
  bool in_facet = false, ended = false;
  while(in.next(t)) {
    const std::string k = LCT::IO::internal::medit_lower(t[0]);
    if(k == "solid" || k == "outer" || k == "endloop") continue;
    if(k == "facet") {
      if(in_facet) in.fail("facet inside a facet");
      in_facet = true;
      f.clear();
    } else if(k == "vertex") {
      if(!in_facet) in.fail("vertex outside a facet");
      if(t.size() < 4) in.fail("a vertex needs 3 coordinates");
      f.push_back(vertex({{in.number(t[1], "a coordinate"), in.number(t[2], "a coordinate"), in.number(t[3], "a coordinate")}}));
    } else if(k == "endfacet") {
      if(!in_facet) in.fail("endfacet without facet");
      if(f.size() != 3) in.fail("a facet with " + std::to_string(f.size()) + " vertices (3 expected)");
      s.faces.push_back(f);
      in_facet = false;
    } else if(k == "endsolid") {
      ended = true;
      break;
    } else {
      in.fail("unexpected " + LCT::IO::internal::medit_quote(t[0]) + " in an ASCII STL file");
    }
  }
  if(in_facet || !ended) in.fail("the file ends inside the solid (no endsolid)");
  return s;
}

/*!
  \ingroup PkgLCTIO
  Reads a PLY file (ASCII, binary little or big endian): the element `vertex` (properties `x`,
  `y`, `z` of any numeric type) and the element `face` (the list `vertex_indices` or
  `vertex_index`); other elements and properties are skipped. \throws File_format_error
*/
inline Polygon_soup read_ply(const std::string& file)
{
  const std::string text = internal::soup_read_file(file);
  internal::Soup_lines in(file, text);
  std::vector<std::string> t;
  auto type_size = [&](const std::string& ty) -> int {
    static const char* names[][2] = {{"char", "int8"}, {"uchar", "uint8"}, {"short", "int16"}, {"ushort", "uint16"},
                                     {"int", "int32"}, {"uint", "uint32"}, {"float", "float32"}, {"double", "float64"}};
    static const int sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
    for(int i = 0; i < 8; ++i)
      if(ty == names[i][0] || ty == names[i][1]) return sizes[i] * 16 + i; // size and type code
    in.fail("unknown PLY type " + LCT::IO::internal::medit_quote(ty));
  };
  struct Property { std::string name; int type = 0; int count_type = -1; }; // count_type >= 0: a list
  struct Element { std::string name; long long count = 0; std::vector<Property> props; };
  std::vector<Element> elements;
  int format = -1; // 0 ascii, 1 binary little endian, 2 binary big endian
  if(!in.next(t) || t[0] != "ply") in.fail("not a PLY file (no 'ply' line)");
  for(;;) {
    if(!in.next(t)) in.fail("the header has no end_header");
    if(t[0] == "end_header") break;
    if(t[0] == "comment" || t[0] == "obj_info") continue;
    if(t[0] == "format") {
      if(t.size() < 2) in.fail("format without a value");
      if(t[1] == "ascii") format = 0;
      else if(t[1] == "binary_little_endian") format = 1;
      else if(t[1] == "binary_big_endian") format = 2;
      else in.fail("unknown PLY format " + LCT::IO::internal::medit_quote(t[1]));
    } else if(t[0] == "element") {
      if(t.size() < 3) in.fail("element needs a name and a count");
      Element e;
      e.name = t[1];
      e.count = in.integer(t[2], "an element count");
      if(e.count < 0) in.fail("negative element count");
      elements.push_back(e);
    } else if(t[0] == "property") {
      if(elements.empty()) in.fail("property before any element");
      Property p;
      if(t.size() >= 5 && t[1] == "list") {
        p.count_type = type_size(t[2]);
        p.type = type_size(t[3]);
        p.name = t[4];
      } else if(t.size() >= 3) {
        p.type = type_size(t[1]);
        p.name = t[2];
      } else {
        in.fail("property needs a type and a name");
      }
      elements.back().props.push_back(p);
    } else {
      in.fail("unexpected " + LCT::IO::internal::medit_quote(t[0]) + " in the PLY header");
    }
  }
  if(format < 0) in.fail("the header has no format line");
  Polygon_soup s;
  std::size_t pos = in.position(); // the first byte after the end_header line
  const bool swap = format == 2;
  // one value of type code `ty` in binary, as a double
  auto binary_value = [&](int ty) -> double {
    const int size = ty / 16, code = ty % 16;
    if(pos + size > text.size()) throw File_format_error(file, 0, "the binary data ends early");
    unsigned char b[8];
    std::memcpy(b, text.data() + pos, size);
    pos += size;
    if(swap) std::reverse(b, b + size);
    switch(code) {
      case 0: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
      case 1: { std::uint8_t v; std::memcpy(&v, b, 1); return v; }
      case 2: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case 3: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case 4: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case 5: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case 6: { float v; std::memcpy(&v, b, 4); return v; }
      default: { double v; std::memcpy(&v, b, 8); return v; }
    }
  };
  internal::Soup_lines ascii(file, text, pos, in.line());
  std::vector<std::string> row;
  std::size_t col = 0;
  // the next ASCII value: values run across lines in element order
  auto ascii_value = [&]() -> double {
    while(col >= row.size()) {
      if(!ascii.next(row)) ascii.fail("the file ends inside the data");
      col = 0;
    }
    return ascii.number(row[col++], "a number");
  };
  auto value = [&](int ty) { return format == 0 ? ascii_value() : binary_value(ty); };
  auto as_index = [&](double v) -> long long {
    if(!(v == std::floor(v)) || !(std::abs(v) < 9e15)) throw File_format_error(file, 0, "non-integer face index");
    return static_cast<long long>(v);
  };
  bool had_vertices = false;
  std::vector<std::vector<long long>> raw_faces;
  for(const Element& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, ilist = -1;
    for(int i = 0; i < int(e.props.size()); ++i) {
      const Property& p = e.props[std::size_t(i)];
      if(p.count_type < 0 && p.name == "x") ix = i;
      if(p.count_type < 0 && p.name == "y") iy = i;
      if(p.count_type < 0 && p.name == "z") iz = i;
      if(p.count_type >= 0 && (p.name == "vertex_indices" || p.name == "vertex_index")) ilist = i;
    }
    if(is_vertex && (ix < 0 || iy < 0 || iz < 0)) in.fail("the vertex element has no x, y and z");
    if(is_face && ilist < 0) in.fail("the face element has no vertex_indices list");
    if(is_vertex) had_vertices = true;
    if(e.props.empty()) continue; // no data
    for(long long n = 0; n < e.count; ++n) {
      if(format != 0 && pos >= text.size() && !e.props.empty()) throw File_format_error(file, 0, "the binary data ends early");
      std::array<double, 3> p{{0., 0., 0.}};
      for(int i = 0; i < int(e.props.size()); ++i) {
        const Property& pr = e.props[std::size_t(i)];
        if(pr.count_type < 0) {
          const double v = value(pr.type);
          if(i == ix) p[0] = v;
          if(i == iy) p[1] = v;
          if(i == iz) p[2] = v;
          continue;
        }
        const long long k = as_index(value(pr.count_type));
        if(k < 0) throw File_format_error(file, 0, "negative list length");
        if(format != 0 && static_cast<unsigned long long>(k) * std::size_t(pr.type / 16) > text.size() - pos)
          throw File_format_error(file, 0, "a list longer than the rest of the file");
        std::vector<long long> f;
        for(long long j = 0; j < k; ++j) {
          const double v = value(pr.type);
          if(i == ilist) f.push_back(as_index(v));
        }
        if(is_face && i == ilist) raw_faces.push_back(std::move(f));
      }
      if(is_vertex) {
        if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
          throw File_format_error(file, 0, "non-finite coordinate of vertex " + std::to_string(n));
        s.points.push_back(p);
      }
    }
  }
  if(!had_vertices) in.fail("no vertex element");
  for(std::size_t i = 0; i < raw_faces.size(); ++i) {
    std::vector<std::size_t> f;
    for(long long v : raw_faces[i]) {
      if(v < 0 || static_cast<unsigned long long>(v) >= s.points.size())
        throw File_format_error(file, 0, "face " + std::to_string(i) + ": vertex index " + std::to_string(v) +
                                             " out of range 0.." + std::to_string(s.points.size()) + " - 1");
      f.push_back(static_cast<std::size_t>(v));
    }
    s.faces.push_back(std::move(f));
  }
  return s;
}

/*!
  \ingroup PkgLCTIO
  Reads a polygon soup by the file's extension: `.off`, `.obj`, `.stl` or `.ply` (any case).
  \throws File_format_error on another extension or a malformed file
*/
inline Polygon_soup read_polygon_soup(const std::string& file)
{
  using LCT::IO::internal::medit_ends_with_ci;
  if(medit_ends_with_ci(file, ".off")) return read_off(file);
  if(medit_ends_with_ci(file, ".obj")) return read_obj(file);
  if(medit_ends_with_ci(file, ".stl")) return read_stl(file);
  if(medit_ends_with_ci(file, ".ply")) return read_ply(file);
  throw File_format_error(file, 0, "unknown surface file extension (OFF, OBJ, STL, PLY, .mesh or .msh)");
}

} // namespace IO
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_IO_POLYGON_SOUP_H
