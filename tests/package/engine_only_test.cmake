# SPDX-License-Identifier: GPL-3.0-or-later
# tst_engine_only: a build of the engine alone (SC_BUILD_GUI, SC_BUILD_SSL,
# SC_BUILD_SIM and SC_BUILD_TESTS off, docs/embedding.md) configures without
# looking for Qt Gui, Widgets, Network, Test, OSMesa, protobuf or ODE, and has the engine and
# coach as its only programs and libraries of ours.
#   cmake -DSOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=... -P engine_only_test.cmake
cmake_policy(VERSION 3.25)
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR} -G ${GENERATOR}
                        -DSC_BUILD_GUI=OFF -DSC_BUILD_SSL=OFF -DSC_BUILD_SIM=OFF
                        -DSC_BUILD_TESTS=OFF
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the engine-only build does not configure:\n${out}\n${err}")
endif()
file(STRINGS ${WORK_DIR}/CMakeCache.txt looked_for
    REGEX "^(Qt6(Gui|Widgets|Network|Test|OpenGL|Charts|Svg)_DIR|Protobuf_[A-Z_]*|ZLIB_[A-Z_]*|OSMesa[A-Za-z_]*|OSMESA_[A-Z_]*|ODE_[A-Z_]*)[:=]")
if(looked_for)
    message(FATAL_ERROR "the engine-only build looked for what it does not need: ${looked_for}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR} --target help
    RESULT_VARIABLE rc OUTPUT_VARIABLE targets ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "no target list:\n${targets}\n${err}")
endif()
foreach(want sc_engine coach)
    if(NOT targets MATCHES "(^|\n)${want}:")
        message(FATAL_ERROR "the engine-only build has no ${want}:\n${targets}")
    endif()
endforeach()
foreach(unwanted coach-render coach-ssl coach-sim strategist sc_ssl sc_sim sc_render sc_editor
        tst_cli)
    if(targets MATCHES "(^|\n)${unwanted}:")
        message(FATAL_ERROR "the engine-only build builds ${unwanted}")
    endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
