# video.*: generic stages over videos, boxes and pixel tracks (grounding, past-track recovery).
bcse_add_plugin(bcse_video SOURCES video_stages.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(video_stages_test PLUGIN bcse_video SOURCES video_stages_test.cpp)
  # pipelines/recover.yaml end to end in the simulated world, with the modules it loads.
  add_executable(recovery_sim_test recovery_sim_test.cpp)
  target_link_libraries(recovery_sim_test PRIVATE bcse_core GTest::gtest GTest::gtest_main)
  find_package(nlohmann_json 3 REQUIRED)
  target_link_libraries(recovery_sim_test PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(recovery_sim_test PRIVATE BCSE_PLUGIN_DIR="${BCSE_PLUGIN_OUTPUT_DIR}"
    BCSE_PIPELINES="${PROJECT_SOURCE_DIR}/pipelines" BCSE_SCENES="${PROJECT_SOURCE_DIR}/scenes")
  foreach(dep bcse_video bcse_robot_sim bcse_reasoner_oracle bcse_tracker_lk bcse_metric_event_track bcse_std)
    if(TARGET ${dep})
      add_dependencies(recovery_sim_test ${dep})
    endif()
  endforeach()
  gtest_discover_tests(recovery_sim_test PROPERTIES LABELS "slow" DISCOVERY_TIMEOUT 60)
endif()
