# bcse_reach: can the arm solve a scene? (evaluation of scene files; links the
# robot and the world). The world-to-robot shape conversion is the sim driver's
# (plugins/robot/sim/scene_conversion.*), compiled in here, not copied.
set(BCSE_SCENE_CONVERSION_DIR ${PROJECT_SOURCE_DIR}/plugins/robot/sim)
add_library(bcse_reach SHARED src/scene_reach.cpp ${BCSE_SCENE_CONVERSION_DIR}/scene_conversion.cpp)
target_include_directories(bcse_reach
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${BCSE_SCENE_CONVERSION_DIR})
target_link_libraries(bcse_reach PUBLIC bcse_sdk PRIVATE bcse_robot bcse_world)
# Installed beside libbcse_robot and libbcse_world: RUNPATH is not inherited from bcse.
set_target_properties(bcse_reach PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS bcse_reach LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

if(BCSE_BUILD_TESTS AND BCSE_SLOW_TESTS)
  add_executable(test_scene_reach tests/test_scene_reach.cpp)
  target_link_libraries(test_scene_reach PRIVATE bcse_reach bcse_robot bcse_world GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_scene_reach PRIVATE BCSE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  gtest_discover_tests(test_scene_reach PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)
endif()

if(BCSE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # The episode reset is the sim driver's own: its sources compiled in (as scene_conversion.cpp is
  # in bcse_reach), since its plugin's object library is defined after this folder.
  add_executable(bench_reach bench/bench_reach.cpp ${BCSE_SCENE_CONVERSION_DIR}/sim_driver.cpp
                             ${BCSE_SCENE_CONVERSION_DIR}/sim_ground_truth.cpp)
  target_include_directories(bench_reach PRIVATE ${BCSE_SCENE_CONVERSION_DIR})
  target_link_libraries(bench_reach PRIVATE bcse_reach bcse_core bcse_robot bcse_world benchmark::benchmark)
  target_compile_definitions(bench_reach PRIVATE BCSE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
endif()
