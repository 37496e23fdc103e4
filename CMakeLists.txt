# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(StrategistCoach
    VERSION 0.1.0
    DESCRIPTION "Draw robot-soccer plays on a tactics board; let the Coach pick and learn them"
    LANGUAGES CXX)

# Debian's multiarch library directory (lib/x86_64-linux-gnu): GNUInstallDirs
# picks it for the prefix /usr only, but the packages are made by cpack from
# a tree configured for /usr/local (cmake/Packaging.cmake), so take the same
# rule for every prefix, as debhelper does. -DCMAKE_INSTALL_LIBDIR=lib
# restores the plain one. Before any find_package: Qt's packages include
# GNUInstallDirs themselves.
if(CMAKE_LIBRARY_ARCHITECTURE AND EXISTS /etc/debian_version)
    set(CMAKE_INSTALL_LIBDIR lib/${CMAKE_LIBRARY_ARCHITECTURE}
        CACHE PATH "Object code libraries (LIBDIR)")
endif()

# The project's home page for the packages and the AppStream metainfo;
# none is named unless a team building them has one.
set(SC_PACKAGE_HOMEPAGE "" CACHE STRING "Homepage of the packages (https://...)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# What to build besides the engine and `coach` (Qt Core and Eigen only). All
# four off builds the engine alone, for a team's software
# (docs/embedding.md): no Qt Gui, Widgets, OpenGL, OSMesa, protobuf, ODE or Qt Test.
option(SC_BUILD_GUI "Build what draws: the Strategist, the field renderer, coach-render" ON)
option(SC_BUILD_SSL "Build the SSL connection: coach-ssl (replay, live), needs protobuf" ON)
# Plans played in physics (`coach play`, coach-sim): needs ODE (libode-dev).
option(SC_BUILD_SIM "Build the physics simulator: coach-sim (play, simulate --physics), needs ODE" ON)
option(SC_BUILD_TESTS "Build the tests (with CTest's BUILD_TESTING)" ON)
# libFuzzer targets for the readers (tests/fuzz, scripts/fuzz.sh): clang, with
# address and undefined-behaviour sanitizers on everything built.
option(SC_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(SC_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "SC_BUILD_FUZZERS needs clang (CXX=clang++-14)")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                        -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
    add_link_options(-fsanitize=address,undefined)
endif()
# Sanitizers on everything built (scripts/test-sanitizers.sh), e.g.
# -DSC_SANITIZE=address,undefined. SC_SANITIZE_RECOVER lists the checks that
# report and go on (so that a suppressions file can silence known ones);
# every other check aborts at its first finding.
set(SC_SANITIZE "" CACHE STRING "Build with -fsanitize=<list> (e.g. address,undefined)")
set(SC_SANITIZE_RECOVER "" CACHE STRING "Checks of SC_SANITIZE that report and continue")
if(SC_SANITIZE)
    add_compile_options(-fsanitize=${SC_SANITIZE} -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
    if(SC_SANITIZE_RECOVER)
        add_compile_options(-fsanitize-recover=${SC_SANITIZE_RECOVER})
    endif()
    add_link_options(-fsanitize=${SC_SANITIZE})
endif()
include(CTest)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
if(SC_BUILD_GUI)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGLWidgets OpenGL Charts Svg)
endif()
if(NOT SC_BUILD_TESTS)
    set(BUILD_TESTING OFF)
endif()
if(BUILD_TESTING)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
qt_standard_project_setup()

# Precompiled headers: nearly all of a file's compile time here is parsing
# Qt's, Eigen's and the standard headers, the same in every file of a
# library. sc_precompile(TARGET <header>...) precompiles them once per
# library (system headers only: editing a project header rebuilds no more
# than it did). Off for include-what-you-use checks of our own files.
option(SC_PRECOMPILE_HEADERS "Precompile the system headers each library parses" ON)
set(SC_PCH_STD <algorithm> <array> <cmath> <cstdint> <functional> <memory> <optional>
    <utility> <variant> <vector> <QByteArray> <QHash> <QList> <QMap> <QString> <QStringList>)
set(SC_PCH_CORE ${SC_PCH_STD} <Eigen/Core>)
function(sc_precompile target)
    if(SC_PRECOMPILE_HEADERS)
        target_precompile_headers(${target} PRIVATE ${SC_PCH_CORE} ${ARGN})
    endif()
endfunction()

# Warnings per target, never through CMAKE_CXX_FLAGS.
add_library(sc_warnings INTERFACE)
target_compile_options(sc_warnings INTERFACE -Wall -Wextra -Wpedantic)
add_library(sc::warnings ALIAS sc_warnings)

include(GNUInstallDirs)
# Everything but the engine's CMake package (component Development) is
# what a user installs (cmake/Packaging.cmake).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME Runtime)

add_subdirectory(engine)
if(SC_BUILD_SSL)
    add_subdirectory(ssl)
endif()
if(SC_BUILD_SIM)
    add_subdirectory(sim)
endif()
if(SC_BUILD_GUI)
    add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(resources)
if(BUILD_TESTING)
    add_subdirectory(tests)
endif()
if(SC_BUILD_FUZZERS)
    add_subdirectory(tests/fuzz)
endif()

install(DIRECTORY planbases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/strategist-coach/planbases)
# The licence is in debian/copyright (cmake/Packaging.cmake), as Debian wants.
install(FILES README.md docs/formats.md docs/embedding.md docs/cli.md
    DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/strategist-coach)

include(cmake/Packaging.cmake)
