# SPDX-License-Identifier: GPL-3.0-or-later
# tst_embed_package: install the engine's CMake package into a temporary
# prefix, build examples/embed against that prefix alone (never the build
# tree), run its agent loop on a bundled planbase and check what it says.
# The example sets no C++ standard: the package's target must bring C++20.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DCXX=... [-DLAUNCHER=...]
#         -DGENERATOR=... -DLIBDIR=lib/... -P embed_test.cmake
cmake_policy(VERSION 3.25)
function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
    endif()
    set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component Development)
foreach(f ${LIBDIR}/cmake/StrategistCoach/StrategistCoachConfig.cmake
          ${LIBDIR}/cmake/StrategistCoach/StrategistCoachConfigVersion.cmake
          include/strategist-coach/engine/selection/teamcoach.h)
    if(NOT EXISTS ${prefix}/${f})
        file(GLOB_RECURSE installed RELATIVE ${prefix} ${prefix}/*)
        message(FATAL_ERROR "not installed: ${f}\ninstalled: ${installed}")
    endif()
endforeach()

set(launcher)
if(LAUNCHER)
    set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
# A copy of the example, away from the source tree whose engine/ headers
# would otherwise be found next to it.
file(COPY ${SOURCE_DIR}/examples/embed DESTINATION ${WORK_DIR})
# GCC 12 defaults to C++17, where the engine's headers do not compile: an
# example that asked for C++20 itself would hide a package that forgets it.
file(READ ${WORK_DIR}/embed/CMakeLists.txt example)
if(example MATCHES "CMAKE_CXX_STANDARD[ \t]+[0-9]|cxx_std_")
    message(FATAL_ERROR "examples/embed sets a C++ standard; it must come from the package")
endif()
run(${CMAKE_COMMAND} -S ${WORK_DIR}/embed -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} ${launcher}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS ${WORK_DIR}/build/CMakeCache.txt found REGEX "^StrategistCoach_DIR:")
if(NOT found STREQUAL "StrategistCoach_DIR:PATH=${prefix}/${LIBDIR}/cmake/StrategistCoach")
    message(FATAL_ERROR "the example found the package elsewhere: ${found}")
endif()
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)

set(memory ${WORK_DIR}/agent.memory.xml)
run(${WORK_DIR}/build/agent ${SOURCE_DIR}/planbases/ssl-offense.planbase.xml
    ${SOURCE_DIR}/planbases/situations/left-wing-attack.situation.xml ${memory} 6)
message(STATUS "agent:\n${out}")
string(REGEX MATCHALL "round [1-6]: [a-z-]+ \\(p=0\\.[0-9]+\\) (success|failed)" rounds "${out}")
list(LENGTH rounds n)
if(NOT n EQUAL 6 OR NOT out MATCHES "memory saved: ")
    message(FATAL_ERROR "expected six decided rounds and a saved memory:\n${out}")
endif()
# Six outcomes: four successes and two failures of the chosen plans.
file(READ ${memory} xml)
string(REGEX MATCHALL "<record key=\"[a-z-]+\" success=\"[0-9]+\" failure=\"[0-9]+\"" records "${xml}")
set(plan_success 0)
set(plan_failure 0)
foreach(r ${records})
    if(r MATCHES "key=\"(pass|dribble|goalshot)\"")
        continue()
    endif()
    string(REGEX REPLACE ".*success=\"([0-9]+)\" failure=\"([0-9]+)\"" "\\1;\\2" sf "${r}")
    list(GET sf 0 s)
    list(GET sf 1 f)
    math(EXPR plan_success "${plan_success} + ${s}")
    math(EXPR plan_failure "${plan_failure} + ${f}")
endforeach()
if(NOT plan_success EQUAL 4 OR NOT plan_failure EQUAL 2)
    message(FATAL_ERROR "the memory holds ${plan_success} plan successes and ${plan_failure} "
                        "failures, not 4 and 2:\n${xml}")
endif()
# Run again: the outcomes add up in the same file.
run(${WORK_DIR}/build/agent ${SOURCE_DIR}/planbases/ssl-offense.planbase.xml
    ${SOURCE_DIR}/planbases/situations/left-wing-attack.situation.xml ${memory} 3)
file(READ ${memory} xml2)
if(xml2 STREQUAL xml)
    message(FATAL_ERROR "a second run left the memory unchanged")
endif()
