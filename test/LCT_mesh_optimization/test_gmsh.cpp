// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors

// Tests of CGAL/LCT/IO/Gmsh.h: MSH 4.1 (ASCII and binary) and 2.2 reading, MSH 4.1 writing, the
// fixtures written by Gmsh in data/, every error class of the reader, the round trip through the
// gmsh program (LCT_GMSH_EXECUTABLE) and the .msh files of lct_mesh_2 (LCT_BIN_DIR).

#include <CGAL/LCT/IO/Gmsh.h>
#include "io_test_helpers.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#ifndef _WIN32
#  include <sys/wait.h>
#  include <unistd.h>
#endif

namespace {

using namespace CGAL::LCT;
using namespace CGAL::LCT::IO;
using namespace lct_test;

// the fixtures next to this file (see data/gmsh_square.geo and data/gmsh_box.geo)
std::string data_dir()
{
  std::string f = __FILE__;
  const std::size_t s = f.find_last_of("/\\");
  return (s == std::string::npos ? std::string(".") : f.substr(0, s)) + "/data/";
}

// a string literal with its NUL bytes
template <std::size_t N>
std::string bytes(const char (&s)[N])
{
  return std::string(s, N - 1);
}

// reads `text` as a .msh file and expects an error on `line` whose message contains `needle`
void expect_msh_error(const std::string& text, long line, const std::string& needle)
{
  Temp_file f(".msh");
  f.write(text);
  const std::string what = expect_format_error([&] { read_gmsh_msh(f.path); }, f.path, line);
  EXPECT_NE(what.find(needle), std::string::npos) << "expected '" << needle << "' in: " << what;
}


std::map<int, int> histogram(const std::vector<int>& refs)
{
  std::map<int, int> h;
  for(int r : refs)
    ++h[r];
  return h;
}

// 2D: triangles, edges, references (0 and negative included), corners and required vertices
Medit_mesh small_2d()
{
  Medit_mesh m;
  m.dimension = 2;
  m.vertices = {{{0.0, 0.0, 0.0}}, {{1.0, 0.0, 0.0}}, {{1.0, 1.0, 0.0}}, {{0.0, 1.0, 0.0}},
                {{0.1 + 0.2, 1.0 / 3.0, 0.0}}, {{-1e-300, 6.02214076e23, 0.0}}};
  m.vertex_refs = {1, 2, 3, 4, 0, -7};
  m.edges = {{{0, 1}}, {{1, 2}}, {{2, 3}}, {{3, 0}}};
  m.edge_refs = {10, 11, 12, 10};
  m.triangles = {{{0, 1, 4}}, {{1, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}}, {{5, 0, 3}}};
  m.triangle_refs = {0, 0, 1, 1, 2};
  m.corners = {0, 1, 2, 3};
  m.required_vertices = {5};
  return m;
}

// a closed surface in 3D: octahedron with feature edges (the equator) and corners
Medit_mesh octahedron()
{
  Medit_mesh m;
  m.dimension = 3;
  m.vertices = {{{1, 0, 0}}, {{0, 1, 0}}, {{-1, 0, 0}}, {{0, -1, 0}}, {{0, 0, 1}}, {{0, 0, -std::sqrt(2.0)}}};
  m.vertex_refs.assign(6, 0);
  m.triangles = {{{0, 1, 4}}, {{1, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}},
                 {{1, 0, 5}}, {{2, 1, 5}}, {{3, 2, 5}}, {{0, 3, 5}}};
  m.triangle_refs.assign(8, 0);
  m.edges = {{{0, 1}}, {{1, 2}}, {{2, 3}}, {{3, 0}}};
  m.edge_refs.assign(4, 1);
  m.corners = {4, 5};
  return m;
}

// a volume: the unit cube cut into 6 tetrahedra (two subdomains) and its 12 boundary triangles
Medit_mesh cube()
{
  Medit_mesh m;
  m.dimension = 3;
  for(int i = 0; i < 8; ++i)
    m.vertices.push_back({{double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)}});
  m.vertices[7][0] = 1.0 + 1e-12;
  m.vertex_refs.assign(8, 0);
  m.tetrahedra = {{{0, 1, 3, 7}}, {{0, 1, 7, 5}}, {{0, 5, 7, 4}}, {{0, 3, 2, 7}}, {{0, 2, 6, 7}}, {{0, 6, 4, 7}}};
  m.tetrahedron_refs = {1, 1, 1, 2, 2, 2};
  m.triangles = {{{0, 2, 3}}, {{0, 3, 1}}, {{4, 5, 7}}, {{4, 7, 6}}, {{0, 1, 5}}, {{0, 5, 4}},
                 {{2, 6, 7}}, {{2, 7, 3}}, {{0, 4, 6}}, {{0, 6, 2}}, {{1, 3, 7}}, {{1, 7, 5}}};
  m.triangle_refs = {1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6};
  return m;
}

void round_trip(const Medit_mesh& m, bool binary)
{
  Temp_file f(".msh");
  write_gmsh_msh(f.path, m, binary);
  const Medit_mesh r = read_gmsh_msh(f.path);
  expect_same(m, r);
}

// A small hand-written MSH 4.1 file: non-contiguous node tags in two blocks out of order,
// elements out of tag order, an entity without physical group, a parametric node block, and
// sections the reader skips.
const char* kHand41 =
  "$MeshFormat\n"               // 1
  "4.1 0 8\n"                   // 2
  "$EndMeshFormat\n"            // 3
  "$Comments\n"                 // 4
  "anything $Nodes 1 2 3\n"     // 5
  "$EndComments\n"              // 6
  "$Entities\n"                 // 7
  "0 2 1 0\n"                   // 8
  "1 0 0 0 1 1 0 1 21 0\n"      // 9  curve 1 in physical 21
  "2 0 0 0 1 1 0 0 0\n"         // 10 curve 2 in no physical group
  "4 0 0 0 1 1 0 2 5 6 0\n"     // 11 surface 4 in physicals 5 and 6
  "$EndEntities\n"              // 12
  "$Nodes\n"                    // 13
  "2 4 10 40\n"                 // 14
  "2 4 0 2\n"                   // 15
  "40\n"                        // 16
  "20\n"                        // 17
  "0 1 0\n"                     // 18
  "1 0 0\n"                     // 19
  "1 1 1 2\n"                   // 20 parametric block on curve 1
  "10\n"                        // 21
  "30\n"                        // 22
  "0 0 0 0.5\n"                 // 23
  "1 1 0 0.25\n"                // 24
  "$EndNodes\n"                 // 25
  "$Elements\n"                 // 26
  "3 5 1 9\n"                   // 27
  "2 4 2 2\n"                   // 28
  "9 10 20 30\n"                // 29
  "3 10 30 40\n"                // 30
  "1 1 1 2\n"                   // 31
  "5 10 20\n"                   // 32
  "1 40 10\n"                   // 33
  "1 2 1 1\n"                   // 34
  "2 20 30\n"                   // 35
  "$EndElements\n"              // 36
  "$NodeData\n"                 // 37
  "1\n\"u\"\n1\n0.0\n3\n0\n1\n4\n10 1\n20 2\n30 3\n40 4\n"
  "$EndNodeData\n";

} // namespace

// ---------------------------------------------------------------------------------------------
// writing and reading back

TEST(IO_Gmsh, RoundTrip2D)
{
  round_trip(small_2d(), false);
  round_trip(small_2d(), true);
  Temp_file f(".msh");
  write_gmsh_msh(f.path, small_2d());
  const std::string text = slurp(f.path);
  EXPECT_EQ(text.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", 0), 0u);
  EXPECT_NE(text.find("0.33333333333333331"), std::string::npos); // 17 significant digits
  EXPECT_NE(text.find("\"Corners\""), std::string::npos);
  EXPECT_NE(text.find("\"RequiredVertices\""), std::string::npos);
  EXPECT_EQ(text.find("\"VertexReferences\""), std::string::npos); // every vertex with a ref is a corner
  // binary: the header, then the integer 1
  Temp_file g(".msh");
  write_gmsh_msh(g.path, small_2d(), true);
  const std::string bin = slurp(g.path);
  ASSERT_GT(bin.size(), 32u);
  EXPECT_EQ(bin.rfind("$MeshFormat\n4.1 1 8\n", 0), 0u);
  int one = 0;
  std::memcpy(&one, bin.data() + 20, 4);
  EXPECT_EQ(one, 1);
}

TEST(IO_Gmsh, RoundTripSurface)
{
  round_trip(octahedron(), false);
  round_trip(octahedron(), true);
}

TEST(IO_Gmsh, RoundTripVolume)
{
  round_trip(cube(), false);
  round_trip(cube(), true);
  Medit_mesh m = cube();
  m.edges = {{{0, 7}}};
  m.edge_refs = {3};
  m.corners = {0, 7};
  m.required_vertices = {7, 1};
  m.vertex_refs[1] = 9;
  m.vertex_refs[2] = -1; // neither corner nor required: VertexReferences
  round_trip(m, false);
  round_trip(m, true);
}

TEST(IO_Gmsh, VertexReferencesWithoutCorners)
{
  Medit_mesh m = octahedron();
  m.corners.clear();
  m.vertex_refs = {0, 3, 0, 0, 4, 1}; // the marker tags skip 1, 3 and 4: Corners 2, RequiredVertices 5
  round_trip(m, false);
  Temp_file f(".msh");
  write_gmsh_msh(f.path, m);
  const std::string text = slurp(f.path);
  EXPECT_NE(text.find("0 6 \"VertexReferences\""), std::string::npos) << text;
  EXPECT_EQ(text.find("\"Corners\""), std::string::npos);
}

TEST(IO_Gmsh, EmptyRefsFlatSurfaceAndVerticesOnly)
{
  Medit_mesh m = small_2d();
  m.vertex_refs.clear();
  m.triangle_refs.clear();
  m.corners.clear();
  m.required_vertices.clear();
  Temp_file f(".msh");
  write_gmsh_msh(f.path, m);
  Medit_mesh r = read_gmsh_msh(f.path);
  EXPECT_EQ(r.vertex_refs, std::vector<int>(m.vertices.size(), 0));
  EXPECT_EQ(r.triangle_refs, std::vector<int>(m.triangles.size(), 0));
  EXPECT_EQ(r.triangles, m.triangles);
  // a dimension 3 mesh with z = 0 everywhere and no tetrahedra reads back as dimension 2
  m.dimension = 3;
  write_gmsh_msh(f.path, m);
  EXPECT_EQ(read_gmsh_msh(f.path).dimension, 2);
  // in 2D the stored z is not written
  m = small_2d();
  m.vertices[4][2] = 5.;
  write_gmsh_msh(f.path, m);
  r = read_gmsh_msh(f.path);
  EXPECT_EQ(r.dimension, 2);
  EXPECT_EQ(r.vertices[4][2], 0.);
  // vertices only, and nothing at all
  Medit_mesh v;
  v.dimension = 3;
  v.vertices = {{{1, 2, 3}}, {{4, 5, 6}}};
  v.vertex_refs = {0, 0};
  round_trip(v, false);
  round_trip(v, true);
  Medit_mesh e;
  write_gmsh_msh(f.path, e);
  r = read_gmsh_msh(f.path);
  EXPECT_TRUE(r.vertices.empty());
  EXPECT_TRUE(r.triangles.empty());
}

TEST(IO_Gmsh, WriterRejectsBadInput)
{
  Temp_file f(".msh");
  Medit_mesh m = small_2d();
  m.triangles[0][1] = 6;
  EXPECT_THROW(write_gmsh_msh(f.path, m), Invalid_input_error);
  m = small_2d();
  m.vertex_refs.pop_back();
  EXPECT_THROW(write_gmsh_msh(f.path, m), Invalid_input_error);
  m = small_2d();
  m.corners.push_back(-1);
  EXPECT_THROW(write_gmsh_msh(f.path, m), Invalid_input_error);
  m = small_2d();
  m.vertices[2][1] = std::nan("");
  EXPECT_THROW(write_gmsh_msh(f.path, m), Invalid_input_error);
  m = small_2d();
  m.dimension = 4;
  EXPECT_THROW(write_gmsh_msh(f.path, m), Invalid_input_error);
  m = small_2d();
  EXPECT_THROW(write_gmsh_msh("/nonexistent_dir_lct/x.msh", m), File_format_error);
  EXPECT_THROW(write_gmsh_msh("/nonexistent_dir_lct/x.msh", m, true), File_format_error);
}

TEST(IO_Gmsh, DispatchOnExtension)
{
  EXPECT_TRUE(is_gmsh_file_name("a/b.msh"));
  EXPECT_TRUE(is_gmsh_file_name("B.MSH"));
  EXPECT_FALSE(is_gmsh_file_name("b.mesh"));
  EXPECT_FALSE(is_gmsh_file_name("msh"));
  Temp_file f(".MSH"), g(".mesh");
  write_mesh_file(f.path, small_2d());
  write_mesh_file(g.path, small_2d());
  EXPECT_EQ(slurp(f.path).rfind("$MeshFormat", 0), 0u);
  EXPECT_EQ(slurp(g.path).rfind("MeshVersionFormatted", 0), 0u);
  expect_same(read_mesh_file(f.path), small_2d());
  expect_same(read_mesh_file(g.path), small_2d());
}

// ---------------------------------------------------------------------------------------------
// files written by Gmsh 4.8 (data/gmsh_*.geo)

TEST(IO_Gmsh, GmshSquare41And22)
{
  for(const char* name : {"gmsh_square_41.msh", "gmsh_square_22.msh"}) {
    SCOPED_TRACE(name);
    const std::string file = data_dir() + name;
    ASSERT_TRUE(file_exists(file)) << file;
    const Medit_mesh m = read_gmsh_msh(file);
    EXPECT_EQ(m.dimension, 2);
    EXPECT_EQ(m.vertices.size(), 12u);
    EXPECT_EQ(m.edges.size(), 8u);
    EXPECT_EQ(m.triangles.size(), 14u);
    EXPECT_TRUE(m.tetrahedra.empty());
    EXPECT_EQ(histogram(m.edge_refs), (std::map<int, int>{{11, 2}, {12, 6}})); // "bottom", "sides"
    EXPECT_EQ(histogram(m.triangle_refs), (std::map<int, int>{{5, 14}}));      // "domain"
    // Physical Point("corner", 7) = {1, 3}: corners with reference 7
    EXPECT_EQ(m.corners, (std::vector<int>{0, 2}));
    EXPECT_TRUE(m.required_vertices.empty());
    EXPECT_EQ(m.vertex_refs[0], 7);
    EXPECT_EQ(m.vertex_refs[2], 7);
    EXPECT_EQ(m.vertex_refs[1], 0);
    EXPECT_EQ(m.vertices[2][0], 1.);
    EXPECT_EQ(m.vertices[2][1], 1.);
    // the boundary edges chain the corners (0,0)-(1,0)-(1,1)-(0,1)
    for(const auto& e : m.edges)
      for(int v : e)
        EXPECT_TRUE(m.vertices[v][0] == 0. || m.vertices[v][0] == 1. || m.vertices[v][1] == 0. || m.vertices[v][1] == 1.);
  }
  expect_same(read_gmsh_msh(data_dir() + "gmsh_square_41.msh"), read_gmsh_msh(data_dir() + "gmsh_square_22.msh"));
}

TEST(IO_Gmsh, GmshBoxAsciiAndBinary)
{
  const Medit_mesh a = read_gmsh_msh(data_dir() + "gmsh_box_41.msh");
  const Medit_mesh b = read_gmsh_msh(data_dir() + "gmsh_box_41_binary.msh");
  for(const Medit_mesh* m : {&a, &b}) {
    EXPECT_EQ(m->dimension, 3);
    EXPECT_EQ(m->vertices.size(), 78u);
    EXPECT_EQ(m->triangles.size(), 154u);
    EXPECT_EQ(m->tetrahedra.size(), 200u);
    EXPECT_TRUE(m->edges.empty());
    EXPECT_TRUE(m->corners.empty());
    EXPECT_EQ(histogram(m->tetrahedron_refs), (std::map<int, int>{{1, 100}, {2, 100}})); // "left", "right"
    EXPECT_EQ(histogram(m->triangle_refs), (std::map<int, int>{{10, 28}, {20, 126}}));  // "bottom", "other"
    // tetrahedra of "left" in x <= 1, of "right" in x >= 1; "bottom" triangles at z = 0
    for(std::size_t t = 0; t < m->tetrahedra.size(); ++t)
      for(int v : m->tetrahedra[t])
        EXPECT_TRUE(m->tetrahedron_refs[t] == 1 ? m->vertices[v][0] <= 1 + 1e-12 : m->vertices[v][0] >= 1 - 1e-12);
    for(std::size_t t = 0; t < m->triangles.size(); ++t) {
      if(m->triangle_refs[t] == 10) {
        for(int v : m->triangles[t])
          EXPECT_LE(std::abs(m->vertices[v][2]), 1e-12);
      }
    }
  }
  expect_same(a, b, 1e-15); // ASCII has 16 significant digits
}

TEST(IO_Gmsh, HandWritten41)
{
  Temp_file f(".msh");
  f.write(kHand41);
  const Medit_mesh m = read_gmsh_msh(f.path);
  EXPECT_EQ(m.dimension, 2); // z = 0 everywhere, no tetrahedra
  ASSERT_EQ(m.vertices.size(), 4u);
  // vertices by increasing tag: 10, 20, 30, 40
  EXPECT_EQ(m.vertices[0], (std::array<double, 3>{{0, 0, 0}}));
  EXPECT_EQ(m.vertices[1], (std::array<double, 3>{{1, 0, 0}}));
  EXPECT_EQ(m.vertices[2], (std::array<double, 3>{{1, 1, 0}}));
  EXPECT_EQ(m.vertices[3], (std::array<double, 3>{{0, 1, 0}}));
  // elements by increasing tag; reference: first physical tag, else the entity tag
  EXPECT_EQ(m.edges, (std::vector<std::array<int, 2>>{{{3, 0}}, {{1, 2}}, {{0, 1}}}));
  EXPECT_EQ(m.edge_refs, (std::vector<int>{21, 2, 21}));
  EXPECT_EQ(m.triangles, (std::vector<std::array<int, 3>>{{{0, 2, 3}}, {{0, 1, 2}}}));
  EXPECT_EQ(m.triangle_refs, (std::vector<int>{5, 5}));
  EXPECT_EQ(m.vertex_refs, std::vector<int>(4, 0));

  // without $Entities: the references are the entity tags
  std::string text = kHand41;
  const std::size_t b = text.find("$Entities"), e = text.find("$EndEntities\n") + 13;
  text.erase(b, e - b);
  f.write(text);
  const Medit_mesh n = read_gmsh_msh(f.path);
  EXPECT_EQ(n.edge_refs, (std::vector<int>{1, 2, 1}));
  EXPECT_EQ(n.triangle_refs, (std::vector<int>{4, 4}));
}

TEST(IO_Gmsh, SkipsLowerDimensionalUnsupportedElements)
{
  // a tetrahedron with a quadrangle (2D, below the 3D elements) and a second-order line: skipped
  const std::string text = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                           "$Nodes\n1 5 1 5\n3 1 0 5\n1\n2\n3\n4\n5\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 0\n$EndNodes\n"
                           "$Elements\n3 3 1 3\n3 1 4 1\n1 1 2 3 4\n2 1 3 1\n2 1 2 5 3\n1 1 8 1\n3 1 2 5\n$EndElements\n";
  Temp_file f(".msh");
  f.write(text);
  const Medit_mesh m = read_gmsh_msh(f.path);
  EXPECT_EQ(m.tetrahedra.size(), 1u);
  EXPECT_EQ(m.tetrahedron_refs, (std::vector<int>{1}));
  EXPECT_TRUE(m.triangles.empty());
  EXPECT_TRUE(m.edges.empty());
  // MSH 2.2: physical 0 means none, the elementary tag is the reference
  const std::string v2 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
                         "$Elements\n3\n1 2 2 0 7 1 2 3\n2 1 2 4 8 1 2\n3 1 0 2 3\n$EndElements\n";
  f.write(v2);
  const Medit_mesh r = read_gmsh_msh(f.path);
  EXPECT_EQ(r.triangle_refs, (std::vector<int>{7}));
  EXPECT_EQ(r.edge_refs, (std::vector<int>{4, 0}));
}

// ---------------------------------------------------------------------------------------------
// errors of the reader

TEST(IO_GmshErrors, MissingFileAndNotGmsh)
{
  const std::string file = "/nonexistent_dir_lct/no_such_file.msh";
  expect_format_error([&] { read_gmsh_msh(file); }, file, 0);
  expect_msh_error("", 0, "no $MeshFormat");
  expect_msh_error("\n\nMeshVersionFormatted 2\n", 3, "$MeshFormat expected first");
  expect_msh_error("$Nodes\n0 0 0 0\n$EndNodes\n", 1, "$MeshFormat expected first");
  expect_msh_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", 0, "no $Nodes section");
  expect_msh_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Elements\n0 0 0 0\n$EndElements\n", 4,
                   "$Elements before $Nodes");
}

TEST(IO_GmshErrors, UnsupportedVersionAndFileType)
{
  expect_msh_error("$MeshFormat\n4 0 8\n$EndMeshFormat\n", 2, "unsupported MSH version '4'");
  expect_msh_error("$MeshFormat\n4.0 0 8\n$EndMeshFormat\n", 2, "unsupported MSH version '4.0'");
  expect_msh_error("$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", 2, "unsupported MSH version");
  expect_msh_error("$MeshFormat\n4.1 2 8\n$EndMeshFormat\n", 2, "unsupported file type 2");
  expect_msh_error("$MeshFormat\n4.1 0 4\n$EndMeshFormat\n", 2, "unsupported data size 4");
  expect_msh_error("$MeshFormat\n2.2 1 8\n\x01\0\0\0\n$EndMeshFormat\n", 2, "binary MSH 2");
  expect_msh_error("$MeshFormat\n4.1 0 8 7\n$EndMeshFormat\n", 2, "expected $EndMeshFormat");
  expect_msh_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$MeshFormat\n", 4, "duplicate section $MeshFormat");
  // binary: the integer 1 in the other byte order, or garbage
  expect_msh_error(bytes("$MeshFormat\n4.1 1 8\n\0\0\0\x01\n$EndMeshFormat\n"), 0, "byte order");
  expect_msh_error(bytes("$MeshFormat\n4.1 1 8\n\x05\0\0\0\n$EndMeshFormat\n"), 0, "bad binary header");
  expect_msh_error(bytes("$MeshFormat\n4.1 1 8\n\x01\0"), 0, "unexpected end of file");
}

TEST(IO_GmshErrors, SectionOrderAndFraming)
{
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"; // lines 1-3
  const std::string nodes = "$Nodes\n1 1 1 1\n2 1 0 1\n1\n0 0 0\n$EndNodes\n"; // lines 4-9
  expect_msh_error(head + nodes + "$Entities\n0 0 0 0\n$EndEntities\n", 10, "$Entities after $Nodes");
  expect_msh_error(head + nodes + nodes, 10, "duplicate section $Nodes");
  expect_msh_error(head + "$EndNodes\n", 4, "unexpected '$EndNodes'");
  expect_msh_error(head + "$Nodes\n1 1 1 1\n2 1 0 1\n1\n0 0 0\n$EndElements\n", 9, "expected $EndNodes");
  expect_msh_error(head + "$Nodes\n1 1 1 1\n2 1 0 1\n1\n0 0 0\n", 8, "missing $EndNodes");
  expect_msh_error(head + nodes + "7 8 9\n", 10, "expected a section");
  expect_msh_error(head + "$Comments\nno end\n", 4, "has no $EndComments");
  expect_msh_error(head + "$PartitionedEntities\n1\n$EndPartitionedEntities\n", 4, "partitioned meshes");
  expect_msh_error(head + "$PhysicalNames\n1\n2 5 domain\n$EndPhysicalNames\n" + nodes, 6, "quoted name");
  expect_msh_error(head + "$PhysicalNames\n1\n2 5 \"domain\n$EndPhysicalNames\n" + nodes, 6, "quoted name");
  expect_msh_error(head + "$PhysicalNames\n1\n4 5 \"x\"\n$EndPhysicalNames\n", 6, "dimension 4 out of range");
  expect_msh_error(head + "$Entities\n2 0 0 0\n1 0 0 0 0\n1 0 0 0 0\n$EndEntities\n", 7, "duplicate entity");
}

TEST(IO_GmshErrors, Truncated)
{
  const std::string full = slurp(data_dir() + "gmsh_square_41.msh");
  ASSERT_FALSE(full.empty());
  // cut inside the coordinates of the last node (line 57 is "0.7187499999993462 0.2812499999995109 0")
  const std::size_t p = full.find("0.7187499999993462 0.2812499999995109");
  ASSERT_NE(p, std::string::npos);
  expect_msh_error(full.substr(0, p + 19), 57, "unexpected end of file in section $Nodes");
  // cut right after the header of that block: its node count cannot fit
  const std::size_t h = full.find("2 1 0 4\n");
  ASSERT_NE(h, std::string::npos);
  expect_msh_error(full.substr(0, h + 8), 49, "node count 4 in section $Nodes is more than the rest of the file");
  // cut inside the last element
  const std::size_t q = full.rfind("$EndElements");
  expect_msh_error(full.substr(0, q - 4), 0, "unexpected end of file in section $Elements");
  // binary fixture cut at every 97th byte: always an error, never a crash
  const std::string bin = slurp(data_dir() + "gmsh_box_41_binary.msh");
  ASSERT_GT(bin.size(), 1000u);
  Temp_file f(".msh");
  int errors = 0;
  for(std::size_t n = 0; n + 1 < bin.size(); n += 97) {
    f.write(bin.substr(0, n));
    try {
      read_gmsh_msh(f.path);
      // only a cut right after a section is a valid file (with fewer sections)
      const std::string head = bin.substr(0, n);
      EXPECT_TRUE(head.size() > 9 && (head.compare(head.size() - 9, 9, "$EndNodes") == 0 ||
                                      head.compare(head.size() - 10, 10, "$EndNodes\n") == 0))
        << "no error for the binary file cut at " << n;
    } catch(const File_format_error&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, 100);
  f.write(bin.substr(0, bin.size() / 2));
  const std::string what = expect_format_error([&] { read_gmsh_msh(f.path); }, f.path, 0);
  EXPECT_NE(what.find("(byte "), std::string::npos) << what;
}

TEST(IO_GmshErrors, BadCounts)
{
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  // node count announced 3, blocks hold 2
  expect_msh_error(head + "$Nodes\n1 3 1 3\n2 1 0 2\n1\n2\n0 0 0\n1 0 0\n$EndNodes\n", 10, "announces 3 nodes");
  // a block larger than the announced total
  expect_msh_error(head + "$Nodes\n1 1 1 2\n2 1 0 2\n1\n2\n0 0 0\n1 0 0\n$EndNodes\n", 6, "more than the 1 nodes");
  // absurd counts are refused before any allocation
  expect_msh_error(head + "$Nodes\n1 99999999999999 1 2\n$EndNodes\n", 5, "more than the rest of the file");
  expect_msh_error(head + "$Nodes\n99999999999 1 1 2\n$EndNodes\n", 5, "more than the rest of the file");
  expect_msh_error(head + "$Nodes\n1 -2 1 2\n$EndNodes\n", 5, "negative node count");
  expect_msh_error(head + "$Nodes\n1 2 1 99999999999999999999\n$EndNodes\n", 5, "expected a node tag");
  const std::string nodes = "$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n"; // lines 4-13
  expect_msh_error(head + nodes + "$Elements\n1 2 1 2\n2 1 2 1\n1 1 2 3\n$EndElements\n", 17, "announces 2 elements");
  expect_msh_error(head + nodes + "$Elements\n1 1 1 1\n2 1 2 2\n1 1 2 3\n2 1 2 3\n$EndElements\n", 16,
                   "more than the 1 elements");
  expect_msh_error(head + nodes + "$Elements\n1 1 1 1\n2 1 2 100000000000\n$EndElements\n", 16,
                   "more than the rest of the file");
  // too many elements for the count: the extra row is reported
  expect_msh_error(head + nodes + "$Elements\n1 1 1 2\n2 1 2 1\n1 1 2 3\n2 1 2 3\n$EndElements\n", 18,
                   "expected $EndElements");
  // MSH 2.2
  expect_msh_error("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n$EndNodes\n", 7, "expected a node tag");
  expect_msh_error("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2000000000\n1 0 0 0\n$EndNodes\n", 5,
                   "more than the rest of the file");
}

TEST(IO_GmshErrors, NodeTags)
{
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const std::string nodes = "$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n"; // lines 4-13
  // an element node missing from $Nodes
  expect_msh_error(head + nodes + "$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 4\n$EndElements\n", 17, "node tag 4 is not in $Nodes");
  expect_msh_error(head + nodes + "$Elements\n1 1 1 1\n2 1 2 1\n1 1 0 3\n$EndElements\n", 17, "node tag 0 is not in $Nodes");
  // node tags outside the announced range, duplicated, zero
  expect_msh_error(head + "$Nodes\n1 2 1 2\n2 1 0 2\n1\n3\n0 0 0\n1 0 0\n$EndNodes\n", 8, "outside the announced range");
  expect_msh_error(head + "$Nodes\n1 2 1 2\n2 1 0 2\n2\n2\n0 0 0\n1 0 0\n$EndNodes\n", 0, "duplicate node tag 2");
  expect_msh_error(head + "$Nodes\n1 2 0 2\n2 1 0 2\n0\n2\n0 0 0\n1 0 0\n$EndNodes\n", 5, "bad node tag range");
  expect_msh_error(head + nodes + "$Elements\n1 1 1 1\n2 1 2 1\n5 1 2 3\n$EndElements\n", 17, "element tag 5 outside");
  expect_msh_error("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n", 0,
                   "duplicate node tag 1");
  expect_msh_error("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n0 0 0 0\n$EndNodes\n", 6, "node tag 0");
  expect_msh_error("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n"
                   "$Elements\n1\n1 1 2 0 1 1 2\n$EndElements\n", 10, "node tag 2 is not in $Nodes");
}

TEST(IO_GmshErrors, NaNAndBadNumbers)
{
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 2\n2 1 0 2\n1\n2\n"; // lines 1-8
  expect_msh_error(head + "0 0 0\n1 nan 0\n$EndNodes\n", 10, "non-finite coordinate");
  expect_msh_error(head + "0 0 -inf\n1 0 0\n$EndNodes\n", 9, "non-finite coordinate");
  expect_msh_error(head + "0 0 1e400\n1 0 0\n$EndNodes\n", 9, "non-finite coordinate");
  expect_msh_error(head + "0 0 0x1\n1 0 0\n$EndNodes\n", 9, "expected a coordinate");
  expect_msh_error(head + "0 0 0\n1 0 0\n$EndNodes\n$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 abc\n$EndElements\n", 15,
                   "expected a node tag");
  expect_msh_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n2 1 2 1\n1\n0 0 0\n$EndNodes\n", 6,
                   "parametric flag 2");
  expect_msh_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n5 1 0 1\n1\n0 0 0\n$EndNodes\n", 6,
                   "entity dimension 5");
  expect_msh_error("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 NaN 0\n$EndNodes\n", 6, "non-finite");
  // binary NaN
  Medit_mesh m = small_2d();
  Temp_file f(".msh");
  write_gmsh_msh(f.path, m, true);
  std::string bin = slurp(f.path);
  const double one_third = 1.0 / 3.0;
  std::string pattern(reinterpret_cast<const char*>(&one_third), 8);
  const std::size_t p = bin.find(pattern);
  ASSERT_NE(p, std::string::npos);
  const double nan = std::nan("");
  bin.replace(p, 8, std::string(reinterpret_cast<const char*>(&nan), 8));
  f.write(bin);
  const std::string what = expect_format_error([&] { read_gmsh_msh(f.path); }, f.path, 0);
  EXPECT_NE(what.find("non-finite coordinate"), std::string::npos) << what;
  EXPECT_NE(what.find("(byte "), std::string::npos) << what;
}

TEST(IO_GmshErrors, ElementTypesAndEntities)
{
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const std::string nodes = "$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n$EndNodes\n"; // 4-15
  // quadrangles are the highest-dimensional elements: refused (the line of the first one)
  expect_msh_error(head + nodes + "$Elements\n2 2 1 2\n1 1 1 1\n1 1 2\n2 1 3 1\n2 1 2 3 4\n$EndElements\n", 21,
                   "element type 3 (quadrangle) is not supported");
  // second-order triangles
  expect_msh_error(head + nodes + "$Elements\n1 1 1 1\n2 1 9 1\n1 1 2 3 4 1 2\n$EndElements\n", 19,
                   "element type 9 (higher-order element) is not supported");
  // unknown type, type of another dimension than its block
  expect_msh_error(head + nodes + "$Elements\n1 1 1 1\n2 1 999 1\n1 1 2 3\n$EndElements\n", 18, "unknown element type 999");
  expect_msh_error(head + nodes + "$Elements\n1 1 1 1\n3 1 2 1\n1 1 2 3\n$EndElements\n", 18, "in a block of dimension 3");
  // entities named by blocks must be declared when $Entities is present
  const std::string ents = "$Entities\n0 0 1 0\n1 0 0 0 1 1 0 0 0\n$EndEntities\n"; // lines 4-7
  expect_msh_error(head + ents + "$Nodes\n1 1 1 1\n2 7 0 1\n1\n0 0 0\n$EndNodes\n", 10, "(dimension 2, tag 7)");
  expect_msh_error(head + ents + "$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n"
                              "$Elements\n1 1 1 1\n2 2 2 1\n1 1 2 3\n$EndElements\n",
                   20, "element block on entity (dimension 2, tag 2)");
  // MSH 2.2: quadrangle mesh
  expect_msh_error("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n"
                   "$Elements\n1\n1 3 2 1 1 1 2 3 4\n$EndElements\n",
                   13, "element type 3 (quadrangle)");
}

// Garbled fixtures (ASCII and binary) give File_format_error or a valid mesh, never a crash or hang.
TEST(IO_GmshErrors, FuzzFixtures)
{
  unsigned long long state = 4321;
  auto rnd = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<std::size_t>(state >> 33);
  };
  const char garbage[] = {'$', ' ', '\n', '-', '.', 'e', 'x', '\0', '9', '0', '+', 'E', '\t', 'N', '"', '\xff'};
  Temp_file f(".msh");
  int ok = 0, errors = 0;
  for(const char* name : {"gmsh_square_41.msh", "gmsh_square_22.msh", "gmsh_box_41_binary.msh"}) {
    const std::string base = slurp(data_dir() + name);
    ASSERT_FALSE(base.empty()) << name;
    for(int it = 0; it < 100; ++it) {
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
        const Medit_mesh m = read_gmsh_msh(f.path);
        const int nv = static_cast<int>(m.vertices.size());
        for(const auto& t : m.triangles)
          for(int v : t)
            ASSERT_TRUE(v >= 0 && v < nv);
        for(const auto& t : m.tetrahedra)
          for(int v : t)
            ASSERT_TRUE(v >= 0 && v < nv);
        for(const auto& e : m.edges)
          for(int v : e)
            ASSERT_TRUE(v >= 0 && v < nv);
        for(int v : m.corners)
          ASSERT_TRUE(v >= 0 && v < nv);
        ASSERT_EQ(m.vertex_refs.size(), m.vertices.size());
        ++ok;
      } catch(const File_format_error&) {
        ++errors;
      }
    }
  }
  EXPECT_EQ(ok + errors, 300);
  EXPECT_GT(errors, 0);
}

// ---------------------------------------------------------------------------------------------
// with the gmsh program: gmsh -check accepts what we write, and ours -> gmsh -> ours keeps every
// vertex, element and reference

#ifndef _WIN32
namespace {

// runs `cmd` with stdout and stderr into `log`; returns the exit status (-1 if it did not exit)
[[maybe_unused]] int run(const std::string& cmd, std::string& log)
{
  Temp_file out(".log");
  const std::string full = cmd + " > '" + out.path + "' 2>&1";
  const int st = std::system(full.c_str());
  log = slurp(out.path);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

} // namespace

TEST(IO_GmshProgram, CheckAndRoundTrip)
{
#ifndef LCT_GMSH_EXECUTABLE
  GTEST_SKIP() << "the gmsh program was not found at configure time (Debian: apt-get install gmsh)";
#else
  const std::string gmsh = LCT_GMSH_EXECUTABLE;
  struct Case { const char* name; Medit_mesh mesh; };
  Medit_mesh both = cube();
  both.edges = {{{0, 7}}};
  both.edge_refs = {3};
  both.corners = {0, 7};
  both.required_vertices = {7, 1};
  both.vertex_refs[1] = 9;
  both.vertex_refs[2] = -1;
  Medit_mesh plane = small_2d();
  plane.vertices[5] = {{-0.5, 0.5, 0.0}}; // not 6e23: Gmsh's duplicate-node tolerance is relative to the box
  const std::vector<Case> cases = {{"2D", plane}, {"surface", octahedron()}, {"volume", cube()}, {"volume+points", both}};
  for(const Case& c : cases)
    for(bool binary : {false, true}) {
      SCOPED_TRACE(std::string(c.name) + (binary ? " binary" : " ASCII"));
      Temp_file ours(".msh"), theirs(".msh"), theirs_bin(".msh");
      write_gmsh_msh(ours.path, c.mesh, binary);
      std::string log;
      EXPECT_EQ(run("'" + gmsh + "' -check '" + ours.path + "'", log), 0) << log;
      EXPECT_EQ(log.find("Error"), std::string::npos) << log;
      EXPECT_EQ(log.find("Warning"), std::string::npos) << log;
      // gmsh reads ours and saves it as MSH 4.1 ASCII (16 significant digits) and binary
      ASSERT_EQ(run("'" + gmsh + "' '" + ours.path + "' -save -format msh41 -o '" + theirs.path + "'", log), 0) << log;
      EXPECT_EQ(log.find("Error"), std::string::npos) << log;
      expect_same(c.mesh, read_gmsh_msh(theirs.path), 1e-15);
      ASSERT_EQ(run("'" + gmsh + "' '" + ours.path + "' -save -format msh41 -bin -o '" + theirs_bin.path + "'", log), 0)
        << log;
      expect_same(c.mesh, read_gmsh_msh(theirs_bin.path));
    }
  // and Gmsh's MSH 2.2 (ASCII) of our file
  Temp_file ours(".msh"), v22(".msh");
  write_gmsh_msh(ours.path, cube());
  std::string log;
  ASSERT_EQ(run("'" + gmsh + "' '" + ours.path + "' -save -format msh22 -o '" + v22.path + "'", log), 0) << log;
  expect_same(cube(), read_gmsh_msh(v22.path), 1e-15);
#endif
}

TEST(IO_GmshProgram, LctMesh2WritesAndReadsMsh)
{
#ifndef LCT_BIN_DIR
  GTEST_SKIP() << "LCT_BIN_DIR is not defined";
#else
  const std::string tool = std::string(LCT_BIN_DIR) + "/lct_mesh_2";
  if(!file_exists(tool))
    GTEST_SKIP() << tool << " is not built";
  Temp_file x(".msh"), y(".msh"), y_mesh(".mesh"), bad(".msh");
  std::string log;
  ASSERT_EQ(run("'" + tool + "' --quiet --metric uniform --box 0,1,0,1 --target-edge-length 0.2 -o '" + x.path + "'", log),
            0)
    << log;
  const Medit_mesh a = read_gmsh_msh(x.path);
  EXPECT_EQ(a.dimension, 2);
  EXPECT_GT(a.triangles.size(), 20u);
  EXPECT_FALSE(a.edges.empty());
  EXPECT_EQ(a.edge_refs, std::vector<int>(a.edges.size(), 1));
  ASSERT_EQ(run("'" + tool + "' --quiet --metric uniform --initial '" + x.path + "' --no-refine --iterations 2 -o '" +
                  y.path + "'",
                log),
            0)
    << log;
  const Medit_mesh b = read_gmsh_msh(y.path);
  EXPECT_EQ(b.vertices.size(), a.vertices.size()); // --no-refine keeps the vertex count
  // the same mesh as Medit: same vertices and triangles
  ASSERT_EQ(run("'" + tool + "' --quiet --metric uniform --initial '" + x.path + "' --no-refine --iterations 2 -o '" +
                  y_mesh.path + "'",
                log),
            0)
    << log;
  const Medit_mesh c = read_medit_mesh(y_mesh.path);
  EXPECT_EQ(c.triangles, b.triangles);
  EXPECT_EQ(c.vertices.size(), b.vertices.size());
  // --evaluate and --domain read .msh too
  EXPECT_EQ(run("'" + tool + "' --quiet --metric uniform --evaluate '" + x.path + "'", log), 0) << log;
  EXPECT_EQ(run("'" + tool + "' --quiet --metric uniform --target-edge-length 0.3 --domain '" + x.path + "'", log), 0)
    << log;
  // a malformed .msh: exit status 2 and the file named
  std::string text = slurp(x.path);
  bad.write(text.substr(0, text.size() / 2));
  EXPECT_EQ(run("'" + tool + "' --quiet --metric uniform --initial '" + bad.path + "' --no-refine", log), 2) << log;
  EXPECT_NE(log.find(bad.path), std::string::npos) << log;
  bad.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n"
            "$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 4\n$EndElements\n");
  EXPECT_EQ(run("'" + tool + "' --quiet --metric uniform --initial '" + bad.path + "' --no-refine", log), 2) << log;
  EXPECT_NE(log.find(":17:"), std::string::npos) << log;
  EXPECT_EQ(run("'" + tool + "' --quiet --metric uniform --box 0,1,0,1 -o /nonexistent_dir_lct/x.msh", log), 2) << log;
#endif
}
#endif
