# Finds TetGen 1.5 (Debian: libtet1.5-dev) and defines the imported target LCT::TetGen
# (headers, library, TETLIBRARY). Used by this project's build and by the installed package
# configuration. Sets LCT_TetGen_FOUND; hints: TETGEN_INCLUDE_DIR, TETGEN_LIBRARY.
if(TARGET LCT::TetGen)
  set(LCT_TetGen_FOUND TRUE)
  return()
endif()
find_path(TETGEN_INCLUDE_DIR tetgen.h)
find_library(TETGEN_LIBRARY NAMES tet tetgen)
if(TETGEN_INCLUDE_DIR AND TETGEN_LIBRARY)
  add_library(LCT::TetGen UNKNOWN IMPORTED)
  set_target_properties(LCT::TetGen PROPERTIES
    IMPORTED_LOCATION "${TETGEN_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "TETLIBRARY")
  set(LCT_TetGen_FOUND TRUE)
else()
  set(LCT_TetGen_FOUND FALSE)
endif()
