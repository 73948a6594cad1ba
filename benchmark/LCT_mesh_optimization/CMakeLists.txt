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
# cost per vertex against mesh size (issue 15): 2D Example I from 2k to 2M vertices, volumes Fig. 15 from 6k to 550k
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE CGAL::LCT_volume)
# quality_spread.py: the paper examples' figures over nearby metric scales (see README.md); the
# test only checks that the script runs the tool and summarises (two runs of two examples)
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME Benchmark.QualitySpreadScriptRuns
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/quality_spread.py --tool $<TARGET_FILE:lct_mesh_2>
                   --runs 2 --examples ex1,ex2a --markdown)
  set_tests_properties(Benchmark.QualitySpreadScriptRuns PROPERTIES
    PASS_REGULAR_EXPRESSION "\\| ex2a \\| 2 \\| 0\\.[0-9]+ / " TIMEOUT 120)
endif()
