cmake_minimum_required(VERSION 3.14...3.25)
project(LCT_mesh_optimization LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)

add_library(CGAL_LCT INTERFACE)
add_library(CGAL::LCT ALIAS CGAL_LCT)
target_include_directories(CGAL_LCT INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(CGAL_LCT INTERFACE CGAL::CGAL CGAL::Eigen3_support)

# TetGen 1.5 (Debian libtet1.5-dev): the initial tetrahedralisation of the volume pipeline
find_path(TETGEN_INCLUDE_DIR tetgen.h)
find_library(TETGEN_LIBRARY NAMES tet tetgen)
if(NOT TETGEN_INCLUDE_DIR OR NOT TETGEN_LIBRARY)
  message(FATAL_ERROR "TetGen not found: install libtet1.5-dev (scripts/install_dependencies.sh)")
endif()
add_library(LCT_TetGen INTERFACE)
add_library(LCT::TetGen ALIAS LCT_TetGen)
target_include_directories(LCT_TetGen INTERFACE ${TETGEN_INCLUDE_DIR})
target_link_libraries(LCT_TetGen INTERFACE ${TETGEN_LIBRARY})
target_compile_definitions(LCT_TetGen INTERFACE TETLIBRARY)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(LCT_BUILD_TESTS "Build the tests" ON)
option(LCT_BUILD_BENCHMARKS "Build the benchmarks" ON)

enable_testing()
add_subdirectory(examples/LCT_mesh_optimization)
if(LCT_BUILD_TESTS)
  add_subdirectory(test/LCT_mesh_optimization)
endif()
if(LCT_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/LCT_mesh_optimization)
endif()
