// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_IO_MEDIT_H
#define CGAL_LCT_IO_MEDIT_H

#include <CGAL/LCT/Exceptions.h>

#include <array>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <locale>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#if defined(__has_include)
#  if __has_include(<charconv>)
#    include <charconv>
#  endif
#endif

namespace CGAL {
namespace LCT {
namespace IO {

/*!
  \ingroup PkgLCTIO
  In-memory image of an ASCII Medit `.mesh` file. All indices are 0-based in memory and 1-based
  in the file. In 2D the third vertex coordinate is 0.
*/
struct Medit_mesh
{
  int dimension = 2; ///< 2 or 3
  std::vector<std::array<double, 3>> vertices; ///< z = 0 in 2D
  std::vector<int> vertex_refs;
  std::vector<std::array<int, 2>> edges;
  std::vector<int> edge_refs;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangle_refs;
  std::vector<std::array<int, 4>> tetrahedra;
  std::vector<int> tetrahedron_refs;
  std::vector<int> corners;           ///< 0-based vertex indices (keyword `Corners`), may be empty
  std::vector<int> required_vertices; ///< 0-based vertex indices (keyword `RequiredVertices`), may be empty
};

/*!
  \ingroup PkgLCTIO
  In-memory image of the `SolAtVertices` section of an ASCII Medit `.sol` file.
*/
struct Medit_sol
{
  int dimension = 2;
  /// one entry per solution field on the `SolAtVertices` line: 1 scalar, 2 vector, 3 symmetric tensor
  std::vector<int> types;
  std::size_t n_vertices = 0;
  /// `n_vertices * components_per_vertex()` values, one row per vertex, in file order
  std::vector<double> values;

  /// sum over the fields of: scalar 1, vector d, symmetric tensor d(d+1)/2.
  /// Throws `Invalid_input_error` on an unknown type code.
  int components_per_vertex() const
  {
    int n = 0;
    for(int t : types) {
      switch(t) {
        case 1: n += 1; break;
        case 2: n += dimension; break;
        case 3: n += dimension * (dimension + 1) / 2; break;
        default:
          throw Invalid_input_error("Medit_sol: unknown solution type code " + std::to_string(t) +
                                    " (1 scalar, 2 vector, 3 symmetric tensor)");
      }
    }
    return n;
  }
};

namespace internal {

inline std::string medit_lower(const std::string& s)
{
  std::string r(s);
  for(char& c : r)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

// printable, length-limited copy of a token for error messages
inline std::string medit_quote(const std::string& s)
{
  std::string r;
  const std::size_t max_len = 40;
  for(std::size_t i = 0; i < s.size() && i < max_len; ++i) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    r += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  if(s.size() > max_len)
    r += "...";
  return "'" + r + "'";
}

inline bool medit_ends_with_ci(const std::string& s, const std::string& suffix)
{
  if(s.size() < suffix.size())
    return false;
  return medit_lower(s.substr(s.size() - suffix.size())) == suffix;
}

// Whitespace-separated tokens with `#` comments and 1-based line numbers.
class Medit_tokenizer
{
public:
  Medit_tokenizer(const std::string& file, const std::string& text)
    : m_file(file), m_text(text)
  {}

  // false at end of input
  bool next(std::string& tok)
  {
    const std::size_t n = m_text.size();
    for(;;) {
      while(m_pos < n && is_space(m_text[m_pos])) {
        if(m_text[m_pos] == '\n')
          ++m_line;
        ++m_pos;
      }
      if(m_pos < n && m_text[m_pos] == '#') {
        while(m_pos < n && m_text[m_pos] != '\n')
          ++m_pos;
        continue;
      }
      break;
    }
    if(m_pos >= n)
      return false;
    const std::size_t b = m_pos;
    while(m_pos < n && !is_space(m_text[m_pos]) && m_text[m_pos] != '#')
      ++m_pos;
    tok.assign(m_text, b, m_pos - b);
    m_tok_line = m_line;
    return true;
  }

  /// skips the quoted string after the keyword `kw` (on the same line or the next non-blank
  /// one, possibly with spaces inside the quotes)
  void skip_string(const std::string& kw)
  {
    const std::size_t n = m_text.size();
    while(m_pos < n && is_space(m_text[m_pos])) {
      if(m_text[m_pos] == '\n')
        ++m_line;
      ++m_pos;
    }
    if(m_pos >= n || m_text[m_pos] != '"')
      fail("expected a quoted string after " + medit_quote(kw));
    const std::size_t close = m_text.find('"', m_pos + 1);
    const std::size_t eol = m_text.find('\n', m_pos + 1);
    if(close == std::string::npos || (eol != std::string::npos && close > eol))
      fail("unterminated string after " + medit_quote(kw));
    m_pos = close + 1;
  }

  /// line of the last token returned (1 before any token)
  long line() const { return m_tok_line; }
  const std::string& file() const { return m_file; }
  std::size_t remaining() const { return m_text.size() - m_pos; }

  [[noreturn]] void fail(const std::string& what) const { throw File_format_error(m_file, m_tok_line, what); }

  void need(std::string& tok, const std::string& section)
  {
    if(!next(tok))
      fail("unexpected end of file in section " + section);
  }

  long long read_integer(const std::string& section, const char* what = "an integer")
  {
    std::string tok;
    need(tok, section);
    long long v = 0;
    if(!parse_integer(tok, v))
      fail(std::string("expected ") + what + " in section " + section + ", found " + medit_quote(tok));
    return v;
  }

  int read_int(const std::string& section)
  {
    long long v = read_integer(section);
    if(v < INT_MIN || v > INT_MAX)
      fail("integer " + std::to_string(v) + " out of range in section " + section);
    return static_cast<int>(v);
  }

  // 1-based vertex index in 1..nv, returned 0-based
  int read_vertex_index(const std::string& section, std::size_t nv)
  {
    long long v = read_integer(section, "a vertex index");
    if(v < 1 || static_cast<unsigned long long>(v) > nv)
      fail("vertex index " + std::to_string(v) + " out of range 1.." + std::to_string(nv) + " in section " +
           section);
    return static_cast<int>(v - 1);
  }

  double read_double(const std::string& section, const char* what = "a number")
  {
    std::string tok;
    need(tok, section);
    double v = 0;
    int st = parse_double(tok, v);
    if(st == 0)
      fail(std::string("expected ") + what + " in section " + section + ", found " + medit_quote(tok));
    if(st == 2)
      fail(std::string("non-finite ") + what + " " + medit_quote(tok) + " in section " + section);
    return v;
  }

  std::size_t read_count(const std::string& section, long long max_count = INT_MAX)
  {
    std::string tok;
    need(tok, section);
    long long v = 0;
    if(!parse_integer(tok, v))
      fail("expected an element count after " + section + ", found " + medit_quote(tok));
    if(v < 0)
      fail("negative count " + std::to_string(v) + " in section " + section);
    if(v > max_count)
      fail("absurd count " + std::to_string(v) + " in section " + section);
    return static_cast<std::size_t>(v);
  }

  // a safe amount to reserve for `count` rows of `width` tokens
  std::size_t reserve_hint(std::size_t count, std::size_t width) const
  {
    std::size_t cap = remaining() / (2 * (width == 0 ? 1 : width)) + 1;
    return count < cap ? count : cap;
  }

  static bool parse_integer(const std::string& tok, long long& v)
  {
    if(tok.empty())
      return false;
    std::size_t i = 0;
    bool neg = false;
    if(tok[0] == '+' || tok[0] == '-') {
      neg = (tok[0] == '-');
      i = 1;
    }
    if(i >= tok.size())
      return false;
    unsigned long long acc = 0;
    for(; i < tok.size(); ++i) {
      char c = tok[i];
      if(c < '0' || c > '9')
        return false;
      acc = acc * 10 + static_cast<unsigned long long>(c - '0');
      if(acc > static_cast<unsigned long long>(LLONG_MAX))
        return false;
    }
    v = neg ? -static_cast<long long>(acc) : static_cast<long long>(acc);
    return true;
  }

  // 0: not a number, 1: finite number, 2: non-finite (nan, inf or overflow)
  static int parse_double(const std::string& tok, double& v)
  {
    if(tok.empty())
      return 0;
    std::size_t i = (tok[0] == '+' || tok[0] == '-') ? 1 : 0;
    if(i >= tok.size())
      return 0;
    {
      std::string rest = medit_lower(tok.substr(i));
      if(rest == "nan" || rest == "inf" || rest == "infinity" || rest.compare(0, 4, "nan(") == 0)
        return 2;
    }
    // only plain decimal/scientific syntax
    char c0 = tok[i];
    if(!((c0 >= '0' && c0 <= '9') || c0 == '.'))
      return 0;
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
    const char* b = tok.data() + i;
    const char* e = tok.data() + tok.size();
    double x = 0;
    auto res = std::from_chars(b, e, x, std::chars_format::general);
    if(res.ptr != e)
      return 0;
    if(res.ec == std::errc::result_out_of_range) {
      // underflow is harmless (tiny value), overflow is non-finite
      double probe = std::strtod(tok.c_str() + i, nullptr);
      if(std::isinf(probe))
        return 2;
      x = probe;
    } else if(res.ec != std::errc()) {
      return 0;
    }
    v = (tok[0] == '-') ? -x : x;
#else
    std::istringstream is(tok.substr(i));
    is.imbue(std::locale::classic());
    double x = 0;
    is >> x;
    if(is.fail()) {
      // failbit is also set on overflow
      char* end = nullptr;
      double probe = std::strtod(tok.c_str() + i, &end);
      return (end == tok.c_str() + tok.size() && std::isinf(probe)) ? 2 : 0;
    }
    if(is.peek() != std::char_traits<char>::eof())
      return 0;
    v = (tok[0] == '-') ? -x : x;
#endif
    return std::isfinite(v) ? 1 : 2;
  }

  static bool looks_numeric(const std::string& tok)
  {
    if(tok.empty())
      return false;
    char c = tok[0];
    return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
  }

private:
  static bool is_space(char c)
  {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  }

  std::string m_file;
  const std::string& m_text;
  std::size_t m_pos = 0;
  long m_line = 1;
  long m_tok_line = 1;
};

inline std::string medit_read_text(const std::string& filename, const char* binary_what)
{
  if(medit_ends_with_ci(filename, ".meshb") || medit_ends_with_ci(filename, ".solb"))
    throw File_format_error(filename, 0, binary_what);
  std::ifstream in(filename, std::ios::in | std::ios::binary);
  if(!in)
    throw File_format_error(filename, 0, "cannot open file for reading");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(in.bad())
    throw File_format_error(filename, 0, "read error");
  // a binary Medit file starts with the 32-bit integer 1 (either byte order); any NUL byte in the
  // first bytes means the file is not text
  const std::size_t head = text.size() < 256 ? text.size() : 256;
  for(std::size_t i = 0; i < head; ++i)
    if(text[i] == '\0')
      throw File_format_error(filename, 0, binary_what);
  return text;
}

inline void medit_open_for_writing(std::ofstream& out, const std::string& filename)
{
  out.open(filename, std::ios::out | std::ios::trunc);
  if(!out)
    throw File_format_error(filename, 0, "cannot open for writing");
  out.imbue(std::locale::classic());
  out.precision(17);
}

inline void medit_finish_writing(std::ofstream& out, const std::string& filename)
{
  out.flush();
  if(!out)
    throw File_format_error(filename, 0, "write error");
  out.close();
  if(out.fail())
    throw File_format_error(filename, 0, "write error");
}

// number of leading tokens per row, and whether they are floating-point, of the sections that the
// mesh reader skips; width < 0: unknown keyword
inline void medit_skipped_section(const std::string& kw, int dim, int& width, bool& doubles)
{
  doubles = false;
  width = -1;
  if(kw == "ridges" || kw == "requirededges" || kw == "requiredtriangles" || kw == "requiredquadrilaterals" ||
     kw == "requiredtetrahedra" || kw == "requiredhexahedra")
    width = 1;
  else if(kw == "normals" || kw == "tangents") {
    width = dim;
    doubles = true;
  } else if(kw == "normalatvertices" || kw == "tangentatvertices")
    width = 2;
  else if(kw == "tangentatedges" || kw == "normalattrianglevertices" || kw == "normalatquadrilateralvertices")
    width = 3;
  else if(kw == "quadrilaterals")
    width = 5;
  else if(kw == "pyramids")
    width = 6;
  else if(kw == "prisms" || kw == "pentahedra")
    width = 7;
  else if(kw == "hexahedra")
    width = 9;
  // BAMG's (FreeFem++'s savemesh) geometry links: SubDomainFromMesh/FromGeom (type, element,
  // orientation, reference), VertexOnGeometricVertex, EdgeOnGeometricEdge, VertexOnVertex
  // (two indices), VertexOnGeometricEdge and VertexOnEdge (two indices and an abscissa)
  else if(kw == "subdomainfrommesh" || kw == "subdomainfromgeom")
    width = 4;
  else if(kw == "vertexongeometricvertex" || kw == "edgeongeometricedge" || kw == "vertexonvertex")
    width = 2;
  else if(kw == "vertexongeometricedge" || kw == "vertexonedge") {
    width = 3;
    doubles = true;
  }
}

} // namespace internal

/*!
  \ingroup PkgLCTIO
  Reads an ASCII Medit `.mesh` file (`MeshVersionFormatted` 1 or 2, `Dimension` 2 or 3).
  Reads `Vertices`, `Edges`, `Triangles`, `Tetrahedra`, `Corners` and `RequiredVertices`; skips
  `Ridges`, `RequiredEdges`, `Normals`, `NormalAtVertices`, `Tangents`, `TangentAtVertices`,
  `TangentAtEdges`, `Quadrilaterals`, `Hexahedra`, `Prisms` and a few more, and the sections of
  BAMG's flavour that FreeFem++'s `savemesh` writes (`Identifier`, `Geometry`,
  `SubDomainFromMesh`, `VertexOnGeometricEdge`, ...).
  \throws File_format_error naming the file and line on any malformed input.
*/
inline Medit_mesh read_medit_mesh(const std::string& filename)
{
  using internal::Medit_tokenizer;
  const std::string text = internal::medit_read_text(filename, "binary .meshb is not supported");
  Medit_tokenizer tz(filename, text);
  Medit_mesh m;
  bool have_version = false, have_dimension = false, have_vertices = false;
  bool have_edges = false, have_triangles = false, have_tetrahedra = false;
  bool have_corners = false, have_required = false;
  std::string tok;

  auto need_dimension = [&](const std::string& section) {
    if(!have_dimension)
      tz.fail("missing Dimension before section " + section);
  };
  auto need_vertices = [&](const std::string& section) {
    if(!have_vertices)
      tz.fail("section " + section + " before Vertices");
  };
  auto once = [&](bool& flag, const std::string& section) {
    if(flag)
      tz.fail("duplicate section " + section);
    flag = true;
  };

  while(tz.next(tok)) {
    const std::string kw = internal::medit_lower(tok);
    if(!have_version && kw != "meshversionformatted") {
      if(kw == "meshversionunformatted")
        tz.fail("binary .meshb is not supported");
      tz.fail("missing MeshVersionFormatted (found " + internal::medit_quote(tok) + ")");
    }
    if(kw == "end")
      break;
    if(kw == "meshversionformatted") {
      if(have_version)
        tz.fail("duplicate MeshVersionFormatted");
      long long v = tz.read_integer("MeshVersionFormatted");
      if(v != 1 && v != 2)
        tz.fail("unsupported MeshVersionFormatted " + std::to_string(v) + " (1 or 2 expected)");
      have_version = true;
    } else if(kw == "dimension") {
      if(have_dimension)
        tz.fail("duplicate Dimension");
      long long d = tz.read_integer("Dimension");
      if(d != 2 && d != 3)
        tz.fail("unsupported Dimension " + std::to_string(d) + " (2 or 3 expected)");
      m.dimension = static_cast<int>(d);
      have_dimension = true;
    } else if(kw == "vertices") {
      need_dimension("Vertices");
      once(have_vertices, "Vertices");
      const std::size_t n = tz.read_count("Vertices");
      const std::size_t w = static_cast<std::size_t>(m.dimension) + 1;
      m.vertices.reserve(tz.reserve_hint(n, w));
      m.vertex_refs.reserve(tz.reserve_hint(n, w));
      for(std::size_t i = 0; i < n; ++i) {
        std::array<double, 3> p = {{0., 0., 0.}};
        for(int k = 0; k < m.dimension; ++k)
          p[static_cast<std::size_t>(k)] = tz.read_double("Vertices", "coordinate");
        m.vertices.push_back(p);
        m.vertex_refs.push_back(tz.read_int("Vertices"));
      }
    } else if(kw == "edges") {
      need_vertices("Edges");
      once(have_edges, "Edges");
      const std::size_t n = tz.read_count("Edges");
      const std::size_t nv = m.vertices.size();
      m.edges.reserve(tz.reserve_hint(n, 3));
      m.edge_refs.reserve(tz.reserve_hint(n, 3));
      for(std::size_t i = 0; i < n; ++i) {
        std::array<int, 2> e;
        for(int& v : e)
          v = tz.read_vertex_index("Edges", nv);
        m.edges.push_back(e);
        m.edge_refs.push_back(tz.read_int("Edges"));
      }
    } else if(kw == "triangles") {
      need_vertices("Triangles");
      once(have_triangles, "Triangles");
      const std::size_t n = tz.read_count("Triangles");
      const std::size_t nv = m.vertices.size();
      m.triangles.reserve(tz.reserve_hint(n, 4));
      m.triangle_refs.reserve(tz.reserve_hint(n, 4));
      for(std::size_t i = 0; i < n; ++i) {
        std::array<int, 3> t;
        for(int& v : t)
          v = tz.read_vertex_index("Triangles", nv);
        m.triangles.push_back(t);
        m.triangle_refs.push_back(tz.read_int("Triangles"));
      }
    } else if(kw == "tetrahedra") {
      need_vertices("Tetrahedra");
      once(have_tetrahedra, "Tetrahedra");
      const std::size_t n = tz.read_count("Tetrahedra");
      const std::size_t nv = m.vertices.size();
      m.tetrahedra.reserve(tz.reserve_hint(n, 5));
      m.tetrahedron_refs.reserve(tz.reserve_hint(n, 5));
      for(std::size_t i = 0; i < n; ++i) {
        std::array<int, 4> t;
        for(int& v : t)
          v = tz.read_vertex_index("Tetrahedra", nv);
        m.tetrahedra.push_back(t);
        m.tetrahedron_refs.push_back(tz.read_int("Tetrahedra"));
      }
    } else if(kw == "corners" || kw == "requiredvertices") {
      const bool corners = (kw == "corners");
      const std::string section = corners ? "Corners" : "RequiredVertices";
      need_vertices(section);
      once(corners ? have_corners : have_required, section);
      std::vector<int>& out = corners ? m.corners : m.required_vertices;
      const std::size_t n = tz.read_count(section);
      const std::size_t nv = m.vertices.size();
      out.reserve(tz.reserve_hint(n, 1));
      for(std::size_t i = 0; i < n; ++i)
        out.push_back(tz.read_vertex_index(section, nv));
    } else if(kw == "identifier" || kw == "geometry") {
      tz.skip_string(tok); // BAMG's (FreeFem++'s) "Identifier" and "Geometry": a quoted string
    } else {
      int width = -1;
      bool doubles = false;
      internal::medit_skipped_section(kw, m.dimension, width, doubles);
      if(width < 0) {
        if(Medit_tokenizer::looks_numeric(tok))
          tz.fail("expected a keyword, found " + internal::medit_quote(tok) +
                  " (wrong element count in the previous section?)");
        tz.fail("unknown keyword " + internal::medit_quote(tok));
      }
      if(doubles)
        need_dimension(tok);
      const std::size_t n = tz.read_count(tok);
      for(std::size_t i = 0; i < n; ++i) {
        if(doubles) {
          for(int k = 0; k < width; ++k)
            tz.read_double(tok);
        } else {
          for(int k = 0; k < width; ++k)
            tz.read_integer(tok);
        }
      }
    }
  }
  if(!have_version)
    throw File_format_error(filename, tz.line(), "missing MeshVersionFormatted");
  if(!have_dimension)
    throw File_format_error(filename, tz.line(), "missing Dimension");
  if(!have_vertices)
    throw File_format_error(filename, tz.line(), "no Vertices section");
  return m;
}

/*!
  \ingroup PkgLCTIO
  Writes an ASCII Medit `.mesh` file: `MeshVersionFormatted 2`, 1-based indices, 17 significant
  digits. Empty sections are omitted; empty reference vectors are written as 0.
  \throws Invalid_input_error on an inconsistent mesh (bad dimension, index out of range, wrong
  reference-vector size, non-finite coordinate).
  \throws File_format_error(filename, 0, "cannot open for writing") when the file cannot be created.
*/
inline void write_medit_mesh(const std::string& filename, const Medit_mesh& m)
{
  if(m.dimension != 2 && m.dimension != 3)
    throw Invalid_input_error("write_medit_mesh: dimension must be 2 or 3, got " + std::to_string(m.dimension));
  const std::size_t nv = m.vertices.size();
  if(nv > static_cast<std::size_t>(INT_MAX))
    throw Invalid_input_error("write_medit_mesh: too many vertices");
  auto check_refs = [](const std::vector<int>& refs, std::size_t n, const char* what) {
    if(!refs.empty() && refs.size() != n)
      throw Invalid_input_error(std::string("write_medit_mesh: ") + what + " has " + std::to_string(refs.size()) +
                                " entries, expected " + std::to_string(n) + " or 0");
  };
  check_refs(m.vertex_refs, nv, "vertex_refs");
  check_refs(m.edge_refs, m.edges.size(), "edge_refs");
  check_refs(m.triangle_refs, m.triangles.size(), "triangle_refs");
  check_refs(m.tetrahedron_refs, m.tetrahedra.size(), "tetrahedron_refs");
  auto check_index = [nv](int v, const char* what, std::size_t i) {
    if(v < 0 || static_cast<std::size_t>(v) >= nv)
      throw Invalid_input_error(std::string("write_medit_mesh: ") + what + " " + std::to_string(i) +
                                " has vertex index " + std::to_string(v) + " out of range 0.." +
                                std::to_string(nv == 0 ? 0 : nv - 1));
  };
  for(std::size_t i = 0; i < nv; ++i)
    for(int k = 0; k < m.dimension; ++k)
      if(!std::isfinite(m.vertices[i][static_cast<std::size_t>(k)]))
        throw Invalid_input_error("write_medit_mesh: vertex " + std::to_string(i) + " has a non-finite coordinate");
  for(std::size_t i = 0; i < m.edges.size(); ++i)
    for(int v : m.edges[i]) check_index(v, "edge", i);
  for(std::size_t i = 0; i < m.triangles.size(); ++i)
    for(int v : m.triangles[i]) check_index(v, "triangle", i);
  for(std::size_t i = 0; i < m.tetrahedra.size(); ++i)
    for(int v : m.tetrahedra[i]) check_index(v, "tetrahedron", i);
  for(std::size_t i = 0; i < m.corners.size(); ++i)
    check_index(m.corners[i], "corner", i);
  for(std::size_t i = 0; i < m.required_vertices.size(); ++i)
    check_index(m.required_vertices[i], "required vertex", i);

  std::ofstream out;
  internal::medit_open_for_writing(out, filename);
  auto ref = [](const std::vector<int>& refs, std::size_t i) { return refs.empty() ? 0 : refs[i]; };

  out << "MeshVersionFormatted 2\n\nDimension " << m.dimension << "\n\nVertices\n" << nv << "\n";
  for(std::size_t i = 0; i < nv; ++i) {
    for(int k = 0; k < m.dimension; ++k)
      out << m.vertices[i][static_cast<std::size_t>(k)] << ' ';
    out << ref(m.vertex_refs, i) << '\n';
  }
  if(!m.edges.empty()) {
    out << "\nEdges\n" << m.edges.size() << "\n";
    for(std::size_t i = 0; i < m.edges.size(); ++i)
      out << m.edges[i][0] + 1 << ' ' << m.edges[i][1] + 1 << ' ' << ref(m.edge_refs, i) << '\n';
  }
  if(!m.triangles.empty()) {
    out << "\nTriangles\n" << m.triangles.size() << "\n";
    for(std::size_t i = 0; i < m.triangles.size(); ++i) {
      const auto& t = m.triangles[i];
      out << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << ' ' << ref(m.triangle_refs, i) << '\n';
    }
  }
  if(!m.tetrahedra.empty()) {
    out << "\nTetrahedra\n" << m.tetrahedra.size() << "\n";
    for(std::size_t i = 0; i < m.tetrahedra.size(); ++i) {
      const auto& t = m.tetrahedra[i];
      out << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << ' ' << t[3] + 1 << ' '
          << ref(m.tetrahedron_refs, i) << '\n';
    }
  }
  if(!m.corners.empty()) {
    out << "\nCorners\n" << m.corners.size() << "\n";
    for(int v : m.corners)
      out << v + 1 << '\n';
  }
  if(!m.required_vertices.empty()) {
    out << "\nRequiredVertices\n" << m.required_vertices.size() << "\n";
    for(int v : m.required_vertices)
      out << v + 1 << '\n';
  }
  out << "\nEnd\n";
  internal::medit_finish_writing(out, filename);
}

/*!
  \ingroup PkgLCTIO
  Reads the `SolAtVertices` section of an ASCII Medit `.sol` file. Other `SolAt...` sections are
  skipped.
  \throws File_format_error naming the file and line on any malformed input (unknown type code,
  non-finite value, truncation, wrong count, missing `SolAtVertices`).
*/
inline Medit_sol read_medit_sol(const std::string& filename)
{
  using internal::Medit_tokenizer;
  const std::string text = internal::medit_read_text(filename, "binary .solb is not supported");
  Medit_tokenizer tz(filename, text);
  Medit_sol s;
  bool have_version = false, have_dimension = false, have_sol = false;
  std::string tok;

  // reads `ntypes type1 ... typeN` and returns the number of values per row
  auto read_types = [&](const std::string& section, std::vector<int>& types) -> std::size_t {
    const long long nt = tz.read_integer(section, "a number of solution types");
    if(nt < 1 || nt > 10000)
      tz.fail("invalid number of solution types " + std::to_string(nt) + " in section " + section);
    std::size_t width = 0;
    for(long long k = 0; k < nt; ++k) {
      const long long t = tz.read_integer(section, "a solution type code");
      switch(t) {
        case 1: width += 1; break;
        case 2: width += static_cast<std::size_t>(s.dimension); break;
        case 3: width += static_cast<std::size_t>(s.dimension * (s.dimension + 1) / 2); break;
        default:
          tz.fail("unknown solution type code " + std::to_string(t) + " in section " + section +
                  " (1 scalar, 2 vector, 3 symmetric tensor)");
      }
      types.push_back(static_cast<int>(t));
    }
    return width;
  };

  while(tz.next(tok)) {
    const std::string kw = internal::medit_lower(tok);
    if(!have_version && kw != "meshversionformatted")
      tz.fail("missing MeshVersionFormatted (found " + internal::medit_quote(tok) + ")");
    if(kw == "end")
      break;
    if(kw == "meshversionformatted") {
      if(have_version)
        tz.fail("duplicate MeshVersionFormatted");
      long long v = tz.read_integer("MeshVersionFormatted");
      if(v != 1 && v != 2)
        tz.fail("unsupported MeshVersionFormatted " + std::to_string(v) + " (1 or 2 expected)");
      have_version = true;
    } else if(kw == "dimension") {
      if(have_dimension)
        tz.fail("duplicate Dimension");
      long long d = tz.read_integer("Dimension");
      if(d != 2 && d != 3)
        tz.fail("unsupported Dimension " + std::to_string(d) + " (2 or 3 expected)");
      s.dimension = static_cast<int>(d);
      have_dimension = true;
    } else if(kw.compare(0, 5, "solat") == 0 &&
              (kw == "solatvertices" || kw == "solatedges" || kw == "solattriangles" ||
               kw == "solatquadrilaterals" || kw == "solattetrahedra" || kw == "solatpentahedra" ||
               kw == "solatprisms" || kw == "solathexahedra")) {
      if(!have_dimension)
        tz.fail("missing Dimension before section " + tok);
      const bool at_vertices = (kw == "solatvertices");
      const std::string section = at_vertices ? std::string("SolAtVertices") : tok;
      if(at_vertices && have_sol)
        tz.fail("duplicate section SolAtVertices");
      const std::size_t n = tz.read_count(section);
      std::vector<int> types;
      const std::size_t width = read_types(section, types);
      if(at_vertices) {
        have_sol = true;
        s.types = types;
        s.n_vertices = n;
        // guard the multiplication against overflow; truncation is detected while reading
        const std::size_t cap = tz.remaining() / 2 + 1;
        s.values.reserve(n > cap / width ? cap : n * width);
      }
      for(std::size_t i = 0; i < n; ++i)
        for(std::size_t k = 0; k < width; ++k) {
          double v = tz.read_double(section, "value");
          if(at_vertices)
            s.values.push_back(v);
        }
    } else if(kw == "identifier") {
      tz.skip_string(tok);
    } else if(Medit_tokenizer::looks_numeric(tok)) {
      tz.fail("expected a keyword, found " + internal::medit_quote(tok) +
              " (count mismatch: more values than announced in the previous section?)");
    } else {
      tz.fail("unknown keyword " + internal::medit_quote(tok));
    }
  }
  if(!have_version)
    throw File_format_error(filename, tz.line(), "missing MeshVersionFormatted");
  if(!have_dimension)
    throw File_format_error(filename, tz.line(), "missing Dimension");
  if(!have_sol)
    throw File_format_error(filename, tz.line(), "no SolAtVertices section");
  return s;
}

/*!
  \ingroup PkgLCTIO
  Writes an ASCII Medit `.sol` file with one `SolAtVertices` section, 17 significant digits.
  \throws Invalid_input_error on an inconsistent `Medit_sol` (dimension, type code, value count, non-finite value).
  \throws File_format_error(filename, 0, "cannot open for writing") when the file cannot be created.
*/
inline void write_medit_sol(const std::string& filename, const Medit_sol& s)
{
  if(s.dimension != 2 && s.dimension != 3)
    throw Invalid_input_error("write_medit_sol: dimension must be 2 or 3, got " + std::to_string(s.dimension));
  if(s.types.empty())
    throw Invalid_input_error("write_medit_sol: no solution types");
  const std::size_t w = static_cast<std::size_t>(s.components_per_vertex());
  if(s.values.size() / w != s.n_vertices || s.values.size() % w != 0)
    throw Invalid_input_error("write_medit_sol: " + std::to_string(s.values.size()) + " values for " +
                              std::to_string(s.n_vertices) + " vertices with " + std::to_string(w) +
                              " components each");
  for(std::size_t i = 0; i < s.values.size(); ++i)
    if(!std::isfinite(s.values[i]))
      throw Invalid_input_error("write_medit_sol: non-finite value at vertex " + std::to_string(i / w));

  std::ofstream out;
  internal::medit_open_for_writing(out, filename);
  out << "MeshVersionFormatted 2\n\nDimension " << s.dimension << "\n\nSolAtVertices\n" << s.n_vertices << "\n"
      << s.types.size();
  for(int t : s.types)
    out << ' ' << t;
  out << "\n\n";
  for(std::size_t i = 0; i < s.n_vertices; ++i) {
    for(std::size_t k = 0; k < w; ++k) {
      if(k)
        out << ' ';
      out << s.values[i * w + k];
    }
    out << '\n';
  }
  out << "\nEnd\n";
  internal::medit_finish_writing(out, filename);
}

/*!
  \ingroup PkgLCTIO
  Row-major 2x2 symmetric tensors (a, b, b, c) from a 2D `.sol` with a single symmetric-tensor
  field stored as m11 m12 m22.
  \throws Invalid_input_error if `s.types != {3}`, `s.dimension != 2` or the value count is wrong.
*/
inline std::vector<std::array<double, 4>> sol_to_tensors_2(const Medit_sol& s)
{
  if(s.dimension != 2 || s.types.size() != 1 || s.types[0] != 3)
    throw Invalid_input_error("sol_to_tensors_2: expected a 2D solution with a single symmetric tensor field");
  if(s.values.size() / 3 != s.n_vertices || s.values.size() % 3 != 0)
    throw Invalid_input_error("sol_to_tensors_2: value count does not match 3 * n_vertices");
  std::vector<std::array<double, 4>> r(s.n_vertices);
  for(std::size_t i = 0; i < s.n_vertices; ++i) {
    const double* v = s.values.data() + 3 * i;
    r[i] = {{v[0], v[1], v[1], v[2]}};
  }
  return r;
}

/*!
  \ingroup PkgLCTIO
  Row-major 3x3 symmetric tensors from a 3D `.sol` with a single symmetric-tensor field stored as
  m11 m12 m22 m13 m23 m33.
  \throws Invalid_input_error if `s.types != {3}`, `s.dimension != 3` or the value count is wrong.
*/
inline std::vector<std::array<double, 9>> sol_to_tensors_3(const Medit_sol& s)
{
  if(s.dimension != 3 || s.types.size() != 1 || s.types[0] != 3)
    throw Invalid_input_error("sol_to_tensors_3: expected a 3D solution with a single symmetric tensor field");
  if(s.values.size() / 6 != s.n_vertices || s.values.size() % 6 != 0)
    throw Invalid_input_error("sol_to_tensors_3: value count does not match 6 * n_vertices");
  std::vector<std::array<double, 9>> r(s.n_vertices);
  for(std::size_t i = 0; i < s.n_vertices; ++i) {
    const double* v = s.values.data() + 6 * i;
    const double m11 = v[0], m12 = v[1], m22 = v[2], m13 = v[3], m23 = v[4], m33 = v[5];
    r[i] = {{m11, m12, m13, m12, m22, m23, m13, m23, m33}};
  }
  return r;
}

/*!
  \ingroup PkgLCTIO
  2D `.sol` with one symmetric tensor field (m11 m12 m22) from row-major 2x2 tensors; the
  off-diagonal entry written is the mean of the two off-diagonal entries.
*/
inline Medit_sol tensors_to_sol_2(const std::vector<std::array<double, 4>>& t)
{
  Medit_sol s;
  s.dimension = 2;
  s.types = {3};
  s.n_vertices = t.size();
  s.values.reserve(3 * t.size());
  for(const auto& m : t) {
    s.values.push_back(m[0]);
    s.values.push_back(0.5 * (m[1] + m[2]));
    s.values.push_back(m[3]);
  }
  return s;
}

/*!
  \ingroup PkgLCTIO
  3D `.sol` with one symmetric tensor field (m11 m12 m22 m13 m23 m33) from row-major 3x3 tensors;
  each off-diagonal entry written is the mean of the two symmetric entries.
*/
inline Medit_sol tensors_to_sol_3(const std::vector<std::array<double, 9>>& t)
{
  Medit_sol s;
  s.dimension = 3;
  s.types = {3};
  s.n_vertices = t.size();
  s.values.reserve(6 * t.size());
  for(const auto& m : t) {
    s.values.push_back(m[0]);                  // m11
    s.values.push_back(0.5 * (m[1] + m[3]));   // m12
    s.values.push_back(m[4]);                  // m22
    s.values.push_back(0.5 * (m[2] + m[6]));   // m13
    s.values.push_back(0.5 * (m[5] + m[7]));   // m23
    s.values.push_back(m[8]);                  // m33
  }
  return s;
}

} // namespace IO
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_IO_MEDIT_H
