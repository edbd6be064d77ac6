bcse_add_plugin(bcse_reasoner_oracle SOURCES oracle_reasoner.cpp instruction.cpp plugin.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(oracle_reasoner_test PLUGIN bcse_reasoner_oracle SOURCES oracle_reasoner_test.cpp)
endif()
