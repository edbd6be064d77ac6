# robot_driver.sim: the arm in the simulated world (bcse_robot + bcse_world).
if(NOT TARGET bcse_robot OR NOT TARGET bcse_world)
  message(STATUS "plugins/robot/sim: skipped (needs the robot and world components)")
  return()
endif()
bcse_add_plugin(bcse_robot_sim
  SOURCES sim_plugin.cpp sim_driver.cpp scene_conversion.cpp sim_ground_truth.cpp
  LIBRARIES bcse_robot bcse_world)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(robot_sim_driver_test PLUGIN bcse_robot_sim
    SOURCES sim_driver_test.cpp scene_conversion_test.cpp LABELS unit)
  target_compile_definitions(robot_sim_driver_test PRIVATE
    BCSE_ROBOT_SIM_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/test_scenes")
  if(BCSE_SLOW_TESTS)
    bcse_add_plugin_test(robot_sim_shipped_scenes_test PLUGIN bcse_robot_sim
      SOURCES shipped_scenes_test.cpp LABELS slow)
    target_compile_definitions(robot_sim_shipped_scenes_test PRIVATE BCSE_SHIPPED_SCENES="${PROJECT_SOURCE_DIR}/scenes")
  endif()
  # The module itself, opened by the framework's loader.
  add_executable(robot_sim_plugin_load_test sim_plugin_load_test.cpp)
  target_link_libraries(robot_sim_plugin_load_test PRIVATE bcse_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(robot_sim_plugin_load_test PRIVATE BCSE_ROBOT_SIM_MODULE="$<TARGET_FILE:bcse_robot_sim>")
  add_dependencies(robot_sim_plugin_load_test bcse_robot_sim)
  gtest_discover_tests(robot_sim_plugin_load_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
if(BCSE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_robot_sim bench_sim_driver.cpp)
  target_link_libraries(bench_robot_sim PRIVATE bcse_robot_sim_objects benchmark::benchmark)
  target_compile_definitions(bench_robot_sim PRIVATE
    BCSE_ROBOT_SIM_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/test_scenes"
    BCSE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
endif()
