bcse_add_plugin(bcse_std SOURCES std_plugin.cpp lift.cpp basic.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(std_plugin_test PLUGIN bcse_std SOURCES std_plugin_test.cpp)
endif()
