# The libFuzzer targets (issue 16): one executable, lct_fuzz --target=NAME, built by clang with
# -fsanitize=fuzzer,address,undefined. Configure a separate build tree:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DLCT_BUILD_FUZZERS=ON
#   cmake --build build-fuzz --target lct_fuzz
# and run them with run_fuzzers.sh (this directory).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LCT_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(lct_fuzz EXCLUDE_FROM_ALL lct_fuzz.cpp)
target_link_libraries(lct_fuzz PRIVATE CGAL::LCT_volume)
target_compile_options(lct_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                                        -fno-omit-frame-pointer -O2 -g1
                                        -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/coverage_ignorelist.txt)
target_link_options(lct_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
# an edit of the ignorelist rebuilds the target (the compiler reads it, CMake does not know)
set_source_files_properties(lct_fuzz.cpp PROPERTIES OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/coverage_ignorelist.txt)
