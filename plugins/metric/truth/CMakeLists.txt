bcse_add_plugin(bcse_metric SOURCES metrics.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(metric_test PLUGIN bcse_metric SOURCES metrics_test.cpp)
endif()
