cmake_minimum_required(VERSION 3.25)
project(BeyondCSe VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# Everything lands in build/bin and build/lib so the CLI finds plugins beside it.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(BCSE_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/bcse/plugins)

option(BCSE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(BCSE_BUILD_TESTS "Build the tests" ON)
option(BCSE_BUILD_BENCHMARKS "Build the benchmarks" ON)
# Off: executables whose every test is labelled `slow` are not built (the sanitizer build
# runs `ctest -LE slow`, so building them there is work no test uses).
option(BCSE_SLOW_TESTS "Build the test executables that hold only slow tests" ON)
option(BCSE_FUZZ "Build the libFuzzer targets (clang only)" OFF)
# Parts to build; a developer working on one part can build only that one.
set(BCSE_COMPONENTS "framework;world;robot;plugins;tools" CACHE STRING "Parts to build")

add_compile_options(-Wall -Wextra)
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # A unity batch #includes the .cpp files, so GCC takes each for a header and warns when one
  # of its classes uses a type from the file's anonymous namespace (renderer.cpp's Impl, test fixtures).
  add_compile_options(-Wno-subobject-linkage)
endif()
if(BCSE_SANITIZE OR BCSE_FUZZ)
  # Fuzz builds sanitize everything they link, so a bug found is a report, not luck.
  # -O1 -g1 (after the build type's -O2 -g, so they win): sanitized code compiles
  # in about half the time of -O2 -g, and line tables still give located stack traces.
  # GCC 12 at -O1 with the sanitizers reports -Wmaybe-uninitialized inside
  # libstdc++'s own <regex> (std::function in _State): a false positive there.
  # UBSan's null and alignment checks (one on every member access) double the
  # compile time on their own; AddressSanitizer still reports a null dereference,
  # and Eigen asserts its own alignment. Every other UBSan check stays on.
  add_compile_options(-O1 -g1 -fsanitize=address,undefined -fno-sanitize=null,alignment -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BcseDeps)

if(BCSE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# The SDK: header-only part of the public interface.
add_library(bcse_sdk INTERFACE)
add_library(BeyondCSe::sdk ALIAS bcse_sdk)
target_include_directories(bcse_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bcse_sdk INTERFACE Eigen3::Eigen)

foreach(part framework world robot plugins tools)
  if(part IN_LIST BCSE_COMPONENTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(BCSE_BUILD_TESTS AND "framework" IN_LIST BCSE_COMPONENTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
if(BCSE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
