// Helpers shared by the reader/writer tests (test_io.cpp, test_gmsh.cpp): temporary files, file
// contents, the File_format_error expectation and the comparison of two Medit_mesh images.
#ifndef LCT_TEST_IO_TEST_HELPERS_H
#define LCT_TEST_IO_TEST_HELPERS_H

#include <CGAL/LCT/Exceptions.h>
#include <CGAL/LCT/IO/Medit.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#ifndef _WIN32
#  include <unistd.h>
#endif

namespace lct_test {

// unique file name under the test temp directory; the file is removed by the destructor
struct Temp_file
{
  std::string path;
  explicit Temp_file(const std::string& suffix)
  {
    static std::atomic<int> counter(0);
    std::string dir = ::testing::TempDir();
    if(dir.empty())
      dir = "/tmp/";
    if(dir.back() != '/')
      dir += '/';
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "_" + info->name() : std::string("io");
#ifndef _WIN32
    name += "_" + std::to_string(static_cast<long>(::getpid()));
#endif
    name += "_" + std::to_string(counter++);
    path = dir + "lct_" + name + suffix;
  }
  ~Temp_file() { std::remove(path.c_str()); }
  void write(const std::string& text) const
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
};

inline std::string slurp(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline bool file_exists(const std::string& f) { return std::ifstream(f).good(); }

// Runs f, expects a File_format_error whose message contains the file name and, if line > 0,
// ":<line>:"; returns the message.
inline std::string expect_format_error(const std::function<void()>& f, const std::string& file, long line)
{
  try {
    f();
  } catch(const CGAL::LCT::File_format_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_EQ(e.file(), file);
    if(line > 0) {
      EXPECT_EQ(e.line(), line) << what;
      EXPECT_NE(what.find(":" + std::to_string(line) + ":"), std::string::npos) << what;
    }
    return what;
  } catch(const std::exception& e) {
    ADD_FAILURE() << "expected File_format_error, got another exception: " << e.what();
    return std::string();
  }
  ADD_FAILURE() << "expected File_format_error, nothing thrown";
  return std::string();
}

// every section equal; coordinates equal up to `rel` (0: bit for bit)
inline void expect_same(const CGAL::LCT::IO::Medit_mesh& a, const CGAL::LCT::IO::Medit_mesh& b, double rel = 0.)
{
  EXPECT_EQ(a.dimension, b.dimension);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for(std::size_t i = 0; i < a.vertices.size(); ++i)
    for(std::size_t k = 0; k < 3; ++k) {
      if(rel == 0.)
        EXPECT_EQ(a.vertices[i][k], b.vertices[i][k]) << "vertex " << i << " coordinate " << k;
      else
        EXPECT_NEAR(a.vertices[i][k], b.vertices[i][k], rel * (1. + std::abs(a.vertices[i][k])))
          << "vertex " << i << " coordinate " << k;
    }
  EXPECT_EQ(a.vertex_refs, b.vertex_refs);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.edge_refs, b.edge_refs);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangle_refs, b.triangle_refs);
  EXPECT_EQ(a.tetrahedra, b.tetrahedra);
  EXPECT_EQ(a.tetrahedron_refs, b.tetrahedron_refs);
  EXPECT_EQ(a.corners, b.corners);
  EXPECT_EQ(a.required_vertices, b.required_vertices);
}

} // namespace lct_test

#endif // LCT_TEST_IO_TEST_HELPERS_H
