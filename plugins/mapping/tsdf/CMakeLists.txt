find_package(TBB REQUIRED)
bcse_add_plugin(bcse_mapping_tsdf SOURCES tsdf_plugin.cpp tsdf_map.cpp tsdf_volume.cpp tsdf_render.cpp tsdf_walk.cpp tsdf_integrate.cpp LIBRARIES TBB::tbb)
# The integration kernel is the hot loop: let the vectoriser work on it fully.
set_source_files_properties(tsdf_integrate.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math")

set(BCSE_MAPPING_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared)
if(NOT EXISTS ${BCSE_MAPPING_SHARED_DIR} AND EXISTS ${PROJECT_SOURCE_DIR}/../../shared)
  set(BCSE_MAPPING_SHARED_DIR ${PROJECT_SOURCE_DIR}/../../shared)  # a worktree one level deeper
endif()

if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(mapping_tsdf_test PLUGIN bcse_mapping_tsdf SOURCES tsdf_test.cpp tsdf_render_test.cpp)
  # Its test files each keep their own helpers under the same names: no unity batches.
  set_target_properties(mapping_tsdf_test PROPERTIES UNITY_BUILD OFF)
endif()
if(BCSE_BUILD_TESTS AND BCSE_SLOW_TESTS AND TARGET bcse_world)  # bcse_world reads the 16-bit depth PNGs
  bcse_add_plugin_test(mapping_tsdf_shared_test PLUGIN bcse_mapping_tsdf
    SOURCES tsdf_shared_test.cpp ../common/seven_scenes.cpp LIBRARIES bcse_world LABELS slow)
  target_compile_definitions(mapping_tsdf_shared_test PRIVATE BCSE_SHARED_DIR="${BCSE_MAPPING_SHARED_DIR}")
endif()
