find_package(benchmark REQUIRED)
add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE bcse_world benchmark::benchmark)
target_compile_definitions(bench_world PRIVATE BCSE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
# Large inputs: the 1M-triangle scene, and (with the framework) the 3000-file extends chain.
if(TARGET bcse_core)
  add_executable(bench_inputs bench_inputs.cpp)
  target_link_libraries(bench_inputs PRIVATE bcse_world bcse_core benchmark::benchmark)
endif()
# Byte-identity check of a scene's history video (before/after a speed change).
add_executable(history_digest history_digest.cpp)
target_link_libraries(history_digest PRIVATE bcse_world)
