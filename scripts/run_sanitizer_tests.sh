#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer, in build-sanitize/:
# Debian's clang, -O1 -g1, any report aborts the test (-fno-sanitize-recover=all).
#
# What it covers: test_lct, which includes every header of the package, and every TEST of it
# except
# - the tests that run the four tools (lct_mesh_2, lct_remesh_surface, lct_mesh_3, lct_adapt):
#   this build does not build the tools (-DLCT_TESTS_RUN_TOOLS=OFF: they would nearly double its
#   time) and those tests skip themselves (lct_test_tools.h). The headers the tools use are run by
#   the other tests here, the readers also by the fuzzers (run_fuzzers.sh, the same sanitizers);
# - the few below, each covered by a shorter test of the same code (the sanitized build runs 10
#   to 30 times slower than Release):
#   SurfaceRemeshing_.CoarseMetricWithToleranceSettlesWithinTheTolerance  (44 s in Release; the
#       surface error control is run by SurfaceRemeshing_.ErrorControlFindsADentBridgedByATriangle)
#   LctOptimizeMesh3_.ImplicitTorusBoundaryOnTheTrueSurface  (ImplicitEllipsoid... runs the same
#       Labeled_mesh_domain_3 path)
#   IO_GmshProgram.CheckAndRoundTrip  (mostly the gmsh program; Gmsh.h is run by IO_Gmsh*)
#   Volume3_.InternalInterfacesStayInPlaceThroughTheWholePipeline  (120 s here; interfaces are
#       run by Volume3_.AnEnclosedSubdomainKeepsItsInterface and
#       LctOptimizeMesh3_.ComplexWithTwoSubdomainsKeepsItsInterface)
#   HostileMetric_3.TimeLimitEndsWithTheSliverPass  (a timing test, two full runs: 130 s here; the
#       post-passes are run by every volume test)
# Why clang and -O1: the build of test_lct takes about 28 % less time with clang than with gcc 12,
# and -O1 a third less than -O2 (measured on the test files under the same flags).
# The package, documentation and Python tests are the main build's (LCT_SANITIZE skips them).
#   scripts/run_sanitizer_tests.sh [BUILD_DIR]      (default build-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build-sanitize}"
CXX_SAN="${CXX_SAN:-clang++}"
cmake -S . -B "$BUILD" -DCMAKE_CXX_COMPILER="$CXX_SAN" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DLCT_SANITIZE=address,undefined -DLCT_TESTS_RUN_TOOLS=OFF \
      -DLCT_BUILD_BENCHMARKS=OFF -DLCT_BUILD_PYTHON=OFF -DLCT_BUILD_DOC=OFF >/dev/null
cmake --build "$BUILD" -j2 --target test_lct
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$BUILD" --output-on-failure -j2 \
      -E '^(SurfaceRemeshing_\.CoarseMetricWithToleranceSettlesWithinTheTolerance|LctOptimizeMesh3_\.ImplicitTorusBoundaryOnTheTrueSurface|IO_GmshProgram\.CheckAndRoundTrip|Volume3_\.InternalInterfacesStayInPlaceThroughTheWholePipeline|HostileMetric_3\.TimeLimitEndsWithTheSliverPass)$'
