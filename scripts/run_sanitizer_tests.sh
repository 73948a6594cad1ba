#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer (gcc, -O2 -g1, any report
# aborts the test: -fno-sanitize-recover=all), in build-sanitize/: every C++ test (test_lct and
# the tools it runs) except the few below, each covered by a shorter test of the same headers (the
# sanitized build runs about 12 times slower than Release):
#   SurfaceRemeshing_.CoarseMetricWithToleranceSettlesWithinTheTolerance  (44 s in Release; the
#       surface error control is run by SurfaceRemeshing_.ErrorControlFindsADentBridgedByATriangle)
#   LctOptimizeMesh3_.ImplicitTorusBoundaryOnTheTrueSurface  (ImplicitEllipsoid... runs the same
#       Labeled_mesh_domain_3 path)
#   EndToEnd2_.ExampleIII_20000_vertices  (the other EndToEnd2_ examples run the same 2D code)
#   IO_GmshProgram.CheckAndRoundTrip  (mostly the gmsh program; Gmsh.h is run by IO_Gmsh*)
# The package, documentation and Python tests are the main build's (LCT_SANITIZE skips them).
#   scripts/run_sanitizer_tests.sh [BUILD_DIR]      (default build-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build-sanitize}"
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
      -DLCT_SANITIZE=address,undefined -DLCT_BUILD_BENCHMARKS=OFF -DLCT_BUILD_PYTHON=OFF -DLCT_BUILD_DOC=OFF >/dev/null
cmake --build "$BUILD" -j2 --target test_lct
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$BUILD" --output-on-failure -j2 \
      -E '^(SurfaceRemeshing_\.CoarseMetricWithToleranceSettlesWithinTheTolerance|LctOptimizeMesh3_\.ImplicitTorusBoundaryOnTheTrueSurface|EndToEnd2_\.ExampleIII_20000_vertices|IO_GmshProgram\.CheckAndRoundTrip)$'
