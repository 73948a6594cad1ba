# Examples quoted by the user manual, and the command-line tools (built on the public API).
foreach(prog lct_mesh_2 lct_optimize_cdt_2 lct_mesh_polygon_2 lct_remesh_surface anisotropic_remeshing_example)
  add_executable(${prog} ${prog}.cpp)
  target_link_libraries(${prog} PRIVATE CGAL::LCT)
endforeach()
add_executable(lct_mesh_3 lct_mesh_3.cpp)
target_link_libraries(lct_mesh_3 PRIVATE CGAL::LCT LCT::TetGen)
get_filename_component(LCT_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data" ABSOLUTE)
target_compile_definitions(anisotropic_remeshing_example PRIVATE LCT_SHARED_DATA_DIR="${LCT_SHARED_DATA_DIR}")
