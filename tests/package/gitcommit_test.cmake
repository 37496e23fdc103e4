# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DSOURCE_DIR=... -DWORK_DIR=... -P gitcommit_test.cmake
# sc_git_commit() on the project (a checkout, when it has .git) and on a
# copy of cmake/ in a plain directory, which stands for a release tarball.
cmake_policy(VERSION 3.25)
include(${SOURCE_DIR}/cmake/GitCommit.cmake)

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/tarball)
file(COPY ${SOURCE_DIR}/cmake DESTINATION ${WORK_DIR}/tarball)
sc_git_commit(commit ${WORK_DIR}/tarball)
if(NOT commit STREQUAL "unknown")
    message(FATAL_ERROR "a tree without .git gave commit '${commit}', not 'unknown'")
endif()
# A tarball unpacked inside someone else's repository is still no checkout.
find_package(Git QUIET)
if(GIT_EXECUTABLE)
    execute_process(COMMAND ${GIT_EXECUTABLE} init -q ${WORK_DIR} RESULT_VARIABLE rc)
    if(rc EQUAL 0)
        sc_git_commit(commit ${WORK_DIR}/tarball)
        if(NOT commit STREQUAL "unknown")
            message(FATAL_ERROR "a tarball inside a repository gave commit '${commit}'")
        endif()
    endif()
endif()

if(EXISTS ${SOURCE_DIR}/.git AND GIT_EXECUTABLE)
    sc_git_commit(commit ${SOURCE_DIR})
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=7 HEAD
        WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT commit MATCHES "${head}")
        message(FATAL_ERROR "the checkout gave commit '${commit}', which does not name ${head}")
    endif()
    message(STATUS "checkout: ${commit}")
endif()
message(STATUS "tarball: unknown")
