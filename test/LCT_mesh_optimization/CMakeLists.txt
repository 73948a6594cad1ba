# One test executable (CGAL headers are heavy: few translation units, many TESTs each).
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB LCT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_lct ${LCT_TEST_SOURCES})
target_link_libraries(test_lct PRIVATE CGAL::LCT_volume GTest::gtest_main)
target_compile_definitions(test_lct PRIVATE LCT_DATA_DIR="${LCT_DATA_DIR}"
                                     LCT_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
# the tests run the four tools; -DLCT_TESTS_RUN_TOOLS=OFF (the sanitizer build) skips those tests
# and does not build the tools (see lct_test_tools.h)
option(LCT_TESTS_RUN_TOOLS "The tests run the tools, built with test_lct" ON)
if(LCT_TESTS_RUN_TOOLS)
  add_dependencies(test_lct lct_mesh_2 lct_remesh_surface lct_mesh_3 lct_adapt)
else()
  target_compile_definitions(test_lct PRIVATE LCT_TESTS_WITHOUT_TOOLS)
endif()
# test_gmsh.cpp: the round trip through the gmsh program when it is installed (Debian: gmsh)
find_program(GMSH_EXECUTABLE gmsh)
if(GMSH_EXECUTABLE)
  target_compile_definitions(test_lct PRIVATE LCT_GMSH_EXECUTABLE="${GMSH_EXECUTABLE}")
endif()
gtest_discover_tests(test_lct DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The two tests below build programs without the sanitizers: a sanitizer build (LCT_SANITIZE)
# leaves them to the main build
if(LCT_SANITIZE)
  return()
endif()

# The installed package as a user's project sees it: cmake --install into a prefix, then the
# consumer project (consumer/) configures with find_package(LCT_mesh_optimization 1.0 CONFIG),
# builds and runs a 2D, a surface and a volume program.
add_test(NAME Package.InstallAndConsume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work -DEXPECTED_VERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(Package.InstallAndConsume PROPERTIES TIMEOUT 900)

# Compile-time refusal: lct_optimize_mesh_2 in place on a constrained Delaunay triangulation must
# fail to compile with the message naming the overload with an output triangulation.
add_executable(compile_fail_optimize_cdt_in_place EXCLUDE_FROM_ALL compile_fail/optimize_cdt_in_place.cpp)
target_link_libraries(compile_fail_optimize_cdt_in_place PRIVATE CGAL::LCT)
add_test(NAME CompileFail.OptimizeCdtInPlace
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_optimize_cdt_in_place)
set_tests_properties(CompileFail.OptimizeCdtInPlace PROPERTIES
  PASS_REGULAR_EXPRESSION "cannot hold the optimised mesh, which is not Delaunay" TIMEOUT 600
  RESOURCE_LOCK lct_build_tree) # one cmake --build at a time in the build tree
