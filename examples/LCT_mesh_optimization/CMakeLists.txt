# Examples quoted by the user manual, and the command-line tools (built on the public API).
foreach(prog lct_mesh_2 lct_optimize_cdt_2 lct_mesh_polygon_2 lct_remesh_surface)
  add_executable(${prog} ${prog}.cpp)
  target_link_libraries(${prog} PRIVATE CGAL::LCT)
endforeach()
