// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors

// Tests of CGAL/LCT/IO/{Medit,VTU,SVG}.h

#include <CGAL/LCT/IO/Medit.h>
#include <CGAL/LCT/IO/Polygon_soup.h>
#include <CGAL/LCT/IO/SVG.h>
#include <CGAL/LCT/IO/VTU.h>
#include "io_test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#ifndef _WIN32
#  include <unistd.h>
#endif

namespace {

using namespace CGAL::LCT;
using namespace CGAL::LCT::IO;
using namespace lct_test;

// BAMG's meshes of Examples I and II, in the repository's data/2d (see data/SOURCES.md)
const std::string kEx1 = std::string(LCT_DATA_DIR) + "/2d/ex1_bamg_2291.mesh";
const std::string kEx2a = std::string(LCT_DATA_DIR) + "/2d/ex2a_bamg_1284.mesh";

std::size_t count_substr(const std::string& s, const std::string& sub)
{
  std::size_t n = 0;
  for(std::size_t p = s.find(sub); p != std::string::npos; p = s.find(sub, p + sub.size()))
    ++n;
  return n;
}

Medit_mesh small_2d()
{
  Medit_mesh m;
  m.dimension = 2;
  m.vertices = {{{0.0, 0.0, 0.0}}, {{1.0, 0.0, 0.0}}, {{1.0, 1.0, 0.0}}, {{0.0, 1.0, 0.0}},
                {{0.1 + 0.2, 1.0 / 3.0, 0.0}}, {{-1e-300, 6.02214076e23, 0.0}}};
  m.vertex_refs = {1, 2, 3, 4, 0, -7};
  m.edges = {{{0, 1}}, {{1, 2}}, {{2, 3}}, {{3, 0}}};
  m.edge_refs = {10, 11, 12, 13};
  m.triangles = {{{0, 1, 4}}, {{1, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}}, {{5, 0, 3}}};
  m.triangle_refs = {0, 0, 1, 1, 2};
  m.corners = {0, 1, 2, 3};
  m.required_vertices = {5};
  return m;
}

// 2D mesh text with a comment, mixed case keywords and rows split over lines
const char* kSmall2d =
  "MeshVersionFormatted 2\n"   // line 1
  "\n"                          // 2
  "Dimension 2\n"               // 3
  "# a comment line\n"          // 4
  "vertices\n"                  // 5
  "4\n"                         // 6
  "0 0 1\n"                     // 7
  "1 0 1\n"                     // 8
  "1 1 1   # comment at end\n"  // 9
  "0 1 1\n"                     // 10
  "Triangles\n"                 // 11
  "2\n"                         // 12
  "1 2 3 0\n"                   // 13
  "1 3 4 0\n"                   // 14
  "End\n";                      // 15

} // namespace

// ---------------------------------------------------------------------------------------------
// Medit .mesh

TEST(IO_Medit, RoundTrip2D)
{
  Temp_file f(".mesh");
  const Medit_mesh m = small_2d();
  write_medit_mesh(f.path, m);
  const Medit_mesh r = read_medit_mesh(f.path);
  expect_same(m, r);
  // text properties of the writer
  const std::string text = slurp(f.path);
  EXPECT_EQ(text.rfind("MeshVersionFormatted 2", 0), 0u);
  EXPECT_NE(text.find("Dimension 2"), std::string::npos);
  EXPECT_NE(text.find("0.33333333333333331"), std::string::npos); // 17 significant digits
  EXPECT_NE(text.find("\n1 2 5 0\n"), std::string::npos);         // 1-based
  EXPECT_EQ(text.find("Tetrahedra"), std::string::npos);          // empty section omitted
}

TEST(IO_Medit, RoundTrip3D)
{
  Temp_file f(".mesh");
  Medit_mesh m;
  m.dimension = 3;
  m.vertices = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}, {{std::sqrt(2.0), -std::acos(-1.0), 1e-17}}};
  m.vertex_refs = {0, 1, 2, 3, 4};
  m.edges = {{{0, 1}}};
  m.edge_refs = {5};
  m.triangles = {{{0, 1, 2}}, {{0, 1, 3}}, {{1, 2, 4}}};
  m.triangle_refs = {1, 2, 3};
  m.tetrahedra = {{{0, 1, 2, 3}}, {{1, 2, 3, 4}}};
  m.tetrahedron_refs = {7, 8};
  m.corners = {4};
  write_medit_mesh(f.path, m);
  const Medit_mesh r = read_medit_mesh(f.path);
  expect_same(m, r);
}

TEST(IO_Medit, EmptyRefsWrittenAsZero)
{
  Temp_file f(".mesh");
  Medit_mesh m = small_2d();
  m.vertex_refs.clear();
  m.triangle_refs.clear();
  write_medit_mesh(f.path, m);
  const Medit_mesh r = read_medit_mesh(f.path);
  EXPECT_EQ(r.vertex_refs, std::vector<int>(m.vertices.size(), 0));
  EXPECT_EQ(r.triangle_refs, std::vector<int>(m.triangles.size(), 0));
}

TEST(IO_Medit, WriterRejectsBadInput)
{
  Temp_file f(".mesh");
  Medit_mesh m = small_2d();
  m.triangles[0][1] = 6;
  EXPECT_THROW(write_medit_mesh(f.path, m), Invalid_input_error);
  m = small_2d();
  m.vertex_refs.pop_back();
  EXPECT_THROW(write_medit_mesh(f.path, m), Invalid_input_error);
  m = small_2d();
  m.dimension = 4;
  EXPECT_THROW(write_medit_mesh(f.path, m), Invalid_input_error);
  m = small_2d();
  EXPECT_THROW(write_medit_mesh("/nonexistent_dir_lct/x.mesh", m), File_format_error);
}

TEST(IO_Medit, ReadsCommentsCaseAndLayout)
{
  Temp_file f(".mesh");
  f.write(kSmall2d);
  const Medit_mesh m = read_medit_mesh(f.path);
  EXPECT_EQ(m.dimension, 2);
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[2][0], 1.0);
  EXPECT_EQ(m.vertices[2][1], 1.0);
  EXPECT_EQ(m.vertices[2][2], 0.0);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{{0, 2, 3}}));

  // one token per line, tabs, CRLF, no End
  Temp_file g(".mesh");
  g.write("MESHVERSIONFORMATTED\r\n1\r\nDIMENSION\t3\r\nVertices\r\n2\r\n0\r\n0\r\n0\r\n5\r\n"
          "1.5e0 -2 .25 6\r\nCorners 1 2\r\n");
  const Medit_mesh n = read_medit_mesh(g.path);
  EXPECT_EQ(n.dimension, 3);
  ASSERT_EQ(n.vertices.size(), 2u);
  EXPECT_EQ(n.vertices[1][0], 1.5);
  EXPECT_EQ(n.vertices[1][1], -2.0);
  EXPECT_EQ(n.vertices[1][2], 0.25);
  EXPECT_EQ(n.vertex_refs, (std::vector<int>{5, 6}));
  EXPECT_EQ(n.corners, (std::vector<int>{1}));
}

TEST(IO_Medit, ReadsFreeFemSavemeshFiles)
{
  // the layout of FreeFem++'s savemesh (BAMG's flavour): quoted Identifier and Geometry strings,
  // geometry links with an abscissa
  Temp_file f(".mesh");
  f.write("MeshVersionFormatted 1\n\nDimension\n2\n\nIdentifier\n\";1, Date: 26/12/18 14:23 22s\"\n\n"
          "Geometry\n\"c0.mesh.gmsh\"\n\nVertices\n4\n0 0 1\n1 0 2\n1 1 3\n0 1 4\n\n"
          "Edges\n4\n1 2 1\n2 3 2\n3 4 3\n4 1 4\n\nTriangles\n2\n1 2 3 0\n1 3 4 0\n\n"
          "SubDomainFromMesh\n1\n3 1 1 0\n\nSubDomainFromGeom\n1\n2 1 1 0\n\n"
          "VertexOnGeometricVertex\n2\n 1 1\n 2 2\nVertexOnGeometricEdge\n1\n3 2 0.5\n\n"
          "EdgeOnGeometricEdge\n2\n1 1\n2 2\n\nEnd\n");
  const Medit_mesh m = read_medit_mesh(f.path);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.edges.size(), 4u);
  EXPECT_EQ(m.edge_refs[3], 4);
  EXPECT_EQ(m.triangles.size(), 2u);
  // an Identifier without its string, or with an unterminated one
  Temp_file g(".mesh");
  g.write("MeshVersionFormatted 1\nDimension 2\nIdentifier\nVertices\n1\n0 0 0\nEnd\n");
  expect_format_error([&] { read_medit_mesh(g.path); }, g.path, 3);
  Temp_file h(".mesh");
  h.write("MeshVersionFormatted 1\nDimension 2\nIdentifier \"abc\nVertices\n1\n0 0 0\nEnd\n");
  expect_format_error([&] { read_medit_mesh(h.path); }, h.path, 3);
}

TEST(IO_Medit, SkipsKnownSections)
{
  Temp_file f(".mesh");
  f.write("MeshVersionFormatted 2\nDimension 3\n"
          "Vertices 4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
          "Edges 1\n1 2 0\n"
          "Ridges 1\n1\n"
          "RequiredEdges 1\n1\n"
          "Normals 2\n0 0 1\n1 0 0\n"
          "NormalAtVertices 2\n1 1\n2 2\n"
          "Tangents 1\n1 0 0\n"
          "TangentAtVertices 1\n1 1\n"
          "TangentAtEdges 1\n1 1 1\n"
          "Quadrilaterals 1\n1 2 3 4 0\n"
          "Hexahedra 1\n1 2 3 4 1 2 3 4 0\n"
          "Prisms 1\n1 2 3 4 1 2 0\n"
          "Tetrahedra 1\n1 2 3 4 9\n"
          "RequiredVertices 2\n4\n3\n"
          "End\n"
          "anything after End is ignored\n");
  const Medit_mesh m = read_medit_mesh(f.path);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.edges.size(), 1u);
  ASSERT_EQ(m.tetrahedra.size(), 1u);
  EXPECT_EQ(m.tetrahedra[0], (std::array<int, 4>{{0, 1, 2, 3}}));
  EXPECT_EQ(m.tetrahedron_refs, (std::vector<int>{9}));
  EXPECT_EQ(m.required_vertices, (std::vector<int>{3, 2}));
}

namespace {

void check_sample(const std::string& file, std::size_t nv, std::size_t nt)
{
  ASSERT_TRUE(file_exists(file)) << "sample file " << file << " missing from the repository's data/";
  const Medit_mesh m = read_medit_mesh(file);
  EXPECT_EQ(m.dimension, 2);
  EXPECT_EQ(m.vertices.size(), nv);
  EXPECT_EQ(m.vertex_refs.size(), nv);
  EXPECT_EQ(m.triangles.size(), nt);
  EXPECT_EQ(m.triangle_refs.size(), nt);
  EXPECT_FALSE(m.edges.empty());
  EXPECT_EQ(m.edge_refs.size(), m.edges.size());
  EXPECT_TRUE(m.tetrahedra.empty());
  // the domain is the square [-5.5, 5.5]^2, z = 0
  for(const auto& p : m.vertices) {
    EXPECT_LE(std::fabs(p[0]), 5.5 + 1e-12);
    EXPECT_LE(std::fabs(p[1]), 5.5 + 1e-12);
    EXPECT_EQ(p[2], 0.0);
  }
  // every boundary edge is an edge of exactly one triangle, every triangle index is valid
  std::multiset<std::pair<int, int>> tri_edges;
  for(const auto& t : m.triangles)
    for(std::size_t k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      ASSERT_GE(std::min(a, b), 0);
      ASSERT_LT(std::max(a, b), static_cast<int>(nv));
      tri_edges.insert(std::make_pair(std::min(a, b), std::max(a, b)));
    }
  for(const auto& e : m.edges) {
    const auto key = std::make_pair(std::min(e[0], e[1]), std::max(e[0], e[1]));
    EXPECT_EQ(tri_edges.count(key), 1u) << "edge " << e[0] << "-" << e[1];
  }
  // all edges lie on the boundary of the square
  for(const auto& e : m.edges) {
    const auto& p = m.vertices[static_cast<std::size_t>(e[0])];
    const auto& q = m.vertices[static_cast<std::size_t>(e[1])];
    const bool on_side = (p[0] == q[0] && std::fabs(p[0]) == 5.5) || (p[1] == q[1] && std::fabs(p[1]) == 5.5);
    EXPECT_TRUE(on_side);
  }
  // a re-written copy reads back identically
  Temp_file f(".mesh");
  write_medit_mesh(f.path, m);
  expect_same(m, read_medit_mesh(f.path));
}

} // namespace

TEST(IO_Medit, SampleEx1) { check_sample(kEx1, 2291, 4312); }

TEST(IO_Medit, SampleEx2a) { check_sample(kEx2a, 1284, 2414); }

// ---------------------------------------------------------------------------------------------
// Medit .mesh errors

TEST(IO_MeditErrors, MissingFile)
{
  const std::string file = "/nonexistent_dir_lct/no_such_file.mesh";
  expect_format_error([&] { read_medit_mesh(file); }, file, 0);
  expect_format_error([&] { read_medit_sol("/nonexistent_dir_lct/no_such_file.sol"); },
                      "/nonexistent_dir_lct/no_such_file.sol", 0);
}

TEST(IO_MeditErrors, BadVersion)
{
  Temp_file f(".mesh");
  f.write("# header\nMeshVersionFormatted 3\nDimension 2\nVertices 0\nEnd\n");
  const std::string what = expect_format_error([&] { read_medit_mesh(f.path); }, f.path, 2);
  EXPECT_NE(what.find("MeshVersionFormatted"), std::string::npos) << what;

  Temp_file g(".mesh");
  g.write("Dimension 2\nVertices 0\nEnd\n");
  expect_format_error([&] { read_medit_mesh(g.path); }, g.path, 1);

  Temp_file h(".mesh");
  h.write("MeshVersionFormatted 2\nDimension 4\nVertices 0\nEnd\n");
  const std::string w2 = expect_format_error([&] { read_medit_mesh(h.path); }, h.path, 2);
  EXPECT_NE(w2.find("Dimension"), std::string::npos) << w2;

  Temp_file k(".mesh");
  k.write("MeshVersionFormatted 2\nVertices 0\nEnd\n");
  expect_format_error([&] { read_medit_mesh(k.path); }, k.path, 2);
}

TEST(IO_MeditErrors, TruncatedTriangles)
{
  Temp_file f(".mesh");
  std::string text = kSmall2d;
  text = text.substr(0, text.find("1 3 4 0")) + "1 3"; // line 14 cut after two indices
  f.write(text);
  const std::string what = expect_format_error([&] { read_medit_mesh(f.path); }, f.path, 14);
  EXPECT_NE(what.find("unexpected end of file in section Triangles"), std::string::npos) << what;

  // the real sample cut in the middle of its Triangles section
  {
    ASSERT_TRUE(file_exists(kEx1)) << kEx1 << " missing from the repository's data/";
    Temp_file g(".mesh");
    std::string ex1 = slurp(kEx1);
    const std::size_t tri = ex1.find("Triangles");
    ASSERT_NE(tri, std::string::npos);
    g.write(ex1.substr(0, tri + (ex1.size() - tri) / 2));
    const std::string w = expect_format_error([&] { read_medit_mesh(g.path); }, g.path, 0);
    EXPECT_NE(w.find("unexpected end of file in section Triangles"), std::string::npos) << w;
  }
}

TEST(IO_MeditErrors, IndexOutOfRange)
{
  Temp_file f(".mesh");
  std::string text = kSmall2d;
  text.replace(text.find("1 3 4 0"), 7, "1 3 5 0"); // line 14, only 4 vertices
  f.write(text);
  const std::string what = expect_format_error([&] { read_medit_mesh(f.path); }, f.path, 14);
  EXPECT_NE(what.find("out of range"), std::string::npos) << what;

  Temp_file g(".mesh");
  text = kSmall2d;
  text.replace(text.find("1 2 3 0"), 7, "0 2 3 0"); // line 13, 0 is not a 1-based index
  g.write(text);
  expect_format_error([&] { read_medit_mesh(g.path); }, g.path, 13);

  Temp_file h(".mesh");
  text = kSmall2d;
  text.replace(text.find("End"), 3, "Corners\n1\n9\nEnd"); // index 9 on line 17
  h.write(text);
  expect_format_error([&] { read_medit_mesh(h.path); }, h.path, 17);
}

TEST(IO_MeditErrors, NaNCoordinate)
{
  Temp_file f(".mesh");
  std::string text = kSmall2d;
  text.replace(text.find("1 0 1"), 5, "1 nan 1"); // line 8
  f.write(text);
  const std::string what = expect_format_error([&] { read_medit_mesh(f.path); }, f.path, 8);
  EXPECT_NE(what.find("non-finite"), std::string::npos) << what;

  Temp_file g(".mesh");
  text = kSmall2d;
  text.replace(text.find("0 1 1"), 5, "0 -inf 1"); // line 10
  g.write(text);
  expect_format_error([&] { read_medit_mesh(g.path); }, g.path, 10);

  Temp_file h(".mesh");
  text = kSmall2d;
  text.replace(text.find("0 1 1"), 5, "0 1e400 1"); // overflow, line 10
  h.write(text);
  expect_format_error([&] { read_medit_mesh(h.path); }, h.path, 10);
}

TEST(IO_MeditErrors, NonNumericToken)
{
  Temp_file f(".mesh");
  std::string text = kSmall2d;
  text.replace(text.find("1 1 1"), 5, "1 1x 1"); // line 9
  f.write(text);
  expect_format_error([&] { read_medit_mesh(f.path); }, f.path, 9);

  Temp_file g(".mesh");
  text = kSmall2d;
  text.replace(text.find("Triangles\n2"), 11, "Triangles\n-2"); // negative count, line 12
  g.write(text);
  const std::string what = expect_format_error([&] { read_medit_mesh(g.path); }, g.path, 12);
  EXPECT_NE(what.find("negative"), std::string::npos) << what;

  Temp_file h(".mesh");
  text = kSmall2d;
  text.replace(text.find("Triangles\n2"), 11, "Triangles\n99999999999999"); // absurd count
  h.write(text);
  expect_format_error([&] { read_medit_mesh(h.path); }, h.path, 12);

  Temp_file k(".mesh");
  text = kSmall2d;
  text.replace(text.find("Triangles\n2"), 11, "Triangles\n2000000000"); // large but lazily truncated
  k.write(text);
  const std::string w2 = expect_format_error([&] { read_medit_mesh(k.path); }, k.path, 15);
  EXPECT_NE(w2.find("section Triangles"), std::string::npos) << w2;
}

TEST(IO_MeditErrors, UnknownKeyword)
{
  Temp_file f(".mesh");
  std::string text = kSmall2d;
  text.replace(text.find("End"), 3, "Bananas\n1\n1\nEnd"); // line 15
  f.write(text);
  const std::string what = expect_format_error([&] { read_medit_mesh(f.path); }, f.path, 15);
  EXPECT_NE(what.find("Bananas"), std::string::npos) << what;

  // too many rows for the announced count: the extra row is reported
  Temp_file g(".mesh");
  text = kSmall2d;
  text.replace(text.find("Triangles\n2"), 11, "Triangles\n1");
  g.write(text);
  expect_format_error([&] { read_medit_mesh(g.path); }, g.path, 14);
}

TEST(IO_MeditErrors, NoVertices)
{
  Temp_file f(".mesh");
  f.write("MeshVersionFormatted 2\nDimension 2\nEnd\n");
  const std::string what = expect_format_error([&] { read_medit_mesh(f.path); }, f.path, 0);
  EXPECT_NE(what.find("Vertices"), std::string::npos) << what;

  Temp_file g(".mesh");
  g.write("");
  expect_format_error([&] { read_medit_mesh(g.path); }, g.path, 0);
}

TEST(IO_MeditErrors, Meshb)
{
  Temp_file f(".meshb");
  f.write(std::string("\x01\x00\x00\x00\x02\x00\x00\x00", 8));
  const std::string what = expect_format_error([&] { read_medit_mesh(f.path); }, f.path, 0);
  EXPECT_NE(what.find("binary .meshb is not supported"), std::string::npos) << what;

  // binary content under a .mesh name
  Temp_file g(".mesh");
  g.write(std::string("\x01\x00\x00\x00\x02\x00\x00\x00\x03\x00\x00\x00", 12));
  const std::string w2 = expect_format_error([&] { read_medit_mesh(g.path); }, g.path, 0);
  EXPECT_NE(w2.find("binary .meshb is not supported"), std::string::npos) << w2;
}

// Truncated and garbled versions of the samples must give File_format_error or a valid mesh,
// never crash or hang.
TEST(IO_MeditErrors, FuzzSamples)
{
  ASSERT_TRUE(file_exists(kEx2a)) << kEx2a << " missing from the repository's data/";
  std::string base = slurp(kEx2a);
  Temp_file f(".mesh");
  unsigned long long state = 12345;
  auto rnd = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<std::size_t>(state >> 33);
  };
  const char garbage[] = {'#', ' ', '\n', '-', '.', 'e', 'x', '\0', '9', '0', '+', 'E', '\t', 'N'};
  int ok = 0, errors = 0;
  for(int it = 0; it < 150; ++it) {
    std::string text = base;
    switch(it % 5) {
      case 0: text = text.substr(0, rnd() % text.size()); break;
      case 1:
        for(int k = 0; k < 5; ++k)
          text[rnd() % text.size()] = garbage[rnd() % sizeof(garbage)];
        break;
      case 2: text.erase(rnd() % text.size(), 1 + rnd() % 200); break;
      case 3: {
        std::size_t a = rnd() % text.size();
        text.insert(a, text.substr(rnd() % text.size(), 1 + rnd() % 100));
        break;
      }
      case 4: text[rnd() % text.size()] = static_cast<char>(rnd() % 256); break;
    }
    f.write(text);
    try {
      Medit_mesh m = read_medit_mesh(f.path);
      for(const auto& t : m.triangles)
        for(int v : t)
          ASSERT_TRUE(v >= 0 && v < static_cast<int>(m.vertices.size()));
      ++ok;
    } catch(const File_format_error&) {
      ++errors;
    }
  }
  EXPECT_EQ(ok + errors, 150);
  EXPECT_GT(errors, 0);
}

// ---------------------------------------------------------------------------------------------
// Medit .sol

TEST(IO_MeditSol, RoundTripTensors2D)
{
  const std::vector<std::array<double, 4>> t = {
    {{1.0, 0.25, 0.25, 3.0}}, {{1e-3, -1.0 / 3.0, -1.0 / 3.0, 7.5e6}}, {{2.0, 0.0, 0.0, 2.0}}};
  const Medit_sol s = tensors_to_sol_2(t);
  EXPECT_EQ(s.dimension, 2);
  EXPECT_EQ(s.types, (std::vector<int>{3}));
  EXPECT_EQ(s.n_vertices, 3u);
  EXPECT_EQ(s.components_per_vertex(), 3);
  // file order m11 m12 m22
  ASSERT_EQ(s.values.size(), 9u);
  EXPECT_EQ(s.values[0], 1.0);
  EXPECT_EQ(s.values[1], 0.25);
  EXPECT_EQ(s.values[2], 3.0);

  Temp_file f(".sol");
  write_medit_sol(f.path, s);
  const std::string text = slurp(f.path);
  EXPECT_NE(text.find("SolAtVertices\n3\n1 3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n1 0.25 3\n"), std::string::npos) << text;

  const Medit_sol r = read_medit_sol(f.path);
  EXPECT_EQ(r.dimension, 2);
  EXPECT_EQ(r.types, s.types);
  EXPECT_EQ(r.n_vertices, s.n_vertices);
  EXPECT_EQ(r.values, s.values);
  EXPECT_EQ(sol_to_tensors_2(r), t);
  EXPECT_THROW(sol_to_tensors_3(r), Invalid_input_error);
}

TEST(IO_MeditSol, RoundTripTensors3D)
{
  // distinct entries to check the order m11 m12 m22 m13 m23 m33
  const std::array<double, 9> a = {{11, 12, 13, 12, 22, 23, 13, 23, 33}};
  const std::array<double, 9> b = {{1.0 / 7.0, 1e-9, -2.5, 1e-9, 5e5, 0.1, -2.5, 0.1, 9.0}};
  const std::vector<std::array<double, 9>> t = {a, b};
  const Medit_sol s = tensors_to_sol_3(t);
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.components_per_vertex(), 6);
  EXPECT_EQ(std::vector<double>(s.values.begin(), s.values.begin() + 6),
            (std::vector<double>{11, 12, 22, 13, 23, 33}));

  Temp_file f(".sol");
  write_medit_sol(f.path, s);
  EXPECT_NE(slurp(f.path).find("\n11 12 22 13 23 33\n"), std::string::npos);
  const Medit_sol r = read_medit_sol(f.path);
  EXPECT_EQ(r.dimension, 3);
  EXPECT_EQ(r.values, s.values);
  EXPECT_EQ(sol_to_tensors_3(r), t);
  EXPECT_THROW(sol_to_tensors_2(r), Invalid_input_error);
}

TEST(IO_MeditSol, ReadsHandWrittenMixedFields)
{
  Temp_file f(".sol");
  f.write("MeshVersionFormatted 2\n\nDimension 2\n\n"
          "SolAtTriangles 1\n1 1\n42\n"   // skipped
          "SolAtVertices\n2\n3 1 2 3\n"
          "0.5 1 2 1 0 2\n"
          "-0.5 3 4 5 6 7\n"
          "End\n");
  const Medit_sol s = read_medit_sol(f.path);
  EXPECT_EQ(s.types, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(s.n_vertices, 2u);
  EXPECT_EQ(s.components_per_vertex(), 6);
  ASSERT_EQ(s.values.size(), 12u);
  EXPECT_EQ(s.values[6], -0.5);
  EXPECT_EQ(s.values[11], 7.0);
  EXPECT_THROW(sol_to_tensors_2(s), Invalid_input_error);
}

TEST(IO_MeditSolErrors, CountMismatch)
{
  const std::string head = "MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n";
  // more rows than the count: reported at the first extra row (line 8)
  Temp_file f(".sol");
  f.write(head + "2\n1 1\n1.0\n2.0\n3.0\nEnd\n");
  const std::string what = expect_format_error([&] { read_medit_sol(f.path); }, f.path, 8);
  EXPECT_NE(what.find("count mismatch"), std::string::npos) << what;

  // fewer rows than the count: truncation (line 7 holds the last value)
  Temp_file g(".sol");
  g.write(head + "3\n1 3\n1 0 1\n2 0 2\n");
  const std::string w2 = expect_format_error([&] { read_medit_sol(g.path); }, g.path, 7);
  EXPECT_NE(w2.find("unexpected end of file in section SolAtVertices"), std::string::npos) << w2;

  // "End" where values are expected
  Temp_file h(".sol");
  h.write(head + "3\n1 1\n1\n2\nEnd\n");
  expect_format_error([&] { read_medit_sol(h.path); }, h.path, 8);

  // writer checks the count
  Medit_sol s;
  s.types = {3};
  s.n_vertices = 2;
  s.values = {1, 0, 1};
  Temp_file k(".sol");
  EXPECT_THROW(write_medit_sol(k.path, s), Invalid_input_error);
}

TEST(IO_MeditSolErrors, UnknownType)
{
  Temp_file f(".sol");
  f.write("MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n1\n1 5\n1 2 3\nEnd\n");
  const std::string what = expect_format_error([&] { read_medit_sol(f.path); }, f.path, 5);
  EXPECT_NE(what.find("type"), std::string::npos) << what;

  Medit_sol s;
  s.types = {7};
  EXPECT_THROW(s.components_per_vertex(), Invalid_input_error);
}

TEST(IO_MeditSolErrors, NaNValueVersionAndBinary)
{
  Temp_file f(".sol");
  f.write("MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n2\n1 3\n1 0 1\n1 NaN 1\nEnd\n");
  const std::string what = expect_format_error([&] { read_medit_sol(f.path); }, f.path, 7);
  EXPECT_NE(what.find("non-finite"), std::string::npos) << what;

  Temp_file g(".sol");
  g.write("MeshVersionFormatted 0\nDimension 2\nSolAtVertices\n0\n1 1\nEnd\n");
  expect_format_error([&] { read_medit_sol(g.path); }, g.path, 1);

  Temp_file h(".sol");
  h.write("MeshVersionFormatted 2\nDimension 2\nEnd\n");
  expect_format_error([&] { read_medit_sol(h.path); }, h.path, 0);

  Temp_file k(".solb");
  k.write(std::string("\x01\x00\x00\x00", 4));
  expect_format_error([&] { read_medit_sol(k.path); }, k.path, 0);
}

// ---------------------------------------------------------------------------------------------
// VTU

TEST(IO_VTU, WritesTrianglesAndTetrahedra)
{
  Temp_file f(".vtu");
  const std::vector<std::array<double, 3>> pts = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}, {{1, 1, 1}}};
  const std::vector<std::vector<int>> cells = {{0, 1, 2}, {0, 1, 2, 3}, {1, 2, 3, 4}};
  write_vtu(f.path, pts, cells, {{"chi", {1.0, 0.5, 2.0}}, {"id", {0, 1, 2}}}, {{"h", {1, 2, 3, 4, 5}}});
  ASSERT_TRUE(file_exists(f.path));
  const std::string text = slurp(f.path);
  EXPECT_NE(text.find("NumberOfPoints=\"5\""), std::string::npos);
  EXPECT_NE(text.find("NumberOfCells=\"3\""), std::string::npos);
  EXPECT_NE(text.find("type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"chi\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"h\""), std::string::npos);
  EXPECT_NE(text.find("3 7 11"), std::string::npos);  // offsets
  EXPECT_NE(text.find("5 10 10"), std::string::npos); // VTK cell types
  EXPECT_NE(text.find("</VTKFile>"), std::string::npos);

  EXPECT_THROW(write_vtu(f.path, pts, cells, {{"chi", {1.0}}}), Invalid_input_error);
  EXPECT_THROW(write_vtu(f.path, pts, cells, {}, {{"h", {1.0}}}), Invalid_input_error);
  EXPECT_THROW(write_vtu(f.path, pts, {{0, 1}}), Invalid_input_error);
  EXPECT_THROW(write_vtu(f.path, pts, {{0, 1, 5}}), Invalid_input_error);
  EXPECT_THROW(write_vtu("/nonexistent_dir_lct/x.vtu", pts, cells), File_format_error);
}

// ---------------------------------------------------------------------------------------------
// SVG

TEST(IO_SVG, WritesOnePolygonPerTriangleAndLegend)
{
  Temp_file f(".svg");
  std::vector<std::array<double, 2>> pts;
  std::vector<std::array<int, 3>> tris;
  std::vector<double> chi;
  const int n = 6;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
      pts.push_back({{-5.5 + 11.0 * i / n, -5.5 + 11.0 * j / n}});
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      tris.push_back({{a, b, d}});
      tris.push_back({{a, d, c}});
      chi.push_back(std::pow(2.0, (i - 3) / 2.0));
      chi.push_back(j == 0 ? std::numeric_limits<double>::quiet_NaN() : 1.0);
    }
  Svg_options opt;
  opt.title = "ex1 <relaxed> & coloured";
  write_svg_chi(f.path, pts, tris, chi, opt);
  ASSERT_TRUE(file_exists(f.path));
  const std::string text = slurp(f.path);
  EXPECT_EQ(count_substr(text, "<polygon") + count_substr(text, "<path"), tris.size());
  EXPECT_NE(text.find("id=\"legend\""), std::string::npos);
  EXPECT_NE(text.find("log2 chi"), std::string::npos);
  EXPECT_NE(text.find(">1.41<"), std::string::npos);
  EXPECT_NE(text.find(">0.71<"), std::string::npos);
  EXPECT_NE(text.find("&lt;relaxed&gt; &amp; coloured"), std::string::npos);
  EXPECT_NE(text.find("fill=\"#000096\""), std::string::npos); // chi = 1: dark blue
  EXPECT_NE(text.find("fill=\"#808080\""), std::string::npos); // NaN: grey
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  EXPECT_NE(text.find("width=\"900\""), std::string::npos);

  // no legend
  Temp_file g(".svg");
  opt.draw_legend = false;
  write_svg_chi(g.path, pts, tris, chi, opt);
  EXPECT_EQ(slurp(g.path).find("id=\"legend\""), std::string::npos);

  EXPECT_THROW(write_svg_chi(f.path, pts, tris, std::vector<double>(3, 1.0)), Invalid_input_error);
  EXPECT_THROW(write_svg_chi("/nonexistent_dir_lct/x.svg", pts, tris, chi), File_format_error);

  // svg_to_png never throws; if it reports success the PNG exists
  Temp_file png(".png");
  const bool converted = svg_to_png(f.path, png.path);
  if(converted) {
    const std::string head = slurp(png.path).substr(0, 8);
    EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8));
  }
  EXPECT_FALSE(svg_to_png("/nonexistent_dir_lct/x.svg", png.path));
}

TEST(IO_SVG, YAxisPointsUp)
{
  Temp_file f(".svg");
  Svg_options opt;
  opt.draw_legend = false;
  write_svg_chi(f.path, {{{0, 0}}, {{1, 0}}, {{0, 1}}}, {{{0, 1, 2}}}, {1.0}, opt);
  const std::string text = slurp(f.path);
  const std::string tag = "<polygon points=\"";
  const std::size_t p = text.find(tag);
  ASSERT_NE(p, std::string::npos);
  std::istringstream in(text.substr(p + tag.size()));
  double x[3], y[3];
  char comma;
  for(int k = 0; k < 3; ++k)
    in >> x[k] >> comma >> y[k];
  EXPECT_EQ(x[0], x[2]);
  EXPECT_LT(x[0], x[1]);
  EXPECT_EQ(y[0], y[1]);
  EXPECT_GT(y[0], y[2]); // (0,0) is drawn below (0,1)
  EXPECT_NEAR(x[1] - x[0], 900 - 2 * 27, 1e-9); // width_px minus a 3% margin on both sides
}

TEST(IO_SVG, SampleMesh)
{
  ASSERT_TRUE(file_exists(kEx2a)) << kEx2a << " missing from the repository's data/";
  const Medit_mesh m = read_medit_mesh(kEx2a);
  std::vector<std::array<double, 2>> pts;
  for(const auto& p : m.vertices)
    pts.push_back({{p[0], p[1]}});
  std::vector<double> chi;
  for(std::size_t i = 0; i < m.triangles.size(); ++i)
    chi.push_back(std::pow(2.0, std::sin(0.01 * static_cast<double>(i))));
  Temp_file f(".svg");
  write_svg_chi(f.path, pts, m.triangles, chi);
  const std::string text = slurp(f.path);
  EXPECT_EQ(count_substr(text, "<polygon"), m.triangles.size());
  // compact: about 80 bytes per triangle
  EXPECT_LT(text.size(), 100 * m.triangles.size() + 5000);
}

// ---------------------------------------------------------------------------------------------
// CGAL/LCT/IO/Surface_render.h

#include <CGAL/LCT/IO/Surface_render.h>

namespace {

using Face3 = std::array<int, 3>;

// octahedron with vertices +-X, +-Y, +-Z (indices 0..5), faces oriented outward
void octahedron(std::vector<Eigen::Vector3d>& pts, std::vector<Face3>& faces)
{
  pts = {Eigen::Vector3d(1, 0, 0),  Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0),
         Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, 1),  Eigen::Vector3d(0, 0, -1)};
  faces.clear();
  for(int sx = 0; sx < 2; ++sx)
    for(int sy = 0; sy < 2; ++sy)
      for(int sz = 0; sz < 2; ++sz) {
        Face3 f = {{sx, 2 + sy, 4 + sz}};
        if((sx + sy + sz) % 2 == 1)
          std::swap(f[1], f[2]);
        faces.push_back(f);
      }
}

// icosahedron (0, +-1, +-phi) and cyclic permutations; faces are the triples at mutual distance 2,
// oriented outward
void icosahedron(std::vector<Eigen::Vector3d>& pts, std::vector<Face3>& faces)
{
  const double phi = 0.5 * (1 + std::sqrt(5.0));
  pts.clear();
  for(int k = 0; k < 3; ++k)
    for(double a : {-1.0, 1.0})
      for(double b : {-phi, phi}) {
        Eigen::Vector3d p(0, a, b);
        pts.push_back(Eigen::Vector3d(p[(3 - k) % 3], p[(4 - k) % 3], p[(5 - k) % 3]));
      }
  auto edge = [&](int i, int j) { return std::fabs((pts[i] - pts[j]).norm() - 2.0) < 1e-9; };
  faces.clear();
  for(int i = 0; i < 12; ++i)
    for(int j = i + 1; j < 12; ++j)
      for(int k = j + 1; k < 12; ++k)
        if(edge(i, j) && edge(j, k) && edge(i, k)) {
          Face3 f = {{i, j, k}};
          const Eigen::Vector3d n = (pts[j] - pts[i]).cross(pts[k] - pts[i]);
          if(n.dot(pts[i] + pts[j] + pts[k]) < 0)
            std::swap(f[1], f[2]);
          faces.push_back(f);
        }
}

std::size_t count_front(const std::vector<Eigen::Vector3d>& pts, const std::vector<Face3>& faces,
                        const Eigen::Vector3d& view)
{
  std::size_t n = 0;
  for(const Face3& f : faces)
    if((pts[f[1]] - pts[f[0]]).cross(pts[f[2]] - pts[f[0]]).dot(view) > 0)
      ++n;
  return n;
}

// coordinates of the k-th <polygon>
std::vector<double> polygon_coords(const std::string& text, std::size_t k)
{
  const std::string tag = "<polygon points=\"";
  std::size_t p = text.find(tag);
  for(std::size_t i = 0; i < k && p != std::string::npos; ++i)
    p = text.find(tag, p + tag.size());
  std::vector<double> c;
  if(p == std::string::npos)
    return c;
  const std::size_t b = p + tag.size(), e = text.find('"', b);
  std::string s = text.substr(b, e - b);
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream in(s);
  for(double x; in >> x;)
    c.push_back(x);
  return c;
}

} // namespace

TEST(IO_SurfaceRender, OctahedronDefaultView)
{
  std::vector<Eigen::Vector3d> pts;
  std::vector<Face3> faces;
  octahedron(pts, faces);
  ASSERT_EQ(faces.size(), 8u);
  std::vector<double> values;
  for(std::size_t i = 0; i < faces.size(); ++i)
    values.push_back(i / 7.0);
  Temp_file f(".svg");
  Surface_render_options opt;
  opt.title = "octa <test>";
  write_surface_svg(f.path, pts, faces, values, opt);
  ASSERT_TRUE(file_exists(f.path));
  const std::string text = slurp(f.path);
  const std::size_t n_front = count_front(pts, faces, opt.view);
  EXPECT_EQ(n_front, 4u); // view (1, 0.7, 1.3): the faces with normal . view > 0
  EXPECT_EQ(count_substr(text, "<polygon"), n_front);
  EXPECT_NE(text.find("width=\"1000\""), std::string::npos);
  EXPECT_NE(text.find("octa &lt;test&gt;"), std::string::npos);
  EXPECT_NE(text.find("linearGradient"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  // coordinates have at most 1 decimal and lie inside the picture
  for(std::size_t k = 0; k < n_front; ++k) {
    const std::vector<double> c = polygon_coords(text, k);
    ASSERT_EQ(c.size(), 6u);
    for(double x : c) {
      EXPECT_NEAR(x * 10, std::round(x * 10), 1e-9);
      EXPECT_GE(x, 0);
      EXPECT_LE(x, 1000);
    }
  }
  // no legend: nothing but the faces
  opt.draw_legend = false;
  Temp_file g(".svg");
  write_surface_svg(g.path, pts, faces, values, opt);
  const std::string bare = slurp(g.path);
  EXPECT_EQ(count_substr(bare, "<polygon"), n_front);
  EXPECT_EQ(bare.find("<text"), std::string::npos);
}

TEST(IO_SurfaceRender, IcosahedronCullsBackFaces)
{
  std::vector<Eigen::Vector3d> pts;
  std::vector<Face3> faces;
  icosahedron(pts, faces);
  ASSERT_EQ(pts.size(), 12u);
  ASSERT_EQ(faces.size(), 20u);
  const std::vector<double> values(faces.size(), 0.5);
  for(const Eigen::Vector3d& view : {Eigen::Vector3d(1, 0.7, 1.3), Eigen::Vector3d(-0.3, 0.2, -1)}) {
    Surface_render_options opt;
    opt.view = view;
    const std::size_t n_front = count_front(pts, faces, view);
    EXPECT_GT(n_front, 0u);
    EXPECT_LT(n_front, faces.size());
    Temp_file f(".svg");
    write_surface_svg(f.path, pts, faces, values, opt);
    EXPECT_EQ(count_substr(slurp(f.path), "<polygon"), n_front);
    // reversed orientation: exactly the other faces are drawn (the view is generic)
    std::vector<Face3> flipped = faces;
    for(Face3& t : flipped)
      std::swap(t[1], t[2]);
    Temp_file g(".svg");
    write_surface_svg(g.path, pts, flipped, values, opt);
    EXPECT_EQ(count_substr(slurp(g.path), "<polygon"), faces.size() - n_front);
  }
}

TEST(IO_SurfaceRender, UpIsUpAndRightIsRight)
{
  // triangle in the plane y = 0 facing -Y, seen from -Y with Z up: X goes right, Z goes up
  const std::vector<Eigen::Vector3d> pts = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                            Eigen::Vector3d(0, 0, 1)};
  const std::vector<Face3> faces = {{{0, 1, 2}}};
  Surface_render_options opt;
  opt.view = Eigen::Vector3d(0, -2, 0);
  opt.draw_legend = false;
  Temp_file f(".svg");
  write_surface_svg(f.path, pts, faces, {0.0}, opt);
  const std::vector<double> c = polygon_coords(slurp(f.path), 0);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_LT(c[0], c[2]);             // vertex 1 right of vertex 0
  EXPECT_EQ(c[1], c[3]);             // same height
  EXPECT_EQ(c[0], c[4]);             // vertex 2 above vertex 0
  EXPECT_GT(c[1], c[5]);             // (SVG y axis points down)
  EXPECT_NEAR(c[2] - c[0], 940, 0.1); // width 1000 minus a 3% margin on both sides
  // seen from +Y the triangle faces away
  opt.view = Eigen::Vector3d(0, 1, 0);
  write_surface_svg(f.path, pts, faces, {0.0}, opt);
  EXPECT_EQ(count_substr(slurp(f.path), "<polygon"), 0u);
  // an up direction parallel to the view falls back to Y
  opt.view = Eigen::Vector3d(0, 0, 1);
  opt.up = Eigen::Vector3d(0, 0, 5);
  write_surface_svg(f.path, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}, faces,
                    {0.0}, opt);
  const std::vector<double> d = polygon_coords(slurp(f.path), 0);
  ASSERT_EQ(d.size(), 6u);
  EXPECT_LT(d[0], d[2]);
  EXPECT_GT(d[1], d[5]);
}

TEST(IO_SurfaceRender, PainterOrderShadingAndFeatures)
{
  // two triangles facing +Z at z = 1 (near, listed first, red) and z = 0 (far, blue), a tilted
  // one (shaded darker)
  const std::vector<Eigen::Vector3d> pts = {
    Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(0, 1, 1),
    Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
    Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(3, 0, 1), Eigen::Vector3d(2, 1, 0)};
  const std::vector<Face3> faces = {{{0, 1, 2}}, {{3, 4, 5}}, {{6, 7, 8}}};
  Surface_render_options opt;
  opt.view = Eigen::Vector3d(0, 0, 1);
  opt.value_min = -1;
  opt.value_max = 3;
  opt.feature_edges = {{0, 1}, {4, 3}, {0, 4}}; // the last one is no mesh edge
  Temp_file f(".svg");
  write_surface_svg(f.path, pts, faces, {3.0, -1.0, 42.0}, opt);
  const std::string text = slurp(f.path);
  EXPECT_EQ(count_substr(text, "<polygon"), 3u);
  const std::size_t blue = text.find("fill=\"#000096\""), red = text.find("fill=\"#d20000\"");
  ASSERT_NE(blue, std::string::npos); // facing the headlight: unshaded ramp colours
  ASSERT_NE(red, std::string::npos);
  EXPECT_LT(blue, red); // the far triangle is painted first
  // 42 clipped to red, shaded by 0.25 + 0.75 cos 45 deg: 210 * 0.78 = 164
  EXPECT_NE(text.find("fill=\"#a40000\""), std::string::npos);
  // two features drawn, each right after its (only) triangle
  EXPECT_EQ(count_substr(text, "<path d=\"M"), 2u);
  EXPECT_EQ(count_substr(text, "stroke=\"#ff00ff\""), 2u);
  EXPECT_LT(blue, text.find("<path d=\"M"));
  EXPECT_LT(text.find("<path d=\"M"), red);
  EXPECT_GT(text.rfind("<path d=\"M"), red);
  // no mesh edges: faces are outlined in their own colour
  opt.stroke_px = 0;
  opt.feature_edges.clear();
  write_surface_svg(f.path, pts, faces, {3.0, -1.0, 0.0}, opt);
  EXPECT_NE(slurp(f.path).find("fill=\"#d20000\" stroke=\"#d20000\""), std::string::npos);
}

TEST(IO_SurfaceRender, RejectsBadInput)
{
  std::vector<Eigen::Vector3d> pts;
  std::vector<Face3> faces;
  octahedron(pts, faces);
  const std::vector<double> values(faces.size(), 0.5);
  Temp_file f(".svg");
  EXPECT_THROW(write_surface_svg(f.path, {}, faces, values), Invalid_input_error);
  EXPECT_THROW(write_surface_svg(f.path, pts, {}, {}), Invalid_input_error);
  EXPECT_THROW(write_surface_svg(f.path, pts, faces, std::vector<double>(3, 0.5)), Invalid_input_error);
  std::vector<Face3> bad = faces;
  bad[3][1] = 6;
  EXPECT_THROW(write_surface_svg(f.path, pts, bad, values), Invalid_input_error);
  bad[3][1] = -1;
  EXPECT_THROW(write_surface_svg(f.path, pts, bad, values), Invalid_input_error);
  std::vector<Eigen::Vector3d> nan_pts = pts;
  nan_pts[2][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_surface_svg(f.path, nan_pts, faces, values), Invalid_input_error);
  Surface_render_options opt;
  opt.feature_edges = {{0, 7}};
  EXPECT_THROW(write_surface_svg(f.path, pts, faces, values, opt), Invalid_input_error);
  opt = Surface_render_options();
  opt.value_min = opt.value_max = 1;
  EXPECT_THROW(write_surface_svg(f.path, pts, faces, values, opt), Invalid_input_error);
  opt = Surface_render_options();
  opt.view = Eigen::Vector3d::Zero();
  EXPECT_THROW(write_surface_svg(f.path, pts, faces, values, opt), Invalid_input_error);
  EXPECT_THROW(write_surface_svg("/nonexistent_dir_lct/x.svg", pts, faces, values), File_format_error);
  EXPECT_THROW(write_surface_svg("/nonexistent_dir_lct/x.svg", pts, faces, values), Invalid_input_error);
  EXPECT_THROW(write_surface_png("/nonexistent_dir_lct/x.png", pts, faces, values), Invalid_input_error);
  EXPECT_FALSE(file_exists(f.path)); // nothing written by the rejected calls
}

TEST(IO_SurfaceRender, Png)
{
  std::vector<Eigen::Vector3d> pts;
  std::vector<Face3> faces;
  octahedron(pts, faces);
  Surface_render_options opt;
  opt.width_px = 200;
  Temp_file png(".png");
  const std::string svg = png.path.substr(0, png.path.size() - 4) + ".svg";
  bool converted = false;
  try {
    write_surface_png(png.path, pts, faces, std::vector<double>(faces.size(), 0.25), opt);
    converted = true;
  } catch(const File_format_error& e) {
    EXPECT_NE(std::string(e.what()).find("PNG"), std::string::npos) << e.what(); // no converter
  }
  EXPECT_TRUE(file_exists(svg));
  EXPECT_EQ(count_substr(slurp(svg), "<polygon"), 4u);
  if(converted) {
    const std::string head = slurp(png.path).substr(0, 8);
    EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8));
  }
  std::remove(svg.c_str());
}

// ----------------------------------------------------------------------------------------------
// The package's polygon-soup readers (OFF, OBJ, STL, PLY), which replaced CGAL 5.5's in the tools
// after fuzzing found undefined behaviour in those (the first two tests are the fuzzer's inputs)

namespace {
CGAL::LCT::IO::Polygon_soup soup_of(const std::string& ext, const std::string& text)
{
  Temp_file f(ext);
  f.write(text);
  return CGAL::LCT::IO::read_polygon_soup(f.path);
}
std::string soup_error(const std::string& ext, const std::string& text)
{
  try {
    soup_of(ext, text);
  } catch(const CGAL::LCT::File_format_error& e) {
    return e.what();
  }
  return "no error";
}
const std::vector<std::vector<std::size_t>> tetra_faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
} // namespace

TEST(IO_PolygonSoup, FuzzFindingOffHugeIndexIsAnError)
{
  // CGAL 5.5's File_scanner_OFF converted 3e29 to std::size_t (undefined behaviour)
  const std::string e = soup_error(".off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 00000 3 0\n3 0 1 3\n3 0 2 300000000000000000000000000000\n 302\n");
  EXPECT_NE(e.find(":7: expected a vertex index, found '300000000000000000000000000000'"), std::string::npos) << e;
}

TEST(IO_PolygonSoup, FuzzFindingPlyHeaderWithNulBytesIsAnError)
{
  // CGAL 5.5's PLY reader applied an offset to a null pointer on this header
  std::string h = "ply\nformat ascii 1.0ee\neltnm vertex 4\nproperty float x\npbopert";
  h += std::string(60, '\0');
  h += "y float y\nproperty float z\xfb" "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n";
  const std::string e = soup_error(".ply", h);
  EXPECT_NE(e.find(":3: unexpected 'eltnm' in the PLY header"), std::string::npos) << e;
}

TEST(IO_PolygonSoup, ReadsEachFormat)
{
  const auto off = soup_of(".off", "OFF\n# comment\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1 0.5 0.5 0.5\n3 0 2 1\n3 0 1 3 255 0 0\n3 1 2 3\n3 0 3 2\n");
  ASSERT_EQ(off.points.size(), 4u);
  EXPECT_EQ(off.faces, tetra_faces);
  EXPECT_EQ(off.points[3][2], 1.);
  EXPECT_EQ(soup_of(".off", "COFF 4 4 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n0 0 1 1 1 1 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n").faces, tetra_faces);
  const auto obj = soup_of(".obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvt 0 0\nf 1 3 2\nf 1/1 2/1 4/1\nf 2//1 3//1 4//1\nf -4 -1 -2\n");
  EXPECT_EQ(obj.faces, tetra_faces);
  const auto stl = soup_of(".stl", "solid t\nfacet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
                                   "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\nendsolid t\n");
  EXPECT_EQ(stl.points.size(), 4u); // identical points merged
  EXPECT_EQ(stl.faces.size(), 2u);
  EXPECT_EQ(stl.faces[1][0], stl.faces[0][0]);
  // binary STL (header starting with "solid", as many exporters write) and binary PLY, both orders
  const float P[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::string bin = "solid but binary";
  bin.resize(80, ' ');
  const std::uint32_t nt = 4;
  bin.append(reinterpret_cast<const char*>(&nt), 4);
  for(const auto& f : tetra_faces) {
    bin.append(12, '\0');
    for(std::size_t v : f) bin.append(reinterpret_cast<const char*>(P[v]), 12);
    bin.append(2, '\0');
  }
  const auto sb = soup_of(".stl", bin);
  EXPECT_EQ(sb.points.size(), 4u);
  EXPECT_EQ(sb.faces.size(), 4u);
  for(int big = 0; big < 2; ++big) {
    std::string ply = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                      " 1.0\ncomment c\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\nproperty uchar flag\n"
                      "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
    auto put = [&](const void* d, int n) {
      std::string b(reinterpret_cast<const char*>(d), std::size_t(n));
      if(big) std::reverse(b.begin(), b.end());
      ply += b;
    };
    for(const auto& p : P) {
      for(float c : p) { const double x = c; put(&x, 8); }
      const unsigned char flag = 7;
      put(&flag, 1);
    }
    for(const auto& f : tetra_faces) {
      const unsigned char k = 3;
      put(&k, 1);
      for(std::size_t v : f) { const std::int32_t i = std::int32_t(v); put(&i, 4); }
    }
    const auto sp = soup_of(".ply", ply);
    EXPECT_EQ(sp.faces, tetra_faces) << big;
    ASSERT_EQ(sp.points.size(), 4u);
    EXPECT_EQ(sp.points[1][0], 1.) << big;
  }
  const auto pa = soup_of(".ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                  "element face 4\nproperty list uchar int vertex_index\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                  "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  EXPECT_EQ(pa.faces, tetra_faces);
}

TEST(IO_PolygonSoup, MalformedFilesNameTheLineAndTheProblem)
{
  auto has = [](const std::string& e, const std::string& what) {
    return e.find(what) != std::string::npos ? ::testing::AssertionSuccess() : ::testing::AssertionFailure() << e;
  };
  EXPECT_TRUE(has(soup_error(".off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"), ":4: the file ends after 2 of 3 vertices"));
  EXPECT_TRUE(has(soup_error(".off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), ":6: vertex index 3 out of range 0..2"));
  EXPECT_TRUE(has(soup_error(".off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"), ":4: non-finite number 'nan' where a coordinate was expected"));
  EXPECT_TRUE(has(soup_error(".off", "OFF BINARY\n"), "binary OFF is not supported"));
  EXPECT_TRUE(has(soup_error(".off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n5 0 1 2\n"), "face with 5 vertices but 3 numbers"));
  EXPECT_TRUE(has(soup_error(".off", "OFF\n-3 1 0\n"), "negative count"));
  EXPECT_TRUE(has(soup_error(".obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n"), ":3: vertex index 3 out of range (2 vertices so far)"));
  EXPECT_TRUE(has(soup_error(".obj", "v 0 0\n"), ":1: a vertex needs 3 coordinates"));
  EXPECT_TRUE(has(soup_error(".stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n"),
                  ":7: a facet with 2 vertices (3 expected)"));
  EXPECT_TRUE(has(soup_error(".stl", "solid t\nfacet normal 0 0 1\n"), "no endsolid"));
  std::string shortbin(84, ' ');
  const std::uint32_t many = 1000000000u;
  std::memcpy(&shortbin[80], &many, 4);
  EXPECT_TRUE(has(soup_error(".stl", shortbin), "declares 1000000000 triangles but has room for 0"));
  EXPECT_TRUE(has(soup_error(".ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
                                     "property float z\nend_header\n"), "the binary data ends early"));
  EXPECT_TRUE(has(soup_error(".ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n3 0 1 2\n"),
                  "face 0: vertex index 2 out of range"));
  EXPECT_TRUE(has(soup_error(".ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\n"), ":4: unknown PLY type 'quad'"));
  EXPECT_TRUE(has(soup_error(".ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"), "no end_header"));
  EXPECT_TRUE(has(soup_error(".ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n"), "no x, y and z"));
  EXPECT_TRUE(has(soup_error(".xyz", "1 2 3\n"), "unknown surface file extension"));
  // an element of no property and a huge count has no data: no endless loop
  EXPECT_EQ(soup_of(".ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                            "element empty 4000000000000\nend_header\n").points.size(), 0u);
}
