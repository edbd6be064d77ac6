find_package(TBB REQUIRED)
# The map itself, compiled once: the plugin, the OctoMap test (which compares the two cell by
# cell) and the mapping benchmarks link it.
add_library(bcse_mapping_tsdf_core STATIC tsdf_map.cpp tsdf_volume.cpp tsdf_render.cpp tsdf_walk.cpp tsdf_integrate.cpp)
set_target_properties(bcse_mapping_tsdf_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)
target_compile_features(bcse_mapping_tsdf_core PUBLIC cxx_std_20)
target_include_directories(bcse_mapping_tsdf_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bcse_mapping_tsdf_core PUBLIC bcse_core TBB::tbb)
# The integration kernel is the hot loop: let the vectoriser work on it fully.
set_source_files_properties(tsdf_integrate.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math")
bcse_add_plugin(bcse_mapping_tsdf SOURCES tsdf_plugin.cpp LIBRARIES bcse_mapping_tsdf_core)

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
