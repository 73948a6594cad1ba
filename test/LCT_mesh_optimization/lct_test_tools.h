// The tests that run the tools (lct_mesh_2, lct_remesh_surface, lct_mesh_3, lct_adapt in
// LCT_BIN_DIR). A build configured with -DLCT_TESTS_RUN_TOOLS=OFF (the sanitizer build of
// scripts/run_sanitizer_tests.sh, where the four tools would nearly double the build time) does
// not build them: the tests that run a tool start with LCT_REQUIRE_TOOLS() and are skipped there.
// (IO_GmshProgram.LctMesh2WritesAndReadsMsh needs no such line: it skips when lct_mesh_2 is absent.)
#ifndef LCT_TEST_TOOLS_H
#define LCT_TEST_TOOLS_H

#include <gtest/gtest.h>

#ifdef LCT_TESTS_WITHOUT_TOOLS
#define LCT_REQUIRE_TOOLS() GTEST_SKIP() << "the tools are not built in this build tree (LCT_TESTS_RUN_TOOLS=OFF)"
#else
#define LCT_REQUIRE_TOOLS() static_cast<void>(0)
#endif

#endif // LCT_TEST_TOOLS_H
