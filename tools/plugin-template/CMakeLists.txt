# A BeyondCSe plugin built out of tree against the installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<bcse install prefix> && cmake --build build
#   ctest --test-dir build
#   bcse --plugin-path build run pipeline.yaml
cmake_minimum_required(VERSION 3.25)
project(my_bcse_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(BeyondCSe 0.1 REQUIRED)

bcse_add_plugin(my_plugin SOURCES threshold.cpp)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
bcse_add_plugin_test(my_plugin_test PLUGIN my_plugin SOURCES threshold_test.cpp)
