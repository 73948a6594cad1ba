# A project that uses the installed package the way a user's project would:
#   cmake -S test/LCT_mesh_optimization/consumer -B b -DCMAKE_PREFIX_PATH=<install prefix>
# Run by ctest (test Package.InstallAndConsume, run_consumer.cmake) against a fresh install.
cmake_minimum_required(VERSION 3.14...3.25)
project(LCT_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(LCT_mesh_optimization 1.0 CONFIG REQUIRED)
message(STATUS "LCT_mesh_optimization ${LCT_mesh_optimization_VERSION} from ${LCT_mesh_optimization_DIR}")

add_executable(consumer_2d_surface consumer_2d_surface.cpp)
target_link_libraries(consumer_2d_surface PRIVATE CGAL::LCT)          # 2D and surfaces
add_executable(consumer_volume consumer_volume.cpp)
target_link_libraries(consumer_volume PRIVATE CGAL::LCT_volume)       # + TetGen
