cmake_minimum_required(VERSION 3.14...3.25)
# the package version lives in package_info/LCT_mesh_optimization/version, nowhere else
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/package_info/LCT_mesh_optimization/version" LCT_PACKAGE_VERSION LIMIT_COUNT 1)
project(LCT_mesh_optimization VERSION ${LCT_PACKAGE_VERSION} LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
include(GNUInstallDirs)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)

# <CGAL/LCT/version.h>, generated from the version file
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/CGAL/LCT/version.h @ONLY)

# CGAL::LCT: the header-only package (2D and surfaces)
add_library(CGAL_LCT INTERFACE)
add_library(CGAL::LCT ALIAS CGAL_LCT)
set_target_properties(CGAL_LCT PROPERTIES EXPORT_NAME LCT)
target_include_directories(CGAL_LCT INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(CGAL_LCT INTERFACE CGAL::CGAL CGAL::Eigen3_support)
# TBB (Debian libtbb-dev): the threads of the parallel schedule (named parameter number_of_threads,
# --threads of the tools); without it that schedule runs on one thread and gives the same meshes
find_package(TBB QUIET)
include(CGAL_TBB_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(CGAL_LCT INTERFACE CGAL::TBB_support)
  set(LCT_WITH_TBB ON)
  message(STATUS "LCT: TBB found, number_of_threads runs on threads")
else()
  set(LCT_WITH_TBB OFF)
  message(STATUS "LCT: TBB not found (Debian: libtbb-dev), number_of_threads runs the parallel schedule on one thread")
endif()

# TetGen 1.5 (Debian libtet1.5-dev): the initial tetrahedralisation of the volume pipeline
include(cmake/LCT_TetGen.cmake)
if(NOT LCT_TetGen_FOUND)
  message(FATAL_ERROR "TetGen not found: install libtet1.5-dev (scripts/install_dependencies.sh)")
endif()
# CGAL::LCT_volume: the package and TetGen
add_library(CGAL_LCT_volume INTERFACE)
add_library(CGAL::LCT_volume ALIAS CGAL_LCT_volume)
set_target_properties(CGAL_LCT_volume PROPERTIES EXPORT_NAME LCT_volume)
target_link_libraries(CGAL_LCT_volume INTERFACE CGAL_LCT LCT::TetGen)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# the repository's data files (data/SOURCES.md): tests, example defaults and benchmark defaults read them
set(LCT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# -DLCT_SANITIZE=address,undefined: every target of this build (tests, tools) is compiled and
# linked with those sanitizers, any undefined-behaviour report aborts the program
# (-fno-sanitize-recover); .ci/run runs the test suite of such a build (build-sanitize/)
set(LCT_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
if(LCT_SANITIZE)
  add_compile_options(-fsanitize=${LCT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${LCT_SANITIZE})
  message(STATUS "LCT: sanitizers ${LCT_SANITIZE}")
endif()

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
# the libFuzzer targets (clang only), see test/LCT_mesh_optimization/fuzz/CMakeLists.txt
option(LCT_BUILD_FUZZERS "Add the target lct_fuzz (libFuzzer, needs clang)" OFF)
if(LCT_BUILD_FUZZERS)
  add_subdirectory(test/LCT_mesh_optimization/fuzz)
endif()

# the Python module lct (python/), when Debian's pybind11-dev is installed
option(LCT_BUILD_PYTHON "Build the Python module lct" ON)
if(LCT_BUILD_PYTHON)
  # Debian's interpreter, for which python3-pybind11, numpy and meshio are installed (a python3
  # earlier on PATH, such as a pyenv shim, has none of them); -DPYTHON_EXECUTABLE=... overrides it
  if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module lct")
  endif()
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 not found (Debian: pybind11-dev): the Python module lct is not built")
  endif()
endif()

# Installation: headers, the command-line tools (examples/), and a relocatable CMake package
set(LCT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/LCT_mesh_optimization)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/CGAL/LCT/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/CGAL/LCT)
install(TARGETS CGAL_LCT CGAL_LCT_volume EXPORT LCT_mesh_optimizationTargets)
install(EXPORT LCT_mesh_optimizationTargets NAMESPACE CGAL:: DESTINATION ${LCT_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/LCT_mesh_optimizationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/LCT_mesh_optimizationConfig.cmake INSTALL_DESTINATION ${LCT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/LCT_mesh_optimizationConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/LCT_mesh_optimizationConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/LCT_mesh_optimizationConfigVersion.cmake
              cmake/LCT_TetGen.cmake
        DESTINATION ${LCT_CMAKE_DIR})
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# the HTML manual: target doc (not part of ALL; needs Doxygen), see doc/LCT_mesh_optimization
option(LCT_BUILD_DOC "Add the target doc, the HTML manual (needs Doxygen)" ON)
if(LCT_BUILD_DOC)
  find_package(Doxygen QUIET)
  add_subdirectory(doc/LCT_mesh_optimization)
  # CI builds the manual through the test suite: any Doxygen warning fails this test
  if(LCT_BUILD_TESTS AND DOXYGEN_FOUND)
    add_test(NAME Doc.ManualBuildsWithoutWarnings COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target doc)
    set_tests_properties(Doc.ManualBuildsWithoutWarnings PROPERTIES TIMEOUT 600 RESOURCE_LOCK lct_build_tree)
  endif()
endif()
