# The Python module lct: the extension _lct (pybind11, one translation unit binding the package's
# public C++ API) and the pure-Python package python/lct/, assembled in ${CMAKE_BINARY_DIR}/python/lct
# so that `PYTHONPATH=<build>/python python3 -c "import lct"` works from the build tree.
# Added by the top-level CMakeLists.txt (option LCT_BUILD_PYTHON) when pybind11 is found; the
# interpreter is the one pybind11 found (configure with -DPYTHON_EXECUTABLE=/usr/bin/python3 to
# pick Debian's, which has numpy and meshio).
if(NOT pybind11_FOUND)
  find_package(pybind11 CONFIG REQUIRED)
endif()

set(LCT_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/lct)

# NO_EXTRAS: no LTO (a CGAL translation unit is heavy enough), no stripping
pybind11_add_module(_lct MODULE NO_EXTRAS src/lct_module.cpp)
target_link_libraries(_lct PRIVATE CGAL::LCT_volume)
set_target_properties(_lct PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LCT_PYTHON_PACKAGE_DIR}
                                      LIBRARY_OUTPUT_DIRECTORY_RELEASE ${LCT_PYTHON_PACKAGE_DIR}
                                      LIBRARY_OUTPUT_DIRECTORY_DEBUG ${LCT_PYTHON_PACKAGE_DIR})

# the pure-Python files next to the extension: copied after each build of _lct, and by the
# target lct_python (always run, so that edits of the .py files reach the build tree)
file(GLOB LCT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lct/*.py)
add_custom_command(TARGET _lct POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LCT_PYTHON_PACKAGE_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${LCT_PYTHON_SOURCES} ${LCT_PYTHON_PACKAGE_DIR}
  COMMENT "lct: Python package in ${LCT_PYTHON_PACKAGE_DIR}")
add_custom_target(lct_python ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LCT_PYTHON_PACKAGE_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${LCT_PYTHON_SOURCES} ${LCT_PYTHON_PACKAGE_DIR}
  DEPENDS _lct ${LCT_PYTHON_SOURCES}
  COMMENT "lct: Python sources")

# the tests: Debian's interpreter (numpy, pytest, meshio, matplotlib) unless told otherwise
if(EXISTS /usr/bin/python3)
  set(LCT_PYTHON_TEST_DEFAULT /usr/bin/python3)
else()
  set(LCT_PYTHON_TEST_DEFAULT ${PYTHON_EXECUTABLE})
endif()
set(LCT_PYTHON_TEST_EXECUTABLE ${LCT_PYTHON_TEST_DEFAULT} CACHE FILEPATH "Python interpreter running the lct pytest suite")
add_test(NAME Python.pytest
  COMMAND ${LCT_PYTHON_TEST_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
# LCT_BIN_DIR: the command-line tools (lct_mesh_2, ...) the tests compare against; the tests
# skip those comparisons where a tool is not built
set_tests_properties(Python.pytest PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LCT_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};LCT_DATA_DIR=${LCT_DATA_DIR};MPLBACKEND=Agg"
  TIMEOUT 300)
