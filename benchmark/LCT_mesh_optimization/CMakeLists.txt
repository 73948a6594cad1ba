# Benchmarks: timed drivers printing figures (never pass/fail tests). See README.md here.
add_executable(bench_lct_2 bench_lct_2.cpp)
target_link_libraries(bench_lct_2 PRIVATE CGAL::LCT)
