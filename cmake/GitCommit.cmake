# SPDX-License-Identifier: GPL-3.0-or-later
# sc_git_commit(VAR SOURCE_DIR): `git describe --always --dirty` of the git
# checkout at SOURCE_DIR, or "unknown" where SOURCE_DIR is no checkout of
# its own (a release tarball, even one unpacked inside another repository)
# or git is missing. Runs at configure time; a packager may set
# SC_GIT_COMMIT instead.
function(sc_git_commit var source_dir)
    set(commit unknown)
    find_package(Git QUIET)
    # .git is a directory in a clone and a file in a worktree.
    if(GIT_EXECUTABLE AND EXISTS "${source_dir}/.git")
        execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty
            WORKING_DIRECTORY "${source_dir}"
            OUTPUT_VARIABLE out RESULT_VARIABLE rc
            OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
        if(rc EQUAL 0 AND NOT out STREQUAL "")
            set(commit "${out}")
        endif()
    endif()
    set(${var} "${commit}" PARENT_SCOPE)
endfunction()

# cmake -DSOURCE_DIR=... -P GitCommit.cmake prints the commit (tests).
if(CMAKE_SCRIPT_MODE_FILE STREQUAL CMAKE_CURRENT_LIST_FILE)
    sc_git_commit(commit "${SOURCE_DIR}")
    message("${commit}")
endif()
