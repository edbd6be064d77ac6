find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(bcse_core SHARED
  src/sdk_types.cpp
  src/data_dir.cpp
  src/params.cpp
  src/roles.cpp
  src/belief_model.cpp
  src/diagnostics.cpp
  src/registry.cpp
  src/loader.cpp
  src/expr.cpp
  src/list_values.cpp
  src/pipeline_parse.cpp
  src/pipeline_validate.cpp
  src/program_check.cpp
  src/pipeline_yaml.cpp
  src/scheduler.cpp
  src/run_record.cpp
  src/episode_log.cpp
  src/value_json.cpp
  src/harness.cpp
)
add_library(BeyondCSe::core ALIAS bcse_core)
set_target_properties(bcse_core PROPERTIES OUTPUT_NAME bcse_core EXPORT_NAME core VERSION ${PROJECT_VERSION} SOVERSION 0)
set_target_properties(bcse_sdk PROPERTIES EXPORT_NAME sdk)
target_include_directories(bcse_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bcse_core PUBLIC bcse_sdk ${CMAKE_DL_LIBS}
  PRIVATE yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json)
target_compile_definitions(bcse_core PRIVATE
  BCSE_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/bcse/plugins")
# The shipped data, relative to the library (framework/include/bcse/framework/data_dir.hpp):
# only this relative path is compiled in, never a source or build path.
file(RELATIVE_PATH bcse_data_from_libdir ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/bcse)
target_compile_definitions(bcse_core PRIVATE BCSE_DATA_FROM_LIBDIR="${bcse_data_from_libdir}")

# bcse_data(<file or folder>): ships it as share/bcse/<name>: installed there, and
# linked into build/share/bcse so that the build tree has the installed layout.
function(bcse_data src)
  get_filename_component(name ${src} NAME)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/bcse)
  file(CREATE_LINK ${src} ${CMAKE_BINARY_DIR}/share/bcse/${name} SYMBOLIC)
  if(IS_DIRECTORY ${src})
    install(DIRECTORY ${src} DESTINATION ${CMAKE_INSTALL_DATADIR}/bcse)
  else()
    install(FILES ${src} DESTINATION ${CMAKE_INSTALL_DATADIR}/bcse)
  endif()
endfunction()

install(TARGETS bcse_core bcse_sdk EXPORT BeyondCSeTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/bcse DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/bcse DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT BeyondCSeTargets NAMESPACE BeyondCSe:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/BeyondCSe)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/BeyondCSeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/BeyondCSeConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/BeyondCSe)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/BeyondCSeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/BeyondCSeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/BeyondCSeConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/BcsePlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/BeyondCSe)

