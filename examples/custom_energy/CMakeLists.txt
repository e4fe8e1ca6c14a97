# A downstream project: builds against an installed bendlab (cmake --install), found by find_package.
#   cmake -S examples/custom_energy -B build-custom -DCMAKE_PREFIX_PATH=<bendlab prefix> && cmake --build build-custom
cmake_minimum_required(VERSION 3.20)
project(custom_energy LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)  # Jet code at -O0 is ~100x slower
endif()
find_package(bendlab 0.1 REQUIRED)
add_executable(custom_energy main.cpp)
target_link_libraries(custom_energy PRIVATE bendlab::bendlab_scene)
