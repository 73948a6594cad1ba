// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_IO_GMSH_H
#define CGAL_LCT_IO_GMSH_H

#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/LCT/Exceptions.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <locale>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {
namespace IO {

namespace internal {

// dimension and node count of the Gmsh element types up to fifth order; false for other codes
inline bool gmsh_element_info(long long type, int& dim, int& nodes)
{
  struct Row { int type, dim, nodes; };
  static const Row rows[] = {
    {1, 1, 2},   {2, 2, 3},   {3, 2, 4},   {4, 3, 4},   {5, 3, 8},   {6, 3, 6},   {7, 3, 5},
    {8, 1, 3},   {9, 2, 6},   {10, 2, 9},  {11, 3, 10}, {12, 3, 27}, {13, 3, 18}, {14, 3, 14},
    {15, 0, 1},  {16, 2, 8},  {17, 3, 20}, {18, 3, 15}, {19, 3, 13}, {20, 2, 9},  {21, 2, 10},
    {22, 2, 12}, {23, 2, 15}, {24, 2, 15}, {25, 2, 21}, {26, 1, 4},  {27, 1, 5},  {28, 1, 6},
    {29, 3, 20}, {30, 3, 35}, {31, 3, 56}, {92, 3, 64}, {93, 3, 125}};
  for(const Row& r : rows)
    if(r.type == type) {
      dim = r.dim;
      nodes = r.nodes;
      return true;
    }
  return false;
}

// "a node tag", "an element count"
inline std::string gmsh_a(const std::string& what)
{
  const char c = what.empty() ? 'x' : what[0];
  return (c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u' ? "an " : "a ") + what;
}

inline std::string gmsh_element_name(long long type)
{
  switch(type) {
    case 1: return "line";
    case 2: return "triangle";
    case 3: return "quadrangle";
    case 4: return "tetrahedron";
    case 5: return "hexahedron";
    case 6: return "prism";
    case 7: return "pyramid";
    case 15: return "point";
    default: return "higher-order element";
  }
}

// Cursor over the bytes of a .msh file: whitespace-separated ASCII tokens with 1-based line
// numbers, and native-order binary values for the data of binary files. Errors in binary data
// name the byte offset instead of a line.
class Gmsh_cursor
{
public:
  Gmsh_cursor(const std::string& file, const std::string& text) : m_file(file), m_text(text) {}

  bool binary = false; // data of $Entities, $Nodes and $Elements are binary

  bool next(std::string& tok)
  {
    skip_space();
    if(m_pos >= m_text.size())
      return false;
    const std::size_t b = m_pos;
    while(m_pos < m_text.size() && !is_space(m_text[m_pos]))
      ++m_pos;
    tok.assign(m_text, b, m_pos - b);
    m_tok_line = m_line;
    m_tok_pos = b;
    return true;
  }

  long line() const { return m_tok_line; }
  const std::string& file() const { return m_file; }
  std::size_t remaining() const { return m_text.size() - m_pos; }

  // line to store for an error reported later (0 in binary files)
  long error_line() const { return m_in_binary_file ? 0 : m_tok_line; }
  std::string error_where() const
  {
    return m_in_binary_file ? " (byte " + std::to_string(m_tok_pos) + ")" : std::string();
  }
  void set_binary_file() { m_in_binary_file = true; }
  bool in_binary_file() const { return m_in_binary_file; }

  [[noreturn]] void fail(const std::string& what) const
  {
    throw File_format_error(m_file, error_line(), what + error_where());
  }

  void need(std::string& tok, const std::string& section)
  {
    if(!next(tok))
      fail("unexpected end of file in section " + section);
  }

  // the rest of the current line, without the line break (ASCII only)
  std::string rest_of_line()
  {
    const std::size_t b = m_pos;
    while(m_pos < m_text.size() && m_text[m_pos] != '\n')
      ++m_pos;
    std::string r(m_text, b, m_pos - b);
    if(!r.empty() && r.back() == '\r')
      r.pop_back();
    return r;
  }

  // after the last token of an ASCII line followed by binary data: consumes up to and including
  // the line break
  void end_of_line(const std::string& section)
  {
    while(m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t' || m_text[m_pos] == '\r'))
      ++m_pos;
    if(m_pos >= m_text.size() || m_text[m_pos] != '\n')
      fail("expected a line break before the binary data of section " + section);
    ++m_pos;
    ++m_line;
  }

  // advances past the token `end` (e.g. "$EndNodeData"); false if there is none
  bool skip_to(const std::string& end)
  {
    std::size_t p = m_pos;
    for(;;) {
      p = m_text.find(end, p);
      if(p == std::string::npos)
        return false;
      const std::size_t e = p + end.size();
      if((p == 0 || is_space(m_text[p - 1])) && (e == m_text.size() || is_space(m_text[e])))
        break;
      p = e;
    }
    for(std::size_t i = m_pos; i < p; ++i)
      if(m_text[i] == '\n')
        ++m_line;
    m_pos = p + end.size();
    m_tok_pos = p;
    m_tok_line = m_line;
    return true;
  }

  // --- values that are ASCII tokens or binary data depending on `binary`

  // a C `int` (4 bytes in binary files)
  int get_int(const std::string& section, const char* what)
  {
    if(binary) {
      std::int32_t v = 0;
      read_raw(&v, sizeof v, section, what);
      return static_cast<int>(v);
    }
    const long long v = read_integer(section, what);
    if(v < INT_MIN || v > INT_MAX)
      fail(std::string(what) + " " + std::to_string(v) + " out of range in section " + section);
    return static_cast<int>(v);
  }

  // a `size_t` (8 bytes in binary files): a count or a tag, >= 0
  long long get_size(const std::string& section, const char* what)
  {
    if(binary) {
      std::uint64_t v = 0;
      read_raw(&v, sizeof v, section, what);
      if(v > static_cast<std::uint64_t>(LLONG_MAX))
        fail(std::string(what) + " " + std::to_string(v) + " out of range in section " + section);
      return static_cast<long long>(v);
    }
    const long long v = read_integer(section, what);
    if(v < 0)
      fail("negative " + std::string(what) + " " + std::to_string(v) + " in section " + section);
    return v;
  }

  // finite_only: NaN and infinities are errors (coordinates); otherwise they are accepted
  // (bounding boxes and other values that are not used)
  double get_double(const std::string& section, const char* what, bool finite_only)
  {
    double v = 0;
    if(binary) {
      read_raw(&v, sizeof v, section, what);
      if(finite_only && !std::isfinite(v))
        fail(std::string("non-finite ") + what + " in section " + section);
      return v;
    }
    std::string tok;
    need(tok, section);
    const int st = Medit_tokenizer::parse_double(tok, v);
    if(st == 0)
      fail("expected " + gmsh_a(what) + " in section " + section + ", found " + medit_quote(tok));
    if(st == 2 && finite_only)
      fail(std::string("non-finite ") + what + " " + medit_quote(tok) + " in section " + section);
    return v;
  }

  long long read_integer(const std::string& section, const char* what)
  {
    std::string tok;
    need(tok, section);
    long long v = 0;
    if(!Medit_tokenizer::parse_integer(tok, v))
      fail("expected " + gmsh_a(what) + " in section " + section + ", found " + medit_quote(tok));
    return v;
  }

  // `count` items of at least `ascii_bytes` (ASCII) or exactly `binary_bytes` (binary) each must
  // fit in the rest of the file: guards the allocations against absurd counts
  void check_count(long long count, std::size_t ascii_bytes, std::size_t binary_bytes, const std::string& section,
                   const char* what)
  {
    const std::size_t per = binary ? binary_bytes : ascii_bytes;
    if(count < 0 || (per > 0 && static_cast<unsigned long long>(count) > remaining() / per))
      fail(std::string(what) + " " + std::to_string(count) + " in section " + section +
           " is more than the rest of the file can hold (truncated file or bad count)");
  }

  // 4-byte integer right after the ASCII header of a binary file
  std::int32_t read_marker(const std::string& section)
  {
    std::int32_t v = 0;
    read_raw(&v, sizeof v, section, "binary marker");
    return v;
  }

private:
  void read_raw(void* dst, std::size_t n, const std::string& section, const std::string& what)
  {
    m_tok_pos = m_pos;
    if(remaining() < n)
      fail("unexpected end of file in section " + section + " (reading " + gmsh_a(what) + ")");
    std::memcpy(dst, m_text.data() + m_pos, n);
    m_pos += n;
  }

  void skip_space()
  {
    while(m_pos < m_text.size() && is_space(m_text[m_pos])) {
      if(m_text[m_pos] == '\n')
        ++m_line;
      ++m_pos;
    }
  }

  static bool is_space(char c)
  {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  }

  std::string m_file;
  const std::string& m_text;
  std::size_t m_pos = 0;
  long m_line = 1;
  long m_tok_line = 1;
  std::size_t m_tok_pos = 0;
  bool m_in_binary_file = false;
};

// node tag -> 0-based vertex index
class Gmsh_node_index
{
public:
  // `tags` in file order; vertices are numbered by increasing tag. Returns the permutation:
  // order[i] = file position of vertex i. `duplicate` receives a repeated tag (0 if none).
  std::vector<std::size_t> build(const std::vector<long long>& tags, long long& duplicate)
  {
    duplicate = 0;
    std::vector<std::size_t> order(tags.size());
    for(std::size_t i = 0; i < order.size(); ++i)
      order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return tags[a] < tags[b]; });
    m_sorted.resize(tags.size());
    for(std::size_t i = 0; i < order.size(); ++i) {
      m_sorted[i] = tags[order[i]];
      if(i > 0 && m_sorted[i] == m_sorted[i - 1] && duplicate == 0)
        duplicate = m_sorted[i];
    }
    m_dense.clear();
    if(!m_sorted.empty()) {
      m_min = m_sorted.front();
      const unsigned long long range = static_cast<unsigned long long>(m_sorted.back() - m_min) + 1;
      if(range <= 4 * static_cast<unsigned long long>(m_sorted.size()) + 1024) {
        m_dense.assign(static_cast<std::size_t>(range), -1);
        for(std::size_t i = 0; i < m_sorted.size(); ++i)
          m_dense[static_cast<std::size_t>(m_sorted[i] - m_min)] = static_cast<int>(i);
      }
    }
    return order;
  }

  // -1 if absent
  int find(long long tag) const
  {
    if(!m_dense.empty()) {
      if(tag < m_min || static_cast<unsigned long long>(tag - m_min) >= m_dense.size())
        return -1;
      return m_dense[static_cast<std::size_t>(tag - m_min)];
    }
    auto it = std::lower_bound(m_sorted.begin(), m_sorted.end(), tag);
    if(it == m_sorted.end() || *it != tag)
      return -1;
    return static_cast<int>(it - m_sorted.begin());
  }

private:
  std::vector<long long> m_sorted;
  std::vector<int> m_dense;
  long long m_min = 0;
};

// elements of one supported type, with their tags and blocks, before sorting by tag
template <std::size_t N>
struct Gmsh_raw_elements
{
  std::vector<std::array<int, N>> nodes;
  std::vector<long long> tags;
  std::vector<int> blocks;
};

// where elements come from: an entity (4.1) or a physical/elementary pair (2.2)
struct Gmsh_block
{
  int dim = 0;
  int entity = 0;
  std::vector<int> physicals;
};

inline std::string gmsh_lower(const std::string& s) { return medit_lower(s); }

inline void gmsh_open_for_writing(std::ofstream& out, const std::string& filename)
{
  out.open(filename, std::ios::out | std::ios::trunc | std::ios::binary);
  if(!out)
    throw File_format_error(filename, 0, "cannot open for writing");
  out.imbue(std::locale::classic());
  out.precision(17);
}

template <typename T>
void gmsh_put(std::ofstream& out, T v)
{
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}

} // namespace internal

/*!
  \ingroup PkgLCTIO
  Reads a Gmsh `.msh` file, MSH 4.1 (ASCII or binary, `data-size` 8, in the byte order of the
  machine) or MSH 2.2 (ASCII; versions 2.0 and 2.1 too), into the same `Medit_mesh` image as
  `read_medit_mesh()`, so that both formats are handled alike:

  - vertices are the nodes, numbered by increasing node tag (tags need not be contiguous);
  - elements of type 1 (line), 2 (triangle) and 4 (tetrahedron) become `edges`, `triangles`
    and `tetrahedra`, each list sorted by element tag; node order is kept (Gmsh and Medit orient
    triangles and tetrahedra alike);
  - the reference of an element is the first physical tag of its entity (MSH 2.2: its physical
    tag when not 0); an element whose entity is in no physical group gets the entity
    (elementary) tag (in MSH 2.2, where physical tag 0 means none, reference 0 cannot be told
    from no physical group: use MSH 4.1 for meshes with references 0);
  - point elements (type 15) give vertex references (the same rule) and `corners`: the node of
    a point element is a corner, unless its entity belongs to one of the point physical groups
    named `Corners`, `RequiredVertices` or `VertexReferences` that `write_gmsh_msh()` writes: then
    it is a corner or a required vertex exactly when its entity is in `Corners` or
    `RequiredVertices`, and its reference is the entity's other physical tag (0 if none). Vertices
    without a point element have reference 0;
  - `dimension` is 3 if there are tetrahedra or a node has a nonzero z, else 2.

  Other element types of a lower dimension than the highest one in the file (for instance the
  quadrangles on the boundary of a prism layer, or points of a higher-order mesh) are skipped; if
  the highest-dimensional elements are not all lines, triangles or tetrahedra (quadrangles,
  hexahedra, prisms, pyramids, higher-order elements) the file is refused. Sections other than
  `$MeshFormat`, `$PhysicalNames`, `$Entities`, `$Nodes` and `$Elements` are skipped; partitioned
  meshes (`$PartitionedEntities`) are refused. In MSH 2.2, an element listed once per physical
  group it belongs to is read once per listing.
  \throws File_format_error naming the file and the line (the byte offset in binary data) on any
  malformed input: missing file, unsupported version or file type, missing, duplicate or misplaced
  section, truncation, bad or absurd count, count mismatch, non-numeric token, non-finite
  coordinate, node tag out of the announced range, duplicate node tag, element node missing from
  `$Nodes`, undeclared entity, unknown or unsupported element type.
*/
inline Medit_mesh read_gmsh_msh(const std::string& filename)
{
  using internal::Gmsh_cursor;
  std::string text;
  {
    std::ifstream in(filename, std::ios::in | std::ios::binary);
    if(!in)
      throw File_format_error(filename, 0, "cannot open file for reading");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if(in.bad())
      throw File_format_error(filename, 0, "read error");
  }
  Gmsh_cursor c(filename, text);
  std::string tok;

  bool have_format = false, have_names = false, have_entities = false, have_nodes = false, have_elements = false;
  int version = 4; // 4: MSH 4.1, 2: MSH 2.x
  std::map<std::pair<int, int>, std::string> names;        // (dim, physical tag) -> name
  std::map<std::pair<int, int>, std::vector<int>> entities; // (dim, entity tag) -> physical tags
  std::vector<long long> node_tags;
  std::vector<std::array<double, 3>> node_xyz;
  internal::Gmsh_node_index index;
  std::vector<internal::Gmsh_block> blocks;
  std::map<std::array<int, 3>, int> v2_blocks; // MSH 2.2: (dim, physical, elementary) -> block
  internal::Gmsh_raw_elements<1> points;
  internal::Gmsh_raw_elements<2> lines;
  internal::Gmsh_raw_elements<3> tris;
  internal::Gmsh_raw_elements<4> tets;
  // unsupported element types: the first seen per dimension (type, line, where)
  int max_dim = -1;
  struct Unsupported { long long type = 0; long line = 0; std::string where; };
  std::array<Unsupported, 4> unsupported;

  auto expect_end = [&](const std::string& section) {
    const std::string end = "$End" + section.substr(1);
    if(!c.next(tok))
      c.fail("unexpected end of file: missing " + end);
    if(tok != end)
      c.fail("expected " + end + ", found " + internal::medit_quote(tok) + " (bad count in section " + section + "?)");
  };
  auto once = [&](bool& flag, const std::string& section) {
    if(flag)
      c.fail("duplicate section " + section);
    flag = true;
  };

  // one element of a supported type; `nodes` are tags
  auto node_of = [&](long long t, const std::string& section) -> int {
    const int v = index.find(t);
    if(v < 0)
      c.fail("element node tag " + std::to_string(t) + " is not in $Nodes (section " + section + ")");
    return v;
  };

  while(c.next(tok)) {
    if(!have_format) {
      if(tok != "$MeshFormat")
        c.fail("not a Gmsh file: $MeshFormat expected first, found " + internal::medit_quote(tok));
      const std::string section = tok;
      std::string ver;
      c.need(ver, section);
      if(ver == "4.1")
        version = 4;
      else if(ver == "2.2" || ver == "2.1" || ver == "2.0" || ver == "2")
        version = 2;
      else
        c.fail("unsupported MSH version " + internal::medit_quote(ver) + " (4.1 or 2.2 expected)");
      const long long file_type = c.read_integer(section, "file type");
      if(file_type != 0 && file_type != 1)
        c.fail("unsupported file type " + std::to_string(file_type) + " (0 ASCII, 1 binary)");
      const long long data_size = c.read_integer(section, "data size");
      if(data_size != 8)
        c.fail("unsupported data size " + std::to_string(data_size) + " (8 expected)");
      if(file_type == 1) {
        if(version == 2)
          c.fail("binary MSH 2 files are not supported (save as MSH 4.1, or MSH 2.2 ASCII)");
        c.end_of_line(section);
        c.set_binary_file();
        const std::int32_t one = c.read_marker(section);
        if(one != 1) {
          std::int32_t swapped = 1;
          unsigned char* b = reinterpret_cast<unsigned char*>(&swapped);
          std::swap(b[0], b[3]);
          std::swap(b[1], b[2]);
          if(one == swapped)
            c.fail("binary file in the other byte order (written on a big-endian machine?) is not supported");
          c.fail("bad binary header: the integer 1 expected after the format line");
        }
      }
      expect_end(section);
      have_format = true;
      continue;
    }
    if(tok == "$MeshFormat")
      c.fail("duplicate section $MeshFormat");
    if(tok.size() < 2 || tok[0] != '$')
      c.fail("expected a section ($Name), found " + internal::medit_quote(tok) +
             (internal::Medit_tokenizer::looks_numeric(tok)
                ? " (more data than the count of the previous section announced?)"
                : ""));
    if(tok.compare(0, 4, "$End") == 0)
      c.fail("unexpected " + internal::medit_quote(tok) + " without its section");
    const std::string section = tok;
    if(section == "$PhysicalNames") {
      once(have_names, section);
      const long long n = c.read_integer(section, "count");
      if(n < 0)
        c.fail("negative count " + std::to_string(n) + " in section " + section);
      c.check_count(n, 7, 7, section, "count");
      for(long long i = 0; i < n; ++i) {
        const int dim = c.get_int(section, "dimension");
        if(dim < 0 || dim > 3)
          c.fail("dimension " + std::to_string(dim) + " out of range 0..3 in section " + section);
        const int tag = c.get_int(section, "physical tag");
        std::string rest = c.rest_of_line();
        const std::size_t q0 = rest.find('"');
        const std::size_t q1 = q0 == std::string::npos ? q0 : rest.find('"', q0 + 1);
        if(q1 == std::string::npos)
          c.fail("expected a quoted name in section " + section + ", found " + internal::medit_quote(rest));
        for(std::size_t k = 0; k < q0; ++k)
          if(rest[k] != ' ' && rest[k] != '\t')
            c.fail("expected a quoted name in section " + section + ", found " + internal::medit_quote(rest));
        names[{dim, tag}] = rest.substr(q0 + 1, q1 - q0 - 1);
      }
      expect_end(section);
    } else if(section == "$Entities" && version == 4) {
      once(have_entities, section);
      if(have_nodes)
        c.fail("section $Entities after $Nodes");
      c.binary = c.in_binary_file();
      if(c.binary)
        c.end_of_line(section);
      long long counts[4];
      for(long long& n : counts)
        n = c.get_size(section, "entity count");
      for(int dim = 0; dim < 4; ++dim) {
        c.check_count(counts[dim], dim == 0 ? 10 : 18, dim == 0 ? 36 : 68, section, "entity count");
        for(long long i = 0; i < counts[dim]; ++i) {
          const int tag = c.get_int(section, "entity tag");
          for(int k = 0; k < (dim == 0 ? 3 : 6); ++k)
            c.get_double(section, "coordinate", false);
          const long long np = c.get_size(section, "number of physical tags");
          c.check_count(np, 2, 4, section, "number of physical tags");
          std::vector<int> phys;
          for(long long k = 0; k < np; ++k)
            phys.push_back(c.get_int(section, "physical tag"));
          if(dim > 0) {
            const long long nb = c.get_size(section, "number of bounding entities");
            c.check_count(nb, 2, 4, section, "number of bounding entities");
            for(long long k = 0; k < nb; ++k)
              c.get_int(section, "bounding entity tag");
          }
          if(!entities.emplace(std::make_pair(dim, tag), phys).second)
            c.fail("duplicate entity (dimension " + std::to_string(dim) + ", tag " + std::to_string(tag) +
                   ") in section " + section);
        }
      }
      c.binary = false;
      expect_end(section);
    } else if(section == "$Nodes") {
      once(have_nodes, section);
      c.binary = c.in_binary_file();
      if(version == 4) {
        if(c.binary)
          c.end_of_line(section);
        const long long nblocks = c.get_size(section, "block count");
        const long long nnodes = c.get_size(section, "node count");
        const long long min_tag = c.get_size(section, "node tag");
        const long long max_tag = c.get_size(section, "node tag");
        c.check_count(nblocks, 8, 20, section, "block count");
        c.check_count(nnodes, 8, 32, section, "node count");
        if(nnodes > INT_MAX)
          c.fail("too many nodes (" + std::to_string(nnodes) + ") in section " + section);
        if(nnodes > 0 && (min_tag < 1 || max_tag < min_tag))
          c.fail("bad node tag range " + std::to_string(min_tag) + ".." + std::to_string(max_tag) + " in section " +
                 section);
        node_tags.reserve(static_cast<std::size_t>(nnodes));
        node_xyz.reserve(static_cast<std::size_t>(nnodes));
        long long total = 0;
        for(long long b = 0; b < nblocks; ++b) {
          const int dim = c.get_int(section, "entity dimension");
          if(dim < 0 || dim > 3)
            c.fail("entity dimension " + std::to_string(dim) + " out of range 0..3 in section " + section);
          const int etag = c.get_int(section, "entity tag");
          const int parametric = c.get_int(section, "parametric flag");
          if(parametric != 0 && parametric != 1)
            c.fail("parametric flag " + std::to_string(parametric) + " (0 or 1 expected) in section " + section);
          const long long n = c.get_size(section, "node count");
          const std::size_t extra = parametric ? static_cast<std::size_t>(dim) : 0;
          c.check_count(n, 8 + 2 * extra, 32 + 8 * extra, section, "node count");
          if(have_entities && entities.find({dim, etag}) == entities.end())
            c.fail("node block on entity (dimension " + std::to_string(dim) + ", tag " + std::to_string(etag) +
                   ") that $Entities does not declare");
          if(n > nnodes - total)
            c.fail("the node blocks hold more than the " + std::to_string(nnodes) + " nodes announced in section " +
                   section);
          total += n;
          for(long long k = 0; k < n; ++k) {
            const long long t = c.get_size(section, "node tag");
            if(t < min_tag || t > max_tag || t < 1)
              c.fail("node tag " + std::to_string(t) + " outside the announced range " + std::to_string(min_tag) +
                     ".." + std::to_string(max_tag) + " in section " + section);
            node_tags.push_back(t);
          }
          for(long long k = 0; k < n; ++k) {
            std::array<double, 3> p;
            for(double& x : p)
              x = c.get_double(section, "coordinate", true);
            for(std::size_t e = 0; e < extra; ++e)
              c.get_double(section, "parametric coordinate", false);
            node_xyz.push_back(p);
          }
        }
        if(total != nnodes)
          c.fail("section " + section + " announces " + std::to_string(nnodes) + " nodes, its blocks hold " +
                 std::to_string(total));
      } else {
        const long long n = c.get_size(section, "node count");
        c.check_count(n, 8, 8, section, "node count");
        if(n > INT_MAX)
          c.fail("too many nodes (" + std::to_string(n) + ") in section " + section);
        node_tags.reserve(static_cast<std::size_t>(n));
        node_xyz.reserve(static_cast<std::size_t>(n));
        for(long long k = 0; k < n; ++k) {
          const long long t = c.get_size(section, "node tag");
          if(t < 1)
            c.fail("node tag 0 in section " + section + " (tags start at 1)");
          node_tags.push_back(t);
          std::array<double, 3> p;
          for(double& x : p)
            x = c.get_double(section, "coordinate", true);
          node_xyz.push_back(p);
        }
      }
      c.binary = false;
      expect_end(section);
      long long dup = 0;
      const std::vector<std::size_t> order = index.build(node_tags, dup);
      if(dup != 0)
        throw File_format_error(filename, 0, "duplicate node tag " + std::to_string(dup) + " in section $Nodes");
      std::vector<std::array<double, 3>> sorted(order.size());
      for(std::size_t i = 0; i < order.size(); ++i)
        sorted[i] = node_xyz[order[i]];
      node_xyz.swap(sorted);
      std::vector<long long>().swap(node_tags);
    } else if(section == "$Elements") {
      once(have_elements, section);
      if(!have_nodes)
        c.fail("section $Elements before $Nodes");
      c.binary = c.in_binary_file();
      auto add = [&](long long type, int dim, int block, long long tag, const std::vector<long long>& nt) {
        switch(type) {
          case 15:
            points.nodes.push_back({{node_of(nt[0], section)}});
            points.tags.push_back(tag);
            points.blocks.push_back(block);
            break;
          case 1:
            lines.nodes.push_back({{node_of(nt[0], section), node_of(nt[1], section)}});
            lines.tags.push_back(tag);
            lines.blocks.push_back(block);
            break;
          case 2:
            tris.nodes.push_back({{node_of(nt[0], section), node_of(nt[1], section), node_of(nt[2], section)}});
            tris.tags.push_back(tag);
            tris.blocks.push_back(block);
            break;
          case 4:
            tets.nodes.push_back(
              {{node_of(nt[0], section), node_of(nt[1], section), node_of(nt[2], section), node_of(nt[3], section)}});
            tets.tags.push_back(tag);
            tets.blocks.push_back(block);
            break;
          default:
            if(unsupported[static_cast<std::size_t>(dim)].type == 0) {
              unsupported[static_cast<std::size_t>(dim)].type = type;
              unsupported[static_cast<std::size_t>(dim)].line = c.error_line();
              unsupported[static_cast<std::size_t>(dim)].where = c.error_where();
            }
        }
        max_dim = std::max(max_dim, dim);
      };
      std::vector<long long> nt;
      if(version == 4) {
        if(c.binary)
          c.end_of_line(section);
        const long long nblocks = c.get_size(section, "block count");
        const long long nelem = c.get_size(section, "element count");
        const long long min_tag = c.get_size(section, "element tag");
        const long long max_tag = c.get_size(section, "element tag");
        c.check_count(nblocks, 8, 20, section, "block count");
        c.check_count(nelem, 4, 16, section, "element count");
        if(nelem > 0 && (min_tag < 1 || max_tag < min_tag))
          c.fail("bad element tag range " + std::to_string(min_tag) + ".." + std::to_string(max_tag) +
                 " in section " + section);
        long long total = 0;
        for(long long b = 0; b < nblocks; ++b) {
          const int dim = c.get_int(section, "entity dimension");
          if(dim < 0 || dim > 3)
            c.fail("entity dimension " + std::to_string(dim) + " out of range 0..3 in section " + section);
          const int etag = c.get_int(section, "entity tag");
          const int type = c.get_int(section, "element type");
          int tdim = 0, nn = 0;
          if(!internal::gmsh_element_info(type, tdim, nn))
            c.fail("unknown element type " + std::to_string(type) + " in section " + section);
          if(tdim != dim)
            c.fail("element type " + std::to_string(type) + " (" + internal::gmsh_element_name(type) + ", dimension " +
                   std::to_string(tdim) + ") in a block of dimension " + std::to_string(dim));
          const long long n = c.get_size(section, "element count");
          c.check_count(n, 2 * (1 + static_cast<std::size_t>(nn)), 8 * (1 + static_cast<std::size_t>(nn)), section,
                        "element count");
          if(n > nelem - total)
            c.fail("the element blocks hold more than the " + std::to_string(nelem) +
                   " elements announced in section " + section);
          total += n;
          internal::Gmsh_block blk;
          blk.dim = dim;
          blk.entity = etag;
          if(have_entities) {
            auto it = entities.find({dim, etag});
            if(it == entities.end())
              c.fail("element block on entity (dimension " + std::to_string(dim) + ", tag " + std::to_string(etag) +
                     ") that $Entities does not declare");
            blk.physicals = it->second;
          }
          const int block = static_cast<int>(blocks.size());
          blocks.push_back(blk);
          nt.resize(static_cast<std::size_t>(nn));
          for(long long k = 0; k < n; ++k) {
            const long long tag = c.get_size(section, "element tag");
            if(tag < min_tag || tag > max_tag || tag < 1)
              c.fail("element tag " + std::to_string(tag) + " outside the announced range " +
                     std::to_string(min_tag) + ".." + std::to_string(max_tag) + " in section " + section);
            for(long long& x : nt)
              x = c.get_size(section, "node tag");
            add(type, dim, block, tag, nt);
          }
        }
        if(total != nelem)
          c.fail("section " + section + " announces " + std::to_string(nelem) + " elements, its blocks hold " +
                 std::to_string(total));
      } else {
        const long long n = c.get_size(section, "element count");
        c.check_count(n, 8, 8, section, "element count");
        for(long long k = 0; k < n; ++k) {
          const long long tag = c.get_size(section, "element tag");
          if(tag < 1)
            c.fail("element tag 0 in section " + section + " (tags start at 1)");
          const int type = c.get_int(section, "element type");
          int dim = 0, nn = 0;
          if(!internal::gmsh_element_info(type, dim, nn))
            c.fail("unknown element type " + std::to_string(type) + " in section " + section);
          const long long ntags = c.get_size(section, "number of tags");
          c.check_count(ntags, 2, 2, section, "number of tags");
          int phys = 0, elem = 0;
          for(long long j = 0; j < ntags; ++j) {
            const int t = c.get_int(section, "tag");
            if(j == 0)
              phys = t;
            else if(j == 1)
              elem = t;
          }
          const std::array<int, 3> key = {{dim, phys, elem}};
          auto it = v2_blocks.find(key);
          if(it == v2_blocks.end()) {
            internal::Gmsh_block blk;
            blk.dim = dim;
            blk.entity = elem;
            if(phys != 0)
              blk.physicals.push_back(phys);
            it = v2_blocks.emplace(key, static_cast<int>(blocks.size())).first;
            blocks.push_back(blk);
          }
          nt.resize(static_cast<std::size_t>(nn));
          for(long long& x : nt)
            x = c.get_size(section, "node tag");
          add(type, dim, it->second, tag, nt);
        }
      }
      c.binary = false;
      expect_end(section);
    } else if(section == "$PartitionedEntities") {
      c.fail("partitioned meshes ($PartitionedEntities) are not supported");
    } else {
      // $NodeData, $ElementData, $Periodic, $Comments, ...: skipped
      if(!c.skip_to("$End" + section.substr(1)))
        c.fail("section " + section + " has no $End" + section.substr(1));
    }
  }
  if(!have_format)
    throw File_format_error(filename, c.error_line(), "not a Gmsh file: no $MeshFormat");
  if(!have_nodes)
    throw File_format_error(filename, c.error_line(), "no $Nodes section");
  if(max_dim >= 0 && unsupported[static_cast<std::size_t>(max_dim)].type != 0) {
    const auto& u = unsupported[static_cast<std::size_t>(max_dim)];
    throw File_format_error(filename, u.line,
                            "element type " + std::to_string(u.type) + " (" + internal::gmsh_element_name(u.type) +
                              ") is not supported: the " + std::to_string(max_dim) +
                              "D elements must be lines, triangles or tetrahedra" + u.where);
  }

  // references and point markers of the blocks
  const int kCorner = 1, kRequired = 2, kPlain = 4;
  std::vector<int> block_ref(blocks.size(), 0), block_marks(blocks.size(), 0);
  for(std::size_t b = 0; b < blocks.size(); ++b) {
    const internal::Gmsh_block& blk = blocks[b];
    bool have_ref = false;
    for(int p : blk.physicals) {
      int mark = 0;
      if(blk.dim == 0) {
        auto it = names.find({0, p});
        if(it != names.end()) {
          const std::string nm = internal::gmsh_lower(it->second);
          mark = nm == "corners"            ? kCorner
                 : nm == "requiredvertices" ? kRequired
                 : nm == "vertexreferences" ? kPlain
                                            : 0;
        }
      }
      if(mark != 0)
        block_marks[b] |= mark;
      else if(!have_ref) {
        block_ref[b] = p;
        have_ref = true;
      }
    }
    if(blk.physicals.empty())
      block_ref[b] = blk.entity;
  }

  Medit_mesh m;
  m.vertices = node_xyz;
  m.vertex_refs.assign(m.vertices.size(), 0);
  auto sorted_order = [](const std::vector<long long>& tags) {
    std::vector<std::size_t> o(tags.size());
    for(std::size_t i = 0; i < o.size(); ++i)
      o[i] = i;
    std::stable_sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return tags[a] < tags[b]; });
    return o;
  };
  auto fill = [&](const auto& raw, auto& out, std::vector<int>& refs) {
    const std::vector<std::size_t> o = sorted_order(raw.tags);
    out.reserve(o.size());
    refs.reserve(o.size());
    for(std::size_t i : o) {
      out.push_back(raw.nodes[i]);
      refs.push_back(block_ref[static_cast<std::size_t>(raw.blocks[i])]);
    }
  };
  fill(lines, m.edges, m.edge_refs);
  fill(tris, m.triangles, m.triangle_refs);
  fill(tets, m.tetrahedra, m.tetrahedron_refs);
  {
    std::vector<char> is_corner(m.vertices.size(), 0), is_required(m.vertices.size(), 0);
    for(std::size_t i : sorted_order(points.tags)) {
      const int v = points.nodes[i][0];
      const std::size_t b = static_cast<std::size_t>(points.blocks[i]);
      m.vertex_refs[static_cast<std::size_t>(v)] = block_ref[b];
      const bool corner = block_marks[b] == 0 || (block_marks[b] & kCorner) != 0;
      const bool required = (block_marks[b] & kRequired) != 0;
      if(corner && !is_corner[static_cast<std::size_t>(v)]) {
        is_corner[static_cast<std::size_t>(v)] = 1;
        m.corners.push_back(v);
      }
      if(required && !is_required[static_cast<std::size_t>(v)]) {
        is_required[static_cast<std::size_t>(v)] = 1;
        m.required_vertices.push_back(v);
      }
    }
  }
  m.dimension = m.tetrahedra.empty() ? 2 : 3;
  for(const auto& p : m.vertices)
    if(p[2] != 0.)
      m.dimension = 3;
  return m;
}

/*!
  \ingroup PkgLCTIO
  Writes a Gmsh MSH 4.1 file (ASCII, 17 significant digits, or binary in the byte order of the
  machine with `data-size` 8) that `read_gmsh_msh()` reads back to the same `Medit_mesh`
  (vertices, elements, references, corners and required vertices; a `dimension` 3 mesh whose
  vertices all have z = 0 and that has no tetrahedra is read back as dimension 2), and that Gmsh,
  and the programs reading Gmsh meshes, read with the references as physical groups:

  - nodes have the tags 1..n in vertex order (z = 0 in 2D), all in one block on the first entity
    of the highest dimension;
  - edges, triangles and tetrahedra are elements of type 1, 2 and 4 with tags in that order; the
    elements of each reference value form one entity (tags 1, 2, ... per dimension, in the order of
    first appearance) in the physical group whose tag is that reference (0 and negative values
    included);
  - every vertex that is a corner, a required vertex or has a nonzero reference is a point element
    (type 15) on a point entity of its own, in the point physical group of its reference and in the
    named point physical groups `Corners`, `RequiredVertices` (as it is), or `VertexReferences`
    (neither), whose tags are the smallest positive integers that are no vertex reference of a
    point element.

  Empty reference vectors are written as 0.
  \throws Invalid_input_error on an inconsistent mesh (bad dimension, index out of range, wrong
  reference-vector size, non-finite coordinate).
  \throws File_format_error(filename, 0, ...) when the file cannot be created or written.
*/
inline void write_gmsh_msh(const std::string& filename, const Medit_mesh& m, bool binary = false)
{
  const std::string who = "write_gmsh_msh: ";
  if(m.dimension != 2 && m.dimension != 3)
    throw Invalid_input_error(who + "dimension must be 2 or 3, got " + std::to_string(m.dimension));
  const std::size_t nv = m.vertices.size();
  if(nv > static_cast<std::size_t>(INT_MAX))
    throw Invalid_input_error(who + "too many vertices");
  auto check_refs = [&](const std::vector<int>& refs, std::size_t n, const char* what) {
    if(!refs.empty() && refs.size() != n)
      throw Invalid_input_error(who + what + " has " + std::to_string(refs.size()) + " entries, expected " +
                                std::to_string(n) + " or 0");
  };
  check_refs(m.vertex_refs, nv, "vertex_refs");
  check_refs(m.edge_refs, m.edges.size(), "edge_refs");
  check_refs(m.triangle_refs, m.triangles.size(), "triangle_refs");
  check_refs(m.tetrahedron_refs, m.tetrahedra.size(), "tetrahedron_refs");
  auto check_index = [&](int v, const char* what, std::size_t i) {
    if(v < 0 || static_cast<std::size_t>(v) >= nv)
      throw Invalid_input_error(who + what + " " + std::to_string(i) + " has vertex index " + std::to_string(v) +
                                " out of range 0.." + std::to_string(nv == 0 ? 0 : nv - 1));
  };
  for(std::size_t i = 0; i < nv; ++i)
    for(int k = 0; k < m.dimension; ++k)
      if(!std::isfinite(m.vertices[i][static_cast<std::size_t>(k)]))
        throw Invalid_input_error(who + "vertex " + std::to_string(i) + " has a non-finite coordinate");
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

  auto ref = [](const std::vector<int>& refs, std::size_t i) { return refs.empty() ? 0 : refs[i]; };
  auto xyz = [&](int v) {
    std::array<double, 3> p = m.vertices[static_cast<std::size_t>(v)];
    if(m.dimension == 2)
      p[2] = 0.;
    return p;
  };

  // point elements: corners, then required vertices, then other vertices with a reference
  const int kCorner = 1, kRequired = 2;
  std::vector<int> marks(nv, 0);
  std::vector<int> point_vertices;
  for(int v : m.corners) marks[static_cast<std::size_t>(v)] |= kCorner;
  for(int v : m.required_vertices) marks[static_cast<std::size_t>(v)] |= kRequired;
  {
    std::vector<char> listed(nv, 0);
    auto list = [&](int v) {
      if(!listed[static_cast<std::size_t>(v)]) {
        listed[static_cast<std::size_t>(v)] = 1;
        point_vertices.push_back(v);
      }
    };
    for(int v : m.corners) list(v);
    for(int v : m.required_vertices) list(v);
    for(std::size_t v = 0; v < nv; ++v)
      if(ref(m.vertex_refs, v) != 0) list(static_cast<int>(v));
  }
  // tags of the named point groups: the smallest positive integers that are no point reference
  int tag_corner = 0, tag_required = 0, tag_plain = 0;
  {
    std::set<int> used;
    for(int v : point_vertices) used.insert(ref(m.vertex_refs, static_cast<std::size_t>(v)));
    int t = 1;
    for(int* g : {&tag_corner, &tag_required, &tag_plain}) {
      while(used.count(t)) ++t;
      *g = t++;
    }
  }
  bool use_corner = false, use_required = false, use_plain = false;
  for(int v : point_vertices) {
    const int mk = marks[static_cast<std::size_t>(v)];
    use_corner |= (mk & kCorner) != 0;
    use_required |= (mk & kRequired) != 0;
    use_plain |= mk == 0;
  }

  // entities of dimensions 1..3: one per reference value, in order of first appearance
  struct Entity
  {
    int ref = 0;
    std::array<double, 6> box = {{HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
    std::vector<std::size_t> elements;
  };
  std::array<std::vector<Entity>, 4> ents;
  auto grow = [&](Entity& e, int v) {
    const std::array<double, 3> p = xyz(v);
    for(int k = 0; k < 3; ++k) {
      e.box[static_cast<std::size_t>(k)] = std::min(e.box[static_cast<std::size_t>(k)], p[static_cast<std::size_t>(k)]);
      e.box[static_cast<std::size_t>(k + 3)] =
        std::max(e.box[static_cast<std::size_t>(k + 3)], p[static_cast<std::size_t>(k)]);
    }
  };
  auto group = [&](std::vector<Entity>& out, std::size_t n, const std::vector<int>& refs, auto&& nodes_of) {
    std::map<int, std::size_t> by_ref;
    for(std::size_t i = 0; i < n; ++i) {
      const int r = ref(refs, i);
      auto it = by_ref.find(r);
      if(it == by_ref.end()) {
        it = by_ref.emplace(r, out.size()).first;
        out.emplace_back();
        out.back().ref = r;
      }
      Entity& e = out[it->second];
      e.elements.push_back(i);
      for(int v : nodes_of(i)) grow(e, v);
    }
  };
  group(ents[1], m.edges.size(), m.edge_refs, [&](std::size_t i) { return m.edges[i]; });
  group(ents[2], m.triangles.size(), m.triangle_refs, [&](std::size_t i) { return m.triangles[i]; });
  group(ents[3], m.tetrahedra.size(), m.tetrahedron_refs, [&](std::size_t i) { return m.tetrahedra[i]; });
  // the entity of the nodes
  int node_dim = 3;
  while(node_dim > 0 && ents[static_cast<std::size_t>(node_dim)].empty()) --node_dim;
  bool extra_entity = false; // no element at all: an entity without physical group holds the nodes
  if(node_dim == 0 && point_vertices.empty() && nv > 0) {
    node_dim = m.dimension;
    extra_entity = true;
    Entity e;
    for(std::size_t v = 0; v < nv; ++v) grow(e, static_cast<int>(v));
    ents[static_cast<std::size_t>(node_dim)].push_back(e);
  }

  const std::size_t n_points = point_vertices.size();
  const std::size_t n_elements = n_points + m.edges.size() + m.triangles.size() + m.tetrahedra.size();
  std::size_t n_blocks = n_points;
  for(int d = 1; d <= 3; ++d) n_blocks += extra_entity ? 0 : ents[static_cast<std::size_t>(d)].size();

  std::ofstream out;
  internal::gmsh_open_for_writing(out, filename);
  typedef std::uint64_t Size;
  typedef std::int32_t Int;
  auto put_size = [&](std::size_t v) {
    if(binary) internal::gmsh_put(out, static_cast<Size>(v));
    else out << v;
  };
  auto put_int = [&](int v) {
    if(binary) internal::gmsh_put(out, static_cast<Int>(v));
    else out << v;
  };
  auto put_double = [&](double v) {
    if(binary) internal::gmsh_put(out, v);
    else out << v;
  };
  auto sp = [&]() { if(!binary) out << ' '; };
  auto nl = [&]() { if(!binary) out << '\n'; };
  auto begin = [&](const char* name) { out << '$' << name << '\n'; };
  auto end = [&](const char* name) { if(binary) out << '\n'; out << "$End" << name << '\n'; };

  out << "$MeshFormat\n4.1 " << (binary ? 1 : 0) << " 8\n";
  if(binary) {
    internal::gmsh_put(out, static_cast<Int>(1));
    out << '\n';
  }
  out << "$EndMeshFormat\n";
  if(use_corner || use_required || use_plain) {
    out << "$PhysicalNames\n" << int(use_corner) + int(use_required) + int(use_plain) << '\n';
    if(use_corner) out << "0 " << tag_corner << " \"Corners\"\n";
    if(use_required) out << "0 " << tag_required << " \"RequiredVertices\"\n";
    if(use_plain) out << "0 " << tag_plain << " \"VertexReferences\"\n";
    out << "$EndPhysicalNames\n";
  }
  begin("Entities");
  put_size(n_points); sp(); put_size(ents[1].size()); sp();
  put_size(ents[2].size()); sp(); put_size(ents[3].size()); nl();
  for(std::size_t i = 0; i < n_points; ++i) {
    const int v = point_vertices[i];
    const int mk = marks[static_cast<std::size_t>(v)];
    std::vector<int> phys = {ref(m.vertex_refs, static_cast<std::size_t>(v))};
    if(mk & kCorner) phys.push_back(tag_corner);
    if(mk & kRequired) phys.push_back(tag_required);
    if(mk == 0) phys.push_back(tag_plain);
    put_int(static_cast<int>(i + 1));
    for(double x : xyz(v)) { sp(); put_double(x); }
    sp(); put_size(phys.size());
    for(int p : phys) { sp(); put_int(p); }
    nl();
  }
  for(std::size_t d = 1; d <= 3; ++d)
    for(std::size_t i = 0; i < ents[d].size(); ++i) {
      const Entity& e = ents[d][i];
      put_int(static_cast<int>(i + 1));
      for(double x : e.box) { sp(); put_double(x); }
      sp();
      if(extra_entity) put_size(0);
      else { put_size(1); sp(); put_int(e.ref); }
      sp(); put_size(0); // no bounding entities
      nl();
    }
  end("Entities");

  begin("Nodes");
  if(nv == 0) {
    put_size(0); sp(); put_size(0); sp(); put_size(0); sp(); put_size(0); nl();
  } else {
    put_size(1); sp(); put_size(nv); sp(); put_size(1); sp(); put_size(nv); nl();
    put_int(node_dim); sp(); put_int(1); sp(); put_int(0); sp(); put_size(nv); nl();
    for(std::size_t v = 0; v < nv; ++v) { put_size(v + 1); nl(); }
    for(std::size_t v = 0; v < nv; ++v) {
      const std::array<double, 3> p = xyz(static_cast<int>(v));
      put_double(p[0]); sp(); put_double(p[1]); sp(); put_double(p[2]); nl();
    }
  }
  end("Nodes");

  begin("Elements");
  put_size(n_blocks); sp(); put_size(n_elements); sp();
  put_size(n_elements == 0 ? 0 : 1); sp(); put_size(n_elements); nl();
  std::size_t first_tag = 1;
  auto write_blocks = [&](int dim, int type, std::size_t count, auto&& nodes_of) {
    if(!extra_entity)
      for(std::size_t i = 0; i < ents[static_cast<std::size_t>(dim)].size(); ++i) {
        const Entity& e = ents[static_cast<std::size_t>(dim)][i];
        put_int(dim); sp(); put_int(static_cast<int>(i + 1)); sp();
        put_int(type); sp(); put_size(e.elements.size()); nl();
        for(std::size_t k : e.elements) {
          put_size(first_tag + k);
          for(int v : nodes_of(k)) { sp(); put_size(static_cast<std::size_t>(v) + 1); }
          nl();
        }
      }
    first_tag += count;
  };
  write_blocks(1, 1, m.edges.size(), [&](std::size_t i) { return m.edges[i]; });
  write_blocks(2, 2, m.triangles.size(), [&](std::size_t i) { return m.triangles[i]; });
  write_blocks(3, 4, m.tetrahedra.size(), [&](std::size_t i) { return m.tetrahedra[i]; });
  for(std::size_t i = 0; i < n_points; ++i) {
    put_int(0); sp(); put_int(static_cast<int>(i + 1)); sp(); put_int(15); sp(); put_size(1); nl();
    put_size(first_tag + i); sp(); put_size(static_cast<std::size_t>(point_vertices[i]) + 1); nl();
  }
  end("Elements");

  out.flush();
  if(!out)
    throw File_format_error(filename, 0, "write error");
  out.close();
  if(out.fail())
    throw File_format_error(filename, 0, "write error");
}

/*!
  \ingroup PkgLCTIO
  True when `filename` ends with `.msh` (in any case): the name of a Gmsh file.
*/
inline bool is_gmsh_file_name(const std::string& filename) { return internal::medit_ends_with_ci(filename, ".msh"); }

/*!
  \ingroup PkgLCTIO
  Reads a mesh file into a `Medit_mesh`: `read_gmsh_msh()` for a name ending with `.msh` (any
  case), `read_medit_mesh()` otherwise.
*/
inline Medit_mesh read_mesh_file(const std::string& filename)
{
  return is_gmsh_file_name(filename) ? read_gmsh_msh(filename) : read_medit_mesh(filename);
}

/*!
  \ingroup PkgLCTIO
  Writes a `Medit_mesh`: `write_gmsh_msh()` (ASCII MSH 4.1) for a name ending with `.msh` (any
  case), `write_medit_mesh()` otherwise.
*/
inline void write_mesh_file(const std::string& filename, const Medit_mesh& m)
{
  if(is_gmsh_file_name(filename))
    write_gmsh_msh(filename, m);
  else
    write_medit_mesh(filename, m);
}

} // namespace IO
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_IO_GMSH_H
