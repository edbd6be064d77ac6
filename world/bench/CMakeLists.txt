find_package(benchmark REQUIRED)
add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE bcse_world benchmark::benchmark)
target_compile_definitions(bench_world PRIVATE BCSE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
