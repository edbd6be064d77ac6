find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)

add_executable(bcse
  bcse/main.cpp
  bcse/common.cpp
  bcse/cmd_plugins.cpp
  bcse/cmd_validate.cpp
  bcse/cmd_run.cpp
  bcse/cmd_reason.cpp
  bcse/cmd_bench.cpp
  bcse/bench/experiment.cpp
  bcse/bench/runner.cpp
  bcse/bench/report.cpp
)
target_link_libraries(bcse PRIVATE bcse_core CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog yaml-cpp)
if(TARGET bcse_world)
  target_sources(bcse PRIVATE bcse/cmd_scene.cpp)
  target_link_libraries(bcse PRIVATE bcse_world)
  target_compile_definitions(bcse PRIVATE BCSE_HAVE_WORLD)
endif()
if(TARGET bcse_reach)
  target_link_libraries(bcse PRIVATE bcse_reach)
  target_compile_definitions(bcse PRIVATE BCSE_HAVE_REACH)
endif()
target_compile_definitions(bcse PRIVATE BCSE_VERSION="${PROJECT_VERSION}")
set_target_properties(bcse PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS bcse RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# share/bcse/pipelines and share/bcse/bench_plots.py, found through bcse::data_file.
bcse_data(${PROJECT_SOURCE_DIR}/pipelines)
bcse_data(${CMAKE_CURRENT_SOURCE_DIR}/bcse/bench/bench_plots.py)
