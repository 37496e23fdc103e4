# SPDX-License-Identifier: GPL-3.0-or-later
# tst_strategist_text: `strategist --help` and `--version` answer with no
# display and no QT_QPA_PLATFORM (a QApplication would abort there), exit 0
# and print what strategist(1) promises.
#   cmake -DSTRATEGIST=... -P strategist_text_test.cmake
cmake_policy(VERSION 3.25)
foreach(arg --help --version -h -v)
    execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=QT_QPA_PLATFORM --unset=DISPLAY
                            --unset=WAYLAND_DISPLAY ${STRATEGIST} ${arg}
        RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc STREQUAL "0")
        message(FATAL_ERROR "strategist ${arg} exited with '${rc}':\n${out}\n${err}")
    endif()
    if(arg MATCHES "h")
        set(want "^Usage: [^\n]*strategist \\[options\\] \\[file\\.\\.\\.\\]\n.*--team <blue\\|yellow>")
    else()
        set(want "^strategist [0-9]+\\.[0-9]+\\.[0-9]+")
    endif()
    if(NOT out MATCHES "${want}")
        message(FATAL_ERROR "strategist ${arg} printed:\n${out}\n${err}")
    endif()
endforeach()
