find_package(octomap QUIET)
if(NOT octomap_FOUND)
  message(WARNING "liboctomap-dev not found (tools/deps.sh installs it): mapping.octomap is not built")
  return()
endif()
find_package(TBB REQUIRED)
bcse_add_plugin(bcse_mapping_octomap SOURCES octomap_plugin.cpp octomap_map.cpp LIBRARIES ${OCTOMAP_LIBRARIES} TBB::tbb)
target_include_directories(bcse_mapping_octomap_objects SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})

if(BCSE_BUILD_TESTS)
  # Compared cell by cell with the TSDF on the same frames: the TSDF map is linked in from source.
  set(tsdf ${CMAKE_CURRENT_SOURCE_DIR}/../tsdf)
  bcse_add_plugin_test(mapping_octomap_test PLUGIN bcse_mapping_octomap
    SOURCES octomap_test.cpp ${tsdf}/tsdf_map.cpp ${tsdf}/tsdf_volume.cpp ${tsdf}/tsdf_render.cpp ${tsdf}/tsdf_walk.cpp
            ${tsdf}/tsdf_integrate.cpp)
endif()
