bcse_add_plugin(bcse_view_scorer_breyer_ig SOURCES breyer_ig.cpp plugin.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(view_scorer_breyer_ig_test PLUGIN bcse_view_scorer_breyer_ig SOURCES breyer_ig_test.cpp)
endif()
