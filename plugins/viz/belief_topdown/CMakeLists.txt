bcse_add_plugin(bcse_viz_belief_topdown SOURCES belief_topdown.cpp plugin.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(viz_belief_topdown_test PLUGIN bcse_viz_belief_topdown SOURCES belief_topdown_test.cpp)
endif()
