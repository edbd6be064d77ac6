bcse_add_plugin(bcse_belief_volumetric SOURCES volumetric.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(belief_volumetric_test PLUGIN bcse_belief_volumetric SOURCES volumetric_test.cpp)
endif()
