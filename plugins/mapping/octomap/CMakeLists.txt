find_package(octomap QUIET)
if(NOT octomap_FOUND)
  message(WARNING "liboctomap-dev not found (tools/deps.sh installs it): mapping.octomap is not built")
  return()
endif()
find_package(TBB REQUIRED)
bcse_add_plugin(bcse_mapping_octomap SOURCES octomap_plugin.cpp octomap_map.cpp LIBRARIES ${OCTOMAP_LIBRARIES} TBB::tbb)
target_include_directories(bcse_mapping_octomap_objects SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})

if(BCSE_BUILD_TESTS)
  # Compared cell by cell with the TSDF on the same frames: the TSDF map is linked in.
  bcse_add_plugin_test(mapping_octomap_test PLUGIN bcse_mapping_octomap SOURCES octomap_test.cpp
    LIBRARIES bcse_mapping_tsdf_core)
endif()
