# Built only with clang (-DBCSE_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++).
add_executable(pipeline_fuzz pipeline_fuzz.cpp)
target_compile_options(pipeline_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(pipeline_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(pipeline_fuzz PRIVATE bcse_core)

# The scene loader. With the world component it links bcse_world; without it
# (CI's fuzz build is framework-only, to stay fast) it compiles just the scene
# files of world/ (YAML, templates, meshes through assimp): no Embree, no Bullet.
add_executable(scene_fuzz scene_fuzz.cpp)
target_compile_options(scene_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(scene_fuzz PRIVATE -fsanitize=fuzzer)
if(TARGET bcse_world)
  target_link_libraries(scene_fuzz PRIVATE bcse_world)
else()
  find_package(assimp REQUIRED)
  find_package(yaml-cpp REQUIRED)
  set(world ${PROJECT_SOURCE_DIR}/world)
  target_sources(scene_fuzz PRIVATE ${world}/src/scene_loader.cpp ${world}/src/scene_checks.cpp ${world}/src/scene_model.cpp
                 ${world}/src/scene_templates.cpp ${world}/src/mesh_loader.cpp ${world}/src/mesh_simplify.cpp
                 ${world}/src/geometry.cpp)
  target_include_directories(scene_fuzz PRIVATE ${world}/include)
  target_link_libraries(scene_fuzz PRIVATE bcse_sdk assimp::assimp yaml-cpp)
endif()
