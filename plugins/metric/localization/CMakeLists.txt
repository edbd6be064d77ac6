bcse_add_plugin(bcse_metric_localization SOURCES localization.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(localization_metric_test PLUGIN bcse_metric_localization SOURCES localization_test.cpp)
endif()
