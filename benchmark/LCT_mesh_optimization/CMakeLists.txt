# Benchmarks: timed drivers printing figures (never pass/fail tests). See README.md here.
add_executable(bench_lct_2 bench_lct_2.cpp)
target_link_libraries(bench_lct_2 PRIVATE CGAL::LCT)
# the repository's data/ (2d/ex2a_bamg_1284.mesh for Example II's relaxation row); --data-dir overrides it
target_compile_definitions(bench_lct_2 PRIVATE LCT_DATA_DIR="${LCT_DATA_DIR}")
# surface remeshing: ours (lct_remesh_surface's pipeline) vs CGAL's isotropic_remeshing; meshes/ of data/
add_executable(bench_surface bench_surface.cpp)
target_link_libraries(bench_surface PRIVATE CGAL::LCT)
target_compile_definitions(bench_surface PRIVATE LCT_DATA_DIR="${LCT_DATA_DIR}")
# volumes: ours (lct_mesh_3's pipeline) on Figs. 14-16 vs TetGen's quality mesher at the same vertex count
add_executable(bench_volume bench_volume.cpp)
target_link_libraries(bench_volume PRIVATE CGAL::LCT_volume)
target_compile_definitions(bench_volume PRIVATE LCT_DATA_DIR="${LCT_DATA_DIR}")
# the 3D counterpart of the adaptive loop: interpolation error of a spherical front, ours vs TetGen
add_executable(bench_adapt_3 bench_adapt_3.cpp)
target_link_libraries(bench_adapt_3 PRIVATE CGAL::LCT_volume)
# cost per vertex against mesh size (issue 15): 2D Example I from 2k to 2M vertices
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE CGAL::LCT)
