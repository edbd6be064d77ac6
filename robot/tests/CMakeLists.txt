# Unit tests: fast ones carry LABELS unit, the longer physics runs LABELS slow.
set(BCSE_ROBOT_TEST_DEFS BCSE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

function(bcse_robot_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bcse_robot GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${BCSE_ROBOT_TEST_DEFS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  bcse_discover_tests(${name} LABELS ${label})  # *Shared* tests also get the label `shared`
endfunction()

bcse_robot_test(test_robot_model unit test_robot_model.cpp)
bcse_robot_test(test_robot_ik unit test_robot_ik.cpp test_scene_fixtures.cpp)
bcse_robot_test(test_robot_collision unit test_robot_collision.cpp test_scene_fixtures.cpp)
bcse_robot_test(test_robot_motion unit test_robot_motion.cpp test_scene_fixtures.cpp)
bcse_robot_test(test_robot_grasp unit test_robot_grasp.cpp)
bcse_robot_test(test_map_obstacles unit test_map_obstacles.cpp)
