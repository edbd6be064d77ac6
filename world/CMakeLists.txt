# bcse_world: the simulated tabletop (scenes, Embree camera, Bullet physics, event history).
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(Bullet REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(bcse_world SHARED
  src/geometry.cpp
  src/mesh_loader.cpp
  src/mesh_simplify.cpp
  src/scene_model.cpp
  src/scene_templates.cpp
  src/scene_loader.cpp
  src/scene_checks.cpp
  src/texture.cpp
  src/renderer.cpp
  src/sensor_model.cpp
  src/physics.cpp
  src/world.cpp
  src/history.cpp
  src/ground_truth.cpp
  src/image_io.cpp
  src/replay.cpp
  src/generator.cpp
  src/outputs.cpp
)
add_library(BeyondCSe::world ALIAS bcse_world)
target_include_directories(bcse_world PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(bcse_world SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS} /usr/include/stb)
target_link_libraries(bcse_world
  PUBLIC bcse_sdk
  PRIVATE bcse_core embree TBB::tbb ${BULLET_LIBRARIES} assimp::assimp yaml-cpp)
# The shipped scenes (the built-in default.yaml, the sets, their meshes): share/bcse/scenes,
# found through bcse::data_file("scenes/...") in an install and in the build tree alike.
bcse_data(${PROJECT_SOURCE_DIR}/scenes)

if(BCSE_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
if(BCSE_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# Developer tool behind `bcse scene render` until the CLI calls render_scene_outputs itself.
add_executable(world_render tools/render_demo.cpp)
target_link_libraries(world_render PRIVATE bcse_world)
add_executable(world_generate tools/generate_demo.cpp)
target_link_libraries(world_generate PRIVATE bcse_world)

# Installed beside libbcse_core: the bcse CLI and the plugins that use it load it from there.
install(TARGETS bcse_world LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
