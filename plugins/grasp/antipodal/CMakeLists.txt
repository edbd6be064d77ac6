# grasp_generator.antipodal: PCL (cloud, neighbourhoods, normals) stays inside
# sampler.cpp; the gripper comes from the arm's URDF through bcse_robot.
if(NOT TARGET bcse_robot)
  message(STATUS "plugins/grasp/antipodal: skipped (needs the robot component)")
  return()
endif()
find_package(PCL 1.13 QUIET COMPONENTS common kdtree search features segmentation)
if(NOT PCL_FOUND)
  message(STATUS "plugins/grasp/antipodal: skipped (libpcl-dev not found; tools/deps.sh installs it)")
  return()
endif()
# TBB: the sampler checks its poses in parallel (verdicts merged in order).
find_package(TBB REQUIRED)
# zlib: the episode picture's PNG deflate at its fastest level (picture.cpp).
find_package(ZLIB REQUIRED)
bcse_add_plugin(bcse_grasp_antipodal
  SOURCES plugin.cpp antipodal.cpp fine_map.cpp sampler.cpp search_map_clearance.cpp picture.cpp
  LIBRARIES bcse_robot TBB::tbb ZLIB::ZLIB)
# PCL's headers and libraries only for the file that uses them.
# (as system headers, and never /usr/include itself, which would break #include_next).
set(pcl_flags)
foreach(dir ${PCL_INCLUDE_DIRS})
  if(NOT dir STREQUAL "/usr/include")
    list(APPEND pcl_flags "-isystem" "${dir}")
  endif()
endforeach()
set_source_files_properties(sampler.cpp PROPERTIES COMPILE_OPTIONS "${pcl_flags}")
target_link_libraries(bcse_grasp_antipodal_objects PRIVATE ${PCL_LIBRARIES})
if(BCSE_BUILD_TESTS)
  # The driver and the map are the shipped modules, opened by the framework's loader.
  if(BCSE_SLOW_TESTS)
    bcse_add_plugin_test(grasp_antipodal_test PLUGIN bcse_grasp_antipodal SOURCES antipodal_test.cpp LABELS slow)
    target_compile_definitions(grasp_antipodal_test PRIVATE
      BCSE_GRASP_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/test_scenes"
      BCSE_SIM_MODULE="$<TARGET_FILE:bcse_robot_sim>" BCSE_TSDF_MODULE="$<TARGET_FILE:bcse_mapping_tsdf>")
    add_dependencies(grasp_antipodal_test bcse_robot_sim bcse_mapping_tsdf)
  endif()
  # The clearance checks against their point-by-point form (one view: not slow).
  bcse_add_plugin_test(grasp_antipodal_clearance_test PLUGIN bcse_grasp_antipodal SOURCES clearance_test.cpp)
  target_compile_definitions(grasp_antipodal_clearance_test PRIVATE
    BCSE_GRASP_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/test_scenes"
    BCSE_SIM_MODULE="$<TARGET_FILE:bcse_robot_sim>" BCSE_TSDF_MODULE="$<TARGET_FILE:bcse_mapping_tsdf>")
  add_dependencies(grasp_antipodal_clearance_test bcse_robot_sim bcse_mapping_tsdf)
endif()
if(BCSE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_grasp_antipodal bench_antipodal.cpp)
  target_link_libraries(bench_grasp_antipodal PRIVATE bcse_grasp_antipodal_objects benchmark::benchmark)
  target_compile_definitions(bench_grasp_antipodal PRIVATE
    BCSE_GRASP_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/test_scenes" BCSE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
    BCSE_SIM_MODULE="$<TARGET_FILE:bcse_robot_sim>" BCSE_TSDF_MODULE="$<TARGET_FILE:bcse_mapping_tsdf>")
  add_dependencies(bench_grasp_antipodal bcse_robot_sim bcse_mapping_tsdf)
endif()
