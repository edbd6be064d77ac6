bcse_add_plugin(bcse_grasp_topdown SOURCES topdown.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(grasp_topdown_test PLUGIN bcse_grasp_topdown SOURCES topdown_test.cpp)
endif()
