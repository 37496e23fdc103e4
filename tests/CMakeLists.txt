# SPDX-License-Identifier: GPL-3.0-or-later
# One Qt Test executable per area; every test runs under the offscreen platform.
function(sc_add_test name)
    cmake_parse_arguments(ARG "GUI" "" "SOURCES;LIBS" ${ARGN})
    qt_add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE Qt6::Test sc::warnings ${ARG_LIBS})
    target_compile_definitions(${name} PRIVATE
        SC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
    set_target_properties(${name} PROPERTIES MACOSX_BUNDLE OFF)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endfunction()

sc_add_test(tst_regions SOURCES tst_regions.cpp LIBS sc::engine)
if(SC_BUILD_GUI AND TARGET sc::editor)
    sc_add_test(tst_editor_browser SOURCES tst_editor_browser.cpp LIBS sc::editor)
endif()
sc_add_test(tst_consistency SOURCES tst_consistency.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_coach SOURCES tst_coach.cpp testplans.h LIBS sc::engine)
