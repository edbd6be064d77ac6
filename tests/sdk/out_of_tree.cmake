# Installs the SDK, builds tools/plugin-template against it out of tree, runs the
# template's own test, then runs a pipeline that loads the plugin.
foreach(v BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "${v} not set")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
endfunction()

run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run("configure template" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tools/plugin-template -B ${WORK_DIR}/build
    -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run("build template" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run("template test" ${CMAKE_CTEST_COMMAND} --test-dir ${WORK_DIR}/build --output-on-failure)
run("run pipeline" ${prefix}/bin/bcse --plugin-path ${WORK_DIR}/build run
    ${SOURCE_DIR}/tools/plugin-template/pipeline.yaml --json --out ${WORK_DIR}/run)
string(FIND "${last_out}" "\"succeeded\": 1" found)
if(found EQUAL -1)
  message(FATAL_ERROR "the template pipeline did not succeed:\n${last_out}")
endif()
string(FIND "${last_out}" "\"count\": 4" found)
if(found EQUAL -1)
  message(FATAL_ERROR "expected the loop to stop at count 4:\n${last_out}")
endif()
message(STATUS "out-of-tree plugin built, tested and run")
