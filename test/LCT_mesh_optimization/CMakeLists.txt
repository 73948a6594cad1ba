# One test executable (CGAL headers are heavy: few translation units, many TESTs each).
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB LCT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_lct ${LCT_TEST_SOURCES})
target_link_libraries(test_lct PRIVATE CGAL::LCT LCT::TetGen GTest::gtest_main)
target_compile_definitions(test_lct PRIVATE LCT_SHARED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data"
                                            LCT_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(test_lct lct_mesh_2 lct_remesh_surface lct_mesh_3)
gtest_discover_tests(test_lct DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
