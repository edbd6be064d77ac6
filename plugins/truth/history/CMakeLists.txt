bcse_add_plugin(bcse_truth_history SOURCES truth_history.cpp plugin.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(truth_history_test PLUGIN bcse_truth_history SOURCES truth_history_test.cpp)
endif()
