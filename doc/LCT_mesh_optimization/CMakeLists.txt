# The HTML manual: `cmake --build build --target doc` writes build/doc/html/index.html.
# Standalone Doxygen (Debian's doxygen 1.9.4), without CGAL's documentation tree; any Doxygen
# warning fails the target (WARN_AS_ERROR = FAIL_ON_WARNINGS: all warnings are printed, then
# Doxygen exits with an error). The target is not part of ALL.
#
# Added by the top-level CMakeLists.txt (add_subdirectory(doc/LCT_mesh_optimization)); any other
# project can add it too (LCT_SOURCE_DIR, the repository root, defaults to ../.. of this file).
if(NOT DEFINED LCT_SOURCE_DIR)
  # this directory is doc/LCT_mesh_optimization of the repository
  get_filename_component(LCT_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
endif()

find_package(Doxygen)
if(NOT DOXYGEN_FOUND)
  set(LCT_NO_DOXYGEN "Doxygen not found: the HTML manual (target doc) cannot be built; install \
doxygen (scripts/install_dependencies.sh) and re-run cmake")
  message(STATUS "${LCT_NO_DOXYGEN}")
  # a target doc that says so
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/no_doxygen.cmake" "message(FATAL_ERROR \"${LCT_NO_DOXYGEN}\")\n")
  add_custom_target(doc COMMAND ${CMAKE_COMMAND} -P "${CMAKE_CURRENT_BINARY_DIR}/no_doxygen.cmake" VERBATIM)
  return()
endif()

set(LCT_DOC_OUTPUT_DIR "${CMAKE_BINARY_DIR}/doc")

# the package version (package_info/LCT_mesh_optimization/version), shown next to the title
set(LCT_DOC_VERSION "")
if(EXISTS "${LCT_SOURCE_DIR}/package_info/LCT_mesh_optimization/version")
  file(STRINGS "${LCT_SOURCE_DIR}/package_info/LCT_mesh_optimization/version" LCT_DOC_VERSION LIMIT_COUNT 1)
endif()

# the figure numbering filter (number_figures.awk) needs awk; without it figures are unnumbered
find_program(LCT_AWK_EXECUTABLE NAMES awk mawk gawk)
mark_as_advanced(LCT_AWK_EXECUTABLE)
if(LCT_AWK_EXECUTABLE)
  set(LCT_DOC_FILTER_PATTERNS
      "\"*.txt=${LCT_AWK_EXECUTABLE} -f ${CMAKE_CURRENT_SOURCE_DIR}/number_figures.awk\"")
else()
  set(LCT_DOC_FILTER_PATTERNS "")
endif()

# formulas are rendered by MathJax 2: a local copy (Debian: libjs-mathjax) when there is one, so
# that the manual also reads offline, otherwise the CDN; LCT_DOC_MATHJAX_RELPATH overrides both
find_path(LCT_MATHJAX_DIR MathJax.js
          PATHS /usr/share/javascript/mathjax /usr/share/mathjax /usr/local/share/mathjax
          NO_DEFAULT_PATH)
mark_as_advanced(LCT_MATHJAX_DIR)
set(LCT_DOC_MATHJAX_RELPATH "" CACHE STRING
    "Where the manual loads MathJax 2 from (Doxygen's MATHJAX_RELPATH; empty: automatic)")
if(LCT_DOC_MATHJAX_RELPATH)
  set(LCT_DOC_MATHJAX "${LCT_DOC_MATHJAX_RELPATH}")
elseif(LCT_MATHJAX_DIR)
  set(LCT_DOC_MATHJAX "file://${LCT_MATHJAX_DIR}")
else()
  set(LCT_DOC_MATHJAX "https://cdn.jsdelivr.net/npm/mathjax@2")
endif()

configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in" "${LCT_DOC_OUTPUT_DIR}/Doxyfile" @ONLY)

add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} -E remove_directory "${LCT_DOC_OUTPUT_DIR}/html"
  COMMAND Doxygen::doxygen "${LCT_DOC_OUTPUT_DIR}/Doxyfile"
  COMMAND ${CMAKE_COMMAND} -E echo "The manual: ${LCT_DOC_OUTPUT_DIR}/html/index.html"
  WORKING_DIRECTORY "${LCT_DOC_OUTPUT_DIR}"
  SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in"
  COMMENT "Building the HTML manual with Doxygen ${DOXYGEN_VERSION}"
  VERBATIM)
