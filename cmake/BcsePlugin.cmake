# bcse_add_plugin(<name> SOURCES <src>... [LIBRARIES <lib>...])
#
# Builds a BeyondCSe plugin: an OBJECT library <name>_objects (hidden
# visibility; link it into unit tests to test the stages statically) and the
# MODULE <name>.so that the core loads at run time. Exactly one source file must
# use BCSE_PLUGIN(...). In the BeyondCSe tree the module goes to
# build/lib/bcse/plugins; elsewhere to the current binary folder (or
# BCSE_PLUGIN_OUTPUT_DIR when set).
function(bcse_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "bcse_add_plugin(${name}): no SOURCES")
  endif()
  if(TARGET bcse_core)
    set(core bcse_core)
  else()
    set(core BeyondCSe::core)
  endif()
  add_library(${name}_objects OBJECT ${ARG_SOURCES})
  set_target_properties(${name}_objects PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${name}_objects PUBLIC cxx_std_20)
  target_link_libraries(${name}_objects PUBLIC ${core} ${ARG_LIBRARIES})

  add_library(${name} MODULE)
  target_link_libraries(${name} PRIVATE ${name}_objects)
  if(BCSE_PLUGIN_OUTPUT_DIR)
    set(out ${BCSE_PLUGIN_OUTPUT_DIR})
  else()
    set(out ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${out}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(TARGET bcse_core)
    # Installed plugins find the project's libraries two folders up (lib/bcse/plugins -> lib).
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/bcse/plugins)
  endif()
  # A plugin that misses a symbol must fail to link, not fail at dlopen.
  if(NOT BCSE_SANITIZE)
    target_link_options(${name} PRIVATE -Wl,--no-undefined)
  endif()
endfunction()

# bcse_discover_tests(<test> [FILTER <negative gtest filter>] LABELS <label>... [PROPERTIES <name> <value>...])
# gtest_discover_tests with the tests that read ../shared (their names contain
# "Shared") split off under the extra ctest label `shared`, so that
# `ctest -L shared` / `-LE shared` select them. FILTER, when given, holds only
# exclusions ("-A.*:B.*"), as gtest_discover_tests' TEST_FILTER.
function(bcse_discover_tests test)
  cmake_parse_arguments(ARG "" "FILTER" "LABELS;PROPERTIES" ${ARGN})
  if(ARG_FILTER AND NOT ARG_FILTER MATCHES "^-")
    message(FATAL_ERROR "bcse_discover_tests(${test}): FILTER takes exclusions only (-A.*:B.*)")
  endif()
  set(exclude "*Shared*")
  if(ARG_FILTER)
    string(SUBSTRING "${ARG_FILTER}" 1 -1 rest)
    set(exclude "${rest}:*Shared*")
  endif()
  gtest_discover_tests(${test} TEST_FILTER "-${exclude}"
    PROPERTIES LABELS "${ARG_LABELS}" ${ARG_PROPERTIES} DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(${test} TEST_FILTER "*Shared*${ARG_FILTER}" TEST_LIST ${test}_shared_tests
    PROPERTIES LABELS "${ARG_LABELS}" ${ARG_PROPERTIES} DISCOVERY_TIMEOUT 60)
  # gtest_discover_tests (POST_BUILD) passes each property as one word, so a second
  # label is lost: ctest reads this after the discovered list and sets both.
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${test}_shared_labels.cmake)
  file(WRITE ${script} "if(${test}_shared_tests)\n  set_tests_properties(\${${test}_shared_tests} "
                       "PROPERTIES LABELS \"${ARG_LABELS};shared\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

# bcse_add_plugin_test(<test> PLUGIN <name> SOURCES <src>... [LABELS <label>...])
# A GoogleTest executable that links the plugin's stages statically.
function(bcse_add_plugin_test test)
  cmake_parse_arguments(ARG "" "PLUGIN" "SOURCES;LABELS;LIBRARIES" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${test} ${ARG_SOURCES})
  target_link_libraries(${test} PRIVATE ${ARG_PLUGIN}_objects ${ARG_LIBRARIES} GTest::gtest GTest::gtest_main)
  if(TARGET bcse_core AND EXISTS ${PROJECT_SOURCE_DIR}/tests/support)
    # In the BeyondCSe tree: tests/support/shared_data.hpp and friends.
    target_include_directories(${test} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  endif()
  bcse_discover_tests(${test} LABELS ${ARG_LABELS})
endfunction()
