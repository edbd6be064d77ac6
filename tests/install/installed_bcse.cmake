# An installed bcse on its own: `cmake --install --strip` into a fresh prefix,
# then, from a folder outside the source and build trees, the installed binary
# validates its pipelines, finds its default pipeline, the built-in scene and
# the arm model under <prefix>/share/bcse, and runs one episode. Nothing of the
# source tree is moved or hidden: the shipped binaries must simply not name it.
foreach(v BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "${v} not set")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(elsewhere ${WORK_DIR}/elsewhere)
file(MAKE_DIRECTORY ${elsewhere})

# Runs a command from ${elsewhere} with the data and plugin overrides unset; sets out, err, rc.
function(run)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=BCSE_DATA_DIR --unset=BCSE_PLUGIN_PATH ${ARGN}
    WORKING_DIRECTORY ${elsewhere} RESULT_VARIABLE code OUTPUT_VARIABLE o ERROR_VARIABLE e)
  set(out "${o}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
  set(rc "${code}" PARENT_SCOPE)
endfunction()
function(expect_rc want what)
  if(NOT rc EQUAL want)
    message(FATAL_ERROR "${what}: exit ${rc}, expected ${want}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
endfunction()
function(expect_in text needle what)
  string(FIND "${text}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: '${needle}' not found in:\n${text}")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --strip)
expect_rc(0 "cmake --install")
foreach(d scenes/default.yaml models/bcse_arm.urdf pipelines/main.yaml)
  if(NOT EXISTS ${prefix}/share/bcse/${d})
    message(FATAL_ERROR "not installed: share/bcse/${d}")
  endif()
endforeach()

# No source path in any shipped binary (stripped: what is left is what the code uses).
string(REGEX REPLACE "([][+.*?()^$|\\\\])" "\\\\\\1" source_re "${SOURCE_DIR}")
file(GLOB_RECURSE shipped LIST_DIRECTORIES false ${prefix}/bin/* ${prefix}/lib/*.so*)
list(LENGTH shipped n)
if(n LESS 3)
  message(FATAL_ERROR "expected bcse and its libraries under ${prefix}, found: ${shipped}")
endif()
foreach(f ${shipped})
  file(STRINGS ${f} hits REGEX "${source_re}")
  if(hits)
    message(FATAL_ERROR "${f} names the source tree ${SOURCE_DIR}:\n${hits}")
  endif()
endforeach()

set(bcse ${prefix}/bin/bcse)
run(${bcse} validate ${prefix}/share/bcse/pipelines/main.yaml)
expect_rc(0 "installed bcse validate")
# The default pipeline and the driver's built-in scene, both from the prefix.
run(${bcse} run --list-episodes)
expect_rc(0 "installed bcse run --list-episodes")
expect_in("${out}" "\"scene\":\"${prefix}/share/bcse/scenes/default.yaml\"" "the default scene")
run(${bcse} scene check ${prefix}/share/bcse/scenes/default.yaml)
expect_rc(0 "installed bcse scene check")
# One episode on the built-in scene, the arm model from share/bcse/models (tests/install/observe.yaml:
# history and one observation, seconds; the main job's episode is Cli.SameSeedSameResultsBytes).
run(${bcse} run ${SOURCE_DIR}/tests/install/observe.yaml --episodes 1 --json --out ${WORK_DIR}/run)
expect_rc(0 "installed bcse run")
expect_in("${out}" "\"status\": \"success\"" "the installed run's episode")
file(READ ${WORK_DIR}/run/run.json run_json)
expect_in("${run_json}" "\"scene_path\": \"${prefix}/share/bcse/scenes/default.yaml\"" "run.json")
message(STATUS "installed bcse ran from ${elsewhere} with its own share/bcse")
file(REMOVE_RECURSE ${WORK_DIR})
