add_subdirectory(fixtures)

add_executable(framework_tests
  loader_test.cpp
  pipeline_test.cpp
  bad_pipelines_test.cpp
  scheduler_test.cpp
  program_test.cpp
  cli_test.cpp
)
target_link_libraries(framework_tests PRIVATE bcse_core GTest::gtest GTest::gtest_main)
# Its test files each keep their own helpers under the same names: no unity batches.
set_target_properties(framework_tests PROPERTIES UNITY_BUILD OFF)
add_dependencies(framework_tests fixture_good fixture_wrong_abi fixture_abi_3 fixture_wrong_fingerprint fixture_no_entry
  fixture_duplicate fixture_throwing_register fixture_half_bad fixture_crashing_ctor fixture_exiting_ctor)
if(TARGET bcse)
  add_dependencies(framework_tests bcse)
endif()
if(TARGET bcse_std)
  add_dependencies(framework_tests bcse_std)
endif()
if(TARGET bcse_robot_sim)
  add_dependencies(framework_tests bcse_robot_sim)  # Cli.ArmHome...: the driver's declared params
endif()
target_compile_definitions(framework_tests PRIVATE
  BCSE_FIXTURE_DIR="${BCSE_FIXTURE_DIR}"
  BCSE_TEST_PIPELINES="${CMAKE_CURRENT_SOURCE_DIR}/pipelines"
  BCSE_PROJECT_PIPELINES="${PROJECT_SOURCE_DIR}/pipelines"
  BCSE_PLUGIN_DIR="${BCSE_PLUGIN_OUTPUT_DIR}"
  BCSE_BIN="${CMAKE_BINARY_DIR}/bin/bcse")
# The main job twice on the built-in scene (minutes under the sanitizers) and a
# generated scene's solvability check: slow.
gtest_discover_tests(framework_tests TEST_FILTER "-Cli.SameSeedSameResultsBytes:Cli.SceneGenerateSkipsASeedWithNoValidSceneAndWritesTheNext"
  PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
gtest_discover_tests(framework_tests TEST_FILTER "Cli.SameSeedSameResultsBytes:Cli.SceneGenerateSkipsASeedWithNoValidSceneAndWritesTheNext"
  PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)

# The SDK as a third party sees it: install, build the plugin template out of
# tree, run its own test, then load it from a pipeline.
add_test(NAME sdk.OutOfTreePluginBuildsLoadsAndRuns
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_BINARY_DIR}/sdk-test -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk/out_of_tree.cmake)
set_tests_properties(sdk.OutOfTreePluginBuildsLoadsAndRuns PROPERTIES LABELS "slow;sdk" TIMEOUT 600)

# The installed bcse, from another folder, on its own share/bcse (scenes, arm model,
# pipelines): install, no source path in the binaries, validate, one episode (slow).
if(TARGET bcse AND TARGET bcse_robot_sim)
  add_test(NAME install.InstalledBcseRunsTheDefaultSceneFromItsPrefix
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_BINARY_DIR}/install-test -P ${CMAKE_CURRENT_SOURCE_DIR}/install/installed_bcse.cmake)
  set_tests_properties(install.InstalledBcseRunsTheDefaultSceneFromItsPrefix PROPERTIES LABELS "slow;install" TIMEOUT 600)
endif()

# The main job on scenes/visible through the CLI (about a minute or two: label slow).
if(BCSE_SLOW_TESTS AND TARGET bcse AND TARGET bcse_robot_sim)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(main_job_slow_test main_job_visible_test.cpp)
  target_link_libraries(main_job_slow_test PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  add_dependencies(main_job_slow_test bcse bcse_robot_sim)
  foreach(p bcse_std bcse_reasoner_oracle bcse_metric bcse_grasp_topdown bcse_grasp_antipodal)
    if(TARGET ${p})
      add_dependencies(main_job_slow_test ${p})
    endif()
  endforeach()
  target_compile_definitions(main_job_slow_test PRIVATE BCSE_BIN="${CMAKE_BINARY_DIR}/bin/bcse"
    BCSE_PROJECT_PIPELINES="${PROJECT_SOURCE_DIR}/pipelines" BCSE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  gtest_discover_tests(main_job_slow_test PROPERTIES LABELS slow TIMEOUT 900 DISCOVERY_TIMEOUT 60)
endif()
# The method's search through the CLI on a hidden-target scene, with each map backend (label slow).
if(BCSE_SLOW_TESTS AND TARGET bcse AND TARGET bcse_robot_sim AND TARGET bcse_mapping_octomap)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(method_search_slow_test method_search_test.cpp)
  target_link_libraries(method_search_slow_test PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  foreach(p bcse_robot_sim bcse_std bcse_reasoner_oracle bcse_metric bcse_grasp_topdown bcse_grasp_antipodal
          bcse_mapping_tsdf bcse_mapping_octomap bcse_belief_volumetric bcse_view_generator_spherical
          bcse_view_scorer_belief_visibility bcse_viz_belief_topdown bcse_tracker_lk bcse_video bcse_truth_history)
    if(TARGET ${p})
      add_dependencies(method_search_slow_test ${p})
    endif()
  endforeach()
  add_dependencies(method_search_slow_test bcse)
  target_compile_definitions(method_search_slow_test PRIVATE BCSE_BIN="${CMAKE_BINARY_DIR}/bin/bcse"
    BCSE_PROJECT_PIPELINES="${PROJECT_SOURCE_DIR}/pipelines" BCSE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  gtest_discover_tests(method_search_slow_test PROPERTIES LABELS slow TIMEOUT 300 DISCOVERY_TIMEOUT 60)
endif()
# A 1M-triangle mesh in a scene, one episode of examples/past_sighting.yaml through the CLI.
if(BCSE_SLOW_TESTS AND TARGET bcse AND TARGET bcse_robot_sim AND TARGET bcse_reasoner_oracle AND TARGET bcse_world)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(large_mesh_episode_test large_mesh_episode_test.cpp)
  target_link_libraries(large_mesh_episode_test PRIVATE bcse_world GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  add_dependencies(large_mesh_episode_test bcse bcse_robot_sim bcse_reasoner_oracle)
  target_compile_definitions(large_mesh_episode_test PRIVATE BCSE_BIN="${CMAKE_BINARY_DIR}/bin/bcse"
    BCSE_PROJECT_PIPELINES="${PROJECT_SOURCE_DIR}/pipelines")
  gtest_discover_tests(large_mesh_episode_test PROPERTIES LABELS slow TIMEOUT 300 DISCOVERY_TIMEOUT 60)
endif()
# bcse bench end to end on fixture pipelines (fast: seconds).
add_executable(bench_tests bench_test.cpp)
target_link_libraries(bench_tests PRIVATE GTest::gtest GTest::gtest_main)
add_dependencies(bench_tests fixture_bench_hazards)
if(TARGET bcse)
  add_dependencies(bench_tests bcse)
endif()
if(TARGET bcse_std)
  add_dependencies(bench_tests bcse_std)
endif()
target_compile_definitions(bench_tests PRIVATE
  BCSE_FIXTURE_DIR="${BCSE_FIXTURE_DIR}"
  BCSE_PLUGIN_DIR="${BCSE_PLUGIN_OUTPUT_DIR}"
  BCSE_BENCH_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bench"
  BCSE_BIN="${CMAKE_BINARY_DIR}/bin/bcse")
gtest_discover_tests(bench_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
# bcse run's records under crashes, exits, signals, full disks and a second writer.
add_executable(records_tests records_test.cpp)
target_link_libraries(records_tests PRIVATE GTest::gtest GTest::gtest_main)
add_dependencies(records_tests fixture_bench_hazards)
if(TARGET bcse)
  add_dependencies(records_tests bcse)
endif()
if(TARGET bcse_std)
  add_dependencies(records_tests bcse_std)
endif()
target_compile_definitions(records_tests PRIVATE
  BCSE_FIXTURE_DIR="${BCSE_FIXTURE_DIR}"
  BCSE_BENCH_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bench"
  BCSE_BIN="${CMAKE_BINARY_DIR}/bin/bcse")
gtest_discover_tests(records_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
