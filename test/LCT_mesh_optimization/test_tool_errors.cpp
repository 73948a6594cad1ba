// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The manual's table of bad input to the command-line tools (section LCT_bad_input of
// doc/LCT_mesh_optimization/LCT_mesh_optimization.txt) is run row by row: each row's arguments
// must make its tool exit with status 2 within 60 s and print "<tool>: error: " followed by a
// message that contains the row's text. The table is the list of cases: a row added to the manual
// is tested, and a message changed in the code without the manual fails here.

#include <gtest/gtest.h>
#include "lct_test_tools.h"

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Bad_input_row
{
  int line = 0;
  std::string tool, what, args, message;
};

/// the text of each ``code span`` of a table row, in order (double backticks: Doxygen reads a
/// single-backtick span with a quote inside, `a 'b'`, as a quotation)
std::vector<std::string> code_spans(const std::string& row)
{
  std::vector<std::string> out;
  for(std::size_t a = row.find("``"); a != std::string::npos; a = row.find("``", a + 2)) {
    const std::size_t b = row.find("``", a + 2);
    if(b == std::string::npos) break;
    out.push_back(row.substr(a + 2, b - a - 2));
    a = b;
  }
  return out;
}

std::vector<Bad_input_row> manual_rows(std::string& error)
{
  const std::string path = std::string(LCT_DATA_DIR) + "/../doc/LCT_mesh_optimization/LCT_mesh_optimization.txt";
  std::ifstream in(path);
  if(!in) { error = "cannot open " + path; return {}; }
  std::vector<Bad_input_row> rows;
  std::string s;
  bool inside = false;
  for(int n = 1; std::getline(in, s); ++n) {
    if(s.rfind("\\subsection LCT_bad_input", 0) == 0) { inside = true; continue; }
    if(inside && (s.rfind("\\section", 0) == 0 || s.rfind("\\subsection", 0) == 0)) break;
    if(!inside || s.rfind("| ``lct_", 0) != 0) continue;
    // | ``tool`` | what | ``args`` | ``message`` |
    std::vector<std::string> cells;
    std::stringstream ss(s.substr(1));
    for(std::string c; std::getline(ss, c, '|');) cells.push_back(c);
    const std::vector<std::string> spans = code_spans(s);
    if(cells.size() < 4 || spans.size() != 3) {
      error = path + ":" + std::to_string(n) + ": a row needs | ``tool`` | what | ``arguments`` | ``message`` |";
      return {};
    }
    rows.push_back({n, spans[0], cells[1], spans[1], spans[2]});
  }
  if(rows.empty()) error = path + ": no row in the section LCT_bad_input";
  return rows;
}

/// `data/...` arguments are the repository's data directory
std::string with_data_dir(const std::string& args)
{
  std::stringstream in(args), out;
  for(std::string w; in >> w;) out << (w.rfind("data/", 0) == 0 ? std::string(LCT_DATA_DIR) + w.substr(4) : w) << ' ';
  return out.str();
}

} // namespace

TEST(ToolErrors, EveryRowOfTheManualTableOfBadInput)
{
  LCT_REQUIRE_TOOLS();
  std::string error;
  const std::vector<Bad_input_row> rows = manual_rows(error);
  ASSERT_TRUE(error.empty()) << error;
  std::map<std::string, int> per_tool;
  const std::string dir = ::testing::TempDir();
  const std::string out = dir + "lct_tool_error_output.txt";
  for(const Bad_input_row& r : rows) {
    ++per_tool[r.tool];
    // run in a scratch directory (a tool that wrongly accepted the input writes its default outputs there)
    const std::string cmd = "cd '" + dir + "' && timeout 60 " + std::string(LCT_BIN_DIR) + "/" + r.tool + " --quiet " +
                            with_data_dir(r.args) + " > '" + out + "' 2>&1";
    const int st = std::system(cmd.c_str());
    const int rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    std::ifstream o(out);
    const std::string text((std::istreambuf_iterator<char>(o)), std::istreambuf_iterator<char>());
    const std::string where = "manual line " + std::to_string(r.line) + ": " + r.tool + " " + r.args + "\n" + text;
    EXPECT_EQ(rc, 2) << (rc == 124 ? "did not finish in 60 s; " : "") << where;
    const std::string prefix = r.tool + ": error: ";
    const std::size_t at = text.find(prefix);
    EXPECT_NE(at, std::string::npos) << where;
    if(at != std::string::npos)
      EXPECT_NE(text.find(r.message, at), std::string::npos) << "expected the message to contain '" << r.message << "'; " << where;
  }
  // every tool has its rows (the table is not lost or cut)
  for(const char* tool : {"lct_mesh_2", "lct_remesh_surface", "lct_mesh_3", "lct_adapt"})
    EXPECT_GE(per_tool[tool], 12) << tool;
}
