find_package(Threads REQUIRED)
bcse_add_plugin(bcse_view_scorer_belief_visibility SOURCES belief_visibility.cpp plugin.cpp LIBRARIES Threads::Threads)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(view_scorer_belief_visibility_test PLUGIN bcse_view_scorer_belief_visibility
    SOURCES belief_visibility_test.cpp)
endif()
if(BCSE_BUILD_BENCHMARKS)
  # Both scorers side by side on the same map and belief (see the file's header).
  find_package(benchmark REQUIRED)
  add_executable(bench_view_scoring bench_view_scoring.cpp belief_visibility.cpp ../breyer_ig/breyer_ig.cpp)
  target_link_libraries(bench_view_scoring PRIVATE bcse_core Threads::Threads benchmark::benchmark)
endif()
