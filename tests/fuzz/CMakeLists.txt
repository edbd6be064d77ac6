# Built only with clang (-DBCSE_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++).
add_executable(pipeline_fuzz pipeline_fuzz.cpp)
target_compile_options(pipeline_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(pipeline_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(pipeline_fuzz PRIVATE bcse_core)
# The scene loader, when the world component is built too.
if(TARGET bcse_world)
  add_executable(scene_fuzz scene_fuzz.cpp)
  target_compile_options(scene_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(scene_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_libraries(scene_fuzz PRIVATE bcse_world)
endif()
