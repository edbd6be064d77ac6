bcse_add_plugin(bcse_view_generator_spherical SOURCES spherical.cpp plugin.cpp)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(view_generator_spherical_test PLUGIN bcse_view_generator_spherical SOURCES spherical_test.cpp)
endif()
