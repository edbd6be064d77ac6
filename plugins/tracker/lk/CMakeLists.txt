# tracker.lk: OpenCV pyramidal Lucas-Kanade (OpenCV stays inside this plugin).
find_package(OpenCV QUIET COMPONENTS core imgproc video imgcodecs)
if(NOT OpenCV_FOUND)
  message(STATUS "plugins/tracker/lk: skipped (needs libopencv-dev)")
  return()
endif()
bcse_add_plugin(bcse_tracker_lk SOURCES lk_tracker.cpp plugin.cpp LIBRARIES opencv_core opencv_imgproc opencv_video)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(tracker_lk_test PLUGIN bcse_tracker_lk SOURCES lk_tracker_test.cpp
    LIBRARIES opencv_imgcodecs)
  target_compile_definitions(tracker_lk_test PRIVATE BCSE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    BCSE_PLUGIN_DIR="${BCSE_PLUGIN_OUTPUT_DIR}" BCSE_SCENES="${PROJECT_SOURCE_DIR}/scenes")
  bcse_add_plugin_test(tracker_lk_sim_test PLUGIN bcse_tracker_lk SOURCES lk_tracker_sim_test.cpp LABELS slow)
  target_compile_definitions(tracker_lk_sim_test PRIVATE
    BCSE_PLUGIN_DIR="${BCSE_PLUGIN_OUTPUT_DIR}" BCSE_SCENES="${PROJECT_SOURCE_DIR}/scenes")
  foreach(dep bcse_tracker_oracle bcse_robot_sim)
    if(TARGET ${dep})
      add_dependencies(tracker_lk_sim_test ${dep})
    endif()
  endforeach()
endif()
if(BCSE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(tracker_lk_bench lk_tracker_bench.cpp)
  target_link_libraries(tracker_lk_bench PRIVATE bcse_tracker_lk_objects benchmark::benchmark)
  target_compile_definitions(tracker_lk_bench PRIVATE BCSE_PLUGIN_DIR="${BCSE_PLUGIN_OUTPUT_DIR}"
    BCSE_SCENES="${PROJECT_SOURCE_DIR}/scenes")
endif()
