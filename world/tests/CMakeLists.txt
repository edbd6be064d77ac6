set(BCSE_WORLD_TEST_DEFS
  BCSE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  BCSE_WORLD_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  BCSE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

add_executable(world_tests
  test_scene_loader.cpp
  test_render_analytic.cpp
  test_render_incremental.cpp
  test_render_digest.cpp
  test_depth_model.cpp
  test_sensor_shared.cpp
  test_physics.cpp
  test_history.cpp
  test_shipped_scenes.cpp
  test_replay.cpp
  test_image_io.cpp
  test_ground_truth.cpp
  test_large_mesh.cpp)
target_link_libraries(world_tests PRIVATE bcse_world GTest::gtest_main)
# Its test files each keep their own helpers under the same names: no unity batches.
set_target_properties(world_tests PROPERTIES UNITY_BUILD OFF)
target_compile_definitions(world_tests PRIVATE ${BCSE_WORLD_TEST_DEFS})
target_include_directories(world_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# History.* renders whole event histories with the sensor model (about 2 minutes
# each under the sanitizers), the 1M-triangle scene takes 4-5 s and 380 MB here (more
# under them): slow, so they run in the main build only.
bcse_discover_tests(world_tests FILTER "-History.*:LargeMesh.Million*" LABELS unit)  # *Shared*: also `shared`
gtest_discover_tests(world_tests TEST_FILTER "History.*:LargeMesh.Million*" PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)

# The generator plays candidate scenes (without rendering the video): 10-20 s
# each, over a minute under the sanitizers: slow.
if(BCSE_SLOW_TESTS)
  add_executable(world_generator_tests test_generator.cpp)
  target_link_libraries(world_generator_tests PRIVATE bcse_world GTest::gtest_main)
  target_compile_definitions(world_generator_tests PRIVATE ${BCSE_WORLD_TEST_DEFS})
  gtest_discover_tests(world_generator_tests PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)
endif()
