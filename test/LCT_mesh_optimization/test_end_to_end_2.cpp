// End-to-end tests: the paper's 2D examples with quality thresholds (metric space, H_tau = mean of
// the vertex tensors), and the command-line tool's handling of bad input (exit code 2).
#include <CGAL/lct_optimize_mesh_2.h>
#include <CGAL/LCT/Paper_metric_fields_2.h>
#include <CGAL/LCT/Quality_report_2.h>
#include <CGAL/LCT/IO/Medit.h>
#include <gtest/gtest.h>
#include "lct_test_tools.h"

#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <sys/wait.h>

namespace {
namespace lct = CGAL::LCT::parameters;
typedef Eigen::Vector2d P2;
const std::string data_dir = LCT_DATA_DIR;

std::vector<std::vector<P2>> square(double lo, double hi)
{
  return {{P2(lo, lo), P2(hi, lo), P2(hi, hi), P2(lo, hi)}};
}

CGAL::LCT::Quality_report_2 mesh_example(const std::string& name, double scale, std::size_t nv = 0)
{
  const auto metric = CGAL::LCT::paper::named_metric_2(name, scale);
  std::vector<P2> pts;
  std::vector<std::array<int, 3>> tris;
  const auto rc = CGAL::LCT::mesh_polygon_2(square(metric.xmin, metric.xmax), metric, pts, tris, lct::number_of_vertices(nv));
  // the alternating loop must settle by itself (no split/collapse limit cycle up to the cap)
  EXPECT_TRUE(rc == CGAL::CONVERGENCE_REACHED || rc == CGAL::ALL_VERTICES_FROZEN) << "return code " << int(rc);
  return CGAL::LCT::compute_quality_report_2(pts, tris, metric, metric.function);
}

void print(const char* name, const CGAL::LCT::Quality_report_2& q)
{
  std::printf("%s: %zu vertices, xi %.3f/%.3f, theta %.2f/%.2f, r6 %.3f\n", name, q.vertices, q.xi.min, q.xi.avg,
              q.theta.min, q.theta.avg, q.r6);
}
} // namespace

TEST(EndToEnd2_, ExampleI_from_boundary)
{
  const auto q = mesh_example("ex1", 5.9);
  print("ex1", q);
  // issue #2's thresholds (BAMG at this metric: 2291 vertices, xi 0.51/0.90, theta 24.0/51.5, r6 0.75)
  EXPECT_GE(q.vertices, 2000u);
  EXPECT_LE(q.vertices, 2600u);
  EXPECT_GE(q.xi.min, 0.58);
  EXPECT_GE(q.xi.avg, 0.89);
  EXPECT_GE(q.theta.min, 29.0);
  EXPECT_GE(q.theta.avg, 51.5);
  EXPECT_GE(q.r6, 0.75);
}

TEST(EndToEnd2_, ExampleII_relax_bamg_mesh_vertex_count_kept)
{
  const auto metric = CGAL::LCT::paper::named_metric_2("ex2a", 2.7);
  const auto m = CGAL::LCT::IO::read_medit_mesh(data_dir + "/2d/ex2a_bamg_1284.mesh");
  std::vector<P2> pts;
  for(const auto& p : m.vertices) pts.emplace_back(p[0], p[1]);
  std::vector<std::array<int, 3>> tris = m.triangles;
  for(auto& t : tris)
    if(CGAL::LCT::internal::signed_volume<2>({{pts[t[0]], pts[t[1]], pts[t[2]]}}) < 0) std::swap(t[1], t[2]);
  const auto q0 = CGAL::LCT::compute_quality_report_2(pts, tris, metric);
  print("ex2a BAMG", q0);
  CGAL::LCT::optimize_triangle_mesh_2(pts, tris, m.edges, metric, lct::relaxation_only(true));
  const auto q = CGAL::LCT::compute_quality_report_2(pts, tris, metric);
  print("ex2a BAMG relaxed", q);
  EXPECT_EQ(q.vertices, 1284u);
  EXPECT_GT(q.xi.min, q0.xi.min);
  EXPECT_GE(q.xi.min, 0.60);       // issue: >= 0.35 (BAMG's own mesh: 0.13)
  EXPECT_GE(q.theta.min, 27.0);    // issue: >= 18
  EXPECT_GE(q.theta.avg, 50.3);    // issue: >= 50
  EXPECT_GE(q.r6, 0.72);           // issue: >= 0.66
}

TEST(EndToEnd2_, ExampleII_from_boundary)
{
  const auto q = mesh_example("ex2a", 2.7);
  print("ex2a", q);
  EXPECT_GE(q.xi.min, 0.55);
  EXPECT_GE(q.theta.min, 26.0);
}

TEST(EndToEnd2_, ExampleIV_vertex_target)
{
  const auto q = mesh_example("ex4", 1., 2316);
  print("ex4", q);
  EXPECT_NEAR(double(q.vertices), 2316., 0.05 * 2316.);
  EXPECT_GE(q.xi.min, 0.55);
  EXPECT_GE(q.theta.min, 28.0);
  EXPECT_GE(q.theta.avg, 51.0);
}

TEST(EndToEnd2_, ExampleIII_20000_vertices)
{
  LCT_REQUIRE_TOOLS();
  const auto q = mesh_example("ex3", 1., 20000);
  print("ex3", q);
  EXPECT_NEAR(double(q.vertices), 20000., 0.05 * 20000.);
  EXPECT_GE(q.xi.min, 0.55);
  EXPECT_GE(q.theta.min, 28.0);
  EXPECT_GE(q.r6, 0.68);
}

// ---------------------------------------------------------------- command-line tool
namespace {
int run_tool(const std::string& args)
{
  const std::string cmd = std::string(LCT_BIN_DIR) + "/lct_mesh_2 --quiet " + args + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
std::string tmp_file(const std::string& name, const std::string& content)
{
  const std::string p = ::testing::TempDir() + "lct_e2e_" + name;
  std::ofstream(p) << content;
  return p;
}
} // namespace

TEST(EndToEnd2_, Tool_runs_and_writes_outputs)
{
  LCT_REQUIRE_TOOLS();
  const std::string out = ::testing::TempDir() + "lct_e2e_out";
  ASSERT_EQ(run_tool("--metric ex1 --metric-scale 1 -o " + out + ".mesh --svg " + out + ".svg --report " + out +
                     ".json --vtu " + out + ".vtu"), 0);
  const auto m = CGAL::LCT::IO::read_medit_mesh(out + ".mesh");
  EXPECT_GT(m.triangles.size(), 100u);
  EXPECT_FALSE(m.edges.empty());
  std::ifstream js(out + ".json");
  std::string all((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("\"r6\""), std::string::npos);
  EXPECT_NE(all.find("\"xi\""), std::string::npos);
}

TEST(EndToEnd2_, Tool_bad_input_exits_2)
{
  LCT_REQUIRE_TOOLS();
  EXPECT_EQ(run_tool("--metric nope"), 2);
  EXPECT_EQ(run_tool("--metric ex1 --metric-scale -3"), 2);
  EXPECT_EQ(run_tool("--box 1,0,0,1"), 2);
  EXPECT_EQ(run_tool("--box 0,1,0"), 2);
  EXPECT_EQ(run_tool("--frobnicate"), 2);
  EXPECT_EQ(run_tool("--initial /nonexistent/file.mesh"), 2);
  EXPECT_EQ(run_tool("--vertices 1000 --no-refine"), 2);
  const std::string hdr = "MeshVersionFormatted 2\nDimension 2\n";
  // truncated triangles section
  EXPECT_EQ(run_tool("--initial " + tmp_file("trunc.mesh", hdr + "Vertices\n3\n0 0 0\n1 0 0\n0 1 0\nTriangles\n2\n1 2 3 0\n")), 2);
  // index out of range
  EXPECT_EQ(run_tool("--initial " + tmp_file("range.mesh", hdr + "Vertices\n3\n0 0 0\n1 0 0\n0 1 0\nTriangles\n1\n1 2 4 0\nEnd\n")), 2);
  // degenerate triangle
  EXPECT_EQ(run_tool("--initial " + tmp_file("degen.mesh", hdr + "Vertices\n3\n0 0 0\n1 0 0\n2 0 0\nTriangles\n1\n1 2 3 0\nEnd\n")), 2);
  // open boundary
  EXPECT_EQ(run_tool("--domain " + tmp_file("open.mesh", hdr + "Vertices\n3\n0 0 0\n1 0 0\n0 1 0\nEdges\n2\n1 2 0\n2 3 0\nEnd\n")), 2);
  // self-intersecting (bow-tie) boundary
  EXPECT_EQ(run_tool("--domain " + tmp_file("bowtie.mesh", hdr + "Vertices\n4\n0 0 0\n1 1 0\n1 0 0\n0 1 0\nEdges\n4\n1 2 0\n2 3 0\n3 4 0\n4 1 0\nEnd\n")), 2);
  // NaN / non-SPD tensors in a .sol
  const std::string bg = tmp_file("bg.mesh", hdr + "Vertices\n3\n0 0 0\n1 0 0\n0 1 0\nTriangles\n1\n1 2 3 0\nEnd\n");
  const std::string nan_sol = tmp_file("nan.sol", "MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n3\n1 3\n1 0 1\nnan 0 1\n1 0 1\nEnd\n");
  const std::string neg_sol = tmp_file("neg.sol", "MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n3\n1 3\n1 0 1\n1 0 -1\n1 0 1\nEnd\n");
  EXPECT_EQ(run_tool("--metric-sol " + nan_sol + " --metric-mesh " + bg), 2);
  EXPECT_EQ(run_tool("--metric-sol " + neg_sol + " --metric-mesh " + bg), 2);
}

// --metric-tensor: a constant anisotropic metric on [0,1]^2 without a file. M = diag(400, 25):
// unit edges are 0.05 long across x and 0.2 along y.
TEST(EndToEnd2_, Tool_constant_tensor_metric)
{
  LCT_REQUIRE_TOOLS();
  const std::string out = ::testing::TempDir() + "lct_e2e_tensor";
  ASSERT_EQ(run_tool("--metric-tensor 400,0,25 -o " + out + ".mesh"), 0);
  const auto m = CGAL::LCT::IO::read_medit_mesh(out + ".mesh");
  std::set<std::pair<int, int>> edges;
  for(const auto& t : m.triangles)
    for(int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  double dx = 0, dy = 0, metric_length = 0;
  for(const auto& e : edges) {
    const double ax = std::abs(m.vertices[e.first][0] - m.vertices[e.second][0]);
    const double ay = std::abs(m.vertices[e.first][1] - m.vertices[e.second][1]);
    dx += ax; dy += ay; metric_length += std::sqrt(400 * ax * ax + 25 * ay * ay);
  }
  EXPECT_LT(dx / dy, 0.5); // 0.25 for edges that follow the metric exactly
  EXPECT_NEAR(metric_length / double(edges.size()), 1., 0.2);
  for(const auto& v : m.vertices) {
    EXPECT_GE(std::min(v[0], v[1]), -1e-12);
    EXPECT_LE(std::max(v[0], v[1]), 1. + 1e-12);
  }
  EXPECT_EQ(run_tool("--metric-tensor 1,2,1"), 2);          // not positive definite
  EXPECT_EQ(run_tool("--metric-tensor 1,0"), 2);            // three numbers needed
  EXPECT_EQ(run_tool("--metric-tensor 1,0,inf"), 2);
  EXPECT_EQ(run_tool("--metric ex1 --metric-tensor 1,0,1"), 2); // two metrics
}

TEST(EndToEnd2_, Tool_interpolated_metric_from_sol)
{
  LCT_REQUIRE_TOOLS();
  const std::string hdr = "MeshVersionFormatted 2\nDimension 2\n";
  const std::string bg = tmp_file("bg2.mesh", hdr + "Vertices\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\nTriangles\n2\n1 2 3 0\n1 3 4 0\nEnd\n");
  const std::string sol = tmp_file("ok.sol", "MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n4\n1 3\n400 0 100\n400 0 100\n100 0 400\n100 0 400\nEnd\n");
  const std::string rep = ::testing::TempDir() + "lct_e2e_sol.json";
  EXPECT_EQ(run_tool("--metric-sol " + sol + " --metric-mesh " + bg + " --report " + rep), 0);
}
