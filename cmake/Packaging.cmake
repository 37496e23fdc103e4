# SPDX-License-Identifier: GPL-3.0-or-later
# `cpack` (run in the build directory) makes the Debian packages:
#   strategist-coach      coach, coach-render, coach-ssl, coach-sim, the Strategist, the
#                         planbases, desktop entry, icon, MIME types, metainfo,
#                         man pages
#   strategist-coach-dev  the engine for a team's own software (docs/embedding.md)
# Dependencies come from dpkg-shlibdeps (dpkg-dev), run on the binaries.
# scripts/test-packages.sh makes them and runs lintian on them (CI).
#
# Who makes the packages says so: -DSC_PACKAGE_MAINTAINER="Name <address>"
# and -DSC_PACKAGE_HOMEPAGE=https://... (no Homepage field without one). The
# project names no address of its own: by default the maintainer is the
# author of the checkout's last commit, the one who made the tree packaged.
if(NOT SC_PACKAGE_MAINTAINER)
    find_package(Git QUIET)
    if(GIT_FOUND)
        execute_process(COMMAND ${GIT_EXECUTABLE} log -1 "--format=%an <%ae>"
            WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
            OUTPUT_VARIABLE sc_author OUTPUT_STRIP_TRAILING_WHITESPACE
            RESULT_VARIABLE sc_git_rc ERROR_QUIET)
    endif()
    if(NOT GIT_FOUND OR NOT sc_git_rc EQUAL 0 OR NOT sc_author MATCHES "^[^<]+ <[^@>]+@[^>]+>$")
        message(FATAL_ERROR "cmake/Packaging.cmake: no git author to name as the packages' "
                            "maintainer; set -DSC_PACKAGE_MAINTAINER=\"Name <address>\"")
    endif()
    set(SC_PACKAGE_MAINTAINER "${sc_author}" CACHE STRING "The Maintainer of the Debian packages")
endif()
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME strategist-coach)
set(CPACK_PACKAGE_VENDOR "Strategist & Coach")
set(CPACK_PACKAGE_CONTACT "${SC_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# No summary for all: CPack would put the same one before both packages'
# descriptions (and leaves it out only when it is empty); each component's
# first line is its own.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/COPYING)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL Runtime Development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
if(SC_PACKAGE_HOMEPAGE)
    set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${SC_PACKAGE_HOMEPAGE})
endif()

# Each package's /usr/share/doc/PACKAGE: the machine-readable copyright
# (debian/copyright, DEP-5) and the changelog, signed by the maintainer and
# compressed as Debian wants (gzip -9n: no timestamp, reproducible).
find_program(SC_GZIP gzip REQUIRED)
configure_file(${PROJECT_SOURCE_DIR}/debian/changelog.in ${PROJECT_BINARY_DIR}/debian/changelog
    @ONLY)
set(sc_changelog_gz ${PROJECT_BINARY_DIR}/debian/changelog.gz)
add_custom_command(OUTPUT ${sc_changelog_gz}
    COMMAND ${SC_GZIP} -9nkf ${PROJECT_BINARY_DIR}/debian/changelog
    DEPENDS ${PROJECT_BINARY_DIR}/debian/changelog
    COMMENT "Compressing debian/changelog"
    VERBATIM)
add_custom_target(sc-changelog ALL DEPENDS ${sc_changelog_gz})
foreach(component_package Runtime|strategist-coach Development|strategist-coach-dev)
    string(REPLACE "|" ";" cp ${component_package})
    list(GET cp 0 component)
    list(GET cp 1 package)
    install(FILES ${PROJECT_SOURCE_DIR}/debian/copyright ${sc_changelog_gz}
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${package} COMPONENT ${component})
endforeach()

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME strategist-coach)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
# A double-click on a planbase opens the Strategist once the desktop and MIME
# databases know the desktop entry and the types: these two keep them.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "desktop-file-utils, shared-mime-info")
# Desktop databases (MIME types, icons) are refreshed by Debian's triggers.
# One string each: a list would reach the control file with its ';'.
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "robot-soccer tactics board and plan-selecting Coach
Draw offensive plans for RoboCup Small Size League teams on a tactics
board (strategist); the Coach (coach) finds the plans applicable in a game
situation, assesses them from what it learnt and picks one, from the
command line, on recorded games and live on the league's network.")

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME strategist-coach-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "qt6-base-dev (>= 6.4), libeigen3-dev (>= 3.3)")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "Coach engine of Strategist & Coach for a team's own software
The engine that finds, assesses, picks and learns robot-soccer plans, for
a RoboCup team's agent: a static C++20 library, its headers and a CMake
package, find_package(StrategistCoach 0.1) and StrategistCoach::engine.")

include(CPack)
