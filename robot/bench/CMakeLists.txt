find_package(benchmark REQUIRED)
add_executable(bench_robot bench_robot.cpp ../tests/test_scene_fixtures.cpp)
target_link_libraries(bench_robot PRIVATE bcse_robot benchmark::benchmark)
