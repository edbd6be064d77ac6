# reasoner.openai: an OpenAI-compatible MLLM endpoint. OpenCV (resize, JPEG) and
# cpp-httplib (through pkg-config's flags: its compiled part must match the
# header's options, or it crashes at exit) stay inside this plugin.
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
pkg_check_modules(HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
pkg_check_modules(LIBCRYPTO QUIET IMPORTED_TARGET libcrypto)
find_package(nlohmann_json 3 QUIET)
if(NOT OpenCV_FOUND OR NOT HTTPLIB_FOUND OR NOT LIBCRYPTO_FOUND OR NOT nlohmann_json_FOUND)
  message(STATUS "plugins/reasoner/openai: skipped (needs libopencv-dev, libcpp-httplib-dev, libssl-dev, nlohmann-json3-dev)")
  return()
endif()
bcse_add_plugin(bcse_reasoner_openai
  SOURCES openai_reasoner.cpp answers.cpp client.cpp images.cpp plugin.cpp
  LIBRARIES opencv_core opencv_imgproc opencv_imgcodecs PkgConfig::HTTPLIB PkgConfig::LIBCRYPTO
            nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# The prompts live beside the module, in the build tree and when installed.
set(prompts_out ${BCSE_PLUGIN_OUTPUT_DIR})
if(NOT prompts_out)
  set(prompts_out ${CMAKE_CURRENT_BINARY_DIR})
endif()
file(GLOB prompt_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/prompts/*.txt)
add_custom_command(TARGET bcse_reasoner_openai POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${prompts_out}/bcse_reasoner_openai.prompts
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${prompt_files} ${prompts_out}/bcse_reasoner_openai.prompts/)
install(FILES ${prompt_files} DESTINATION ${CMAKE_INSTALL_LIBDIR}/bcse/plugins/bcse_reasoner_openai.prompts)
if(BCSE_BUILD_TESTS)
  bcse_add_plugin_test(reasoner_openai_test PLUGIN bcse_reasoner_openai SOURCES openai_reasoner_test.cpp)
  target_compile_definitions(reasoner_openai_test PRIVATE
    BCSE_OPENAI_PROMPTS="${CMAKE_CURRENT_SOURCE_DIR}/prompts"
    BCSE_OPENAI_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
    BCSE_PLUGIN_DIR="${BCSE_PLUGIN_OUTPUT_DIR}" BCSE_SCENES="${PROJECT_SOURCE_DIR}/scenes"
    BCSE_PIPELINES="${PROJECT_SOURCE_DIR}/pipelines" BCSE_BIN="${CMAKE_BINARY_DIR}/bin/bcse")
  foreach(dep bcse_robot_sim bcse_std bcse_metric bcse_reasoner_openai bcse_robot_video bcse_video bcse)
    if(TARGET ${dep})
      add_dependencies(reasoner_openai_test ${dep})
    endif()
  endforeach()
endif()
if(BCSE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(reasoner_openai_bench request_bench.cpp)
  target_link_libraries(reasoner_openai_bench PRIVATE bcse_reasoner_openai_objects benchmark::benchmark)
  target_compile_definitions(reasoner_openai_bench PRIVATE BCSE_OPENAI_PROMPTS="${CMAKE_CURRENT_SOURCE_DIR}/prompts")
endif()
