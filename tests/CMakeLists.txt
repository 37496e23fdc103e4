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
sc_add_test(tst_consistency SOURCES tst_consistency.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_coach SOURCES tst_coach.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_explain SOURCES tst_explain.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_coachmap SOURCES tst_coachmap.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_executor SOURCES tst_executor.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_simulator SOURCES tst_simulator.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_adaptive SOURCES tst_adaptive.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_plantimeline SOURCES tst_plantimeline.cpp tst_render_fixtures.h LIBS sc::engine)

# Synthetic planbases for benchmarks (scripts/bench.sh) and tests.
qt_add_executable(sc-planbasegen bench/planbasegen.cpp)
set_target_properties(sc-planbasegen PROPERTIES MACOSX_BUNDLE OFF)
target_link_libraries(sc-planbasegen PRIVATE sc::engine sc::warnings)
# The learning curves of docs/adaptation.md (scripts/adaptation.sh).
qt_add_executable(sc-adaptationplot bench/adaptationplot.cpp)
set_target_properties(sc-adaptationplot PROPERTIES MACOSX_BUNDLE OFF)
target_link_libraries(sc-adaptationplot PRIVATE sc::engine Qt6::Gui sc::warnings)

sc_add_test(tst_cli SOURCES tst_cli.cpp)
target_compile_definitions(tst_cli PRIVATE COACH_BINARY="$<TARGET_FILE:coach>"
    PLANBASEGEN_BINARY="$<TARGET_FILE:sc-planbasegen>")
add_dependencies(tst_cli coach sc-planbasegen)
sc_add_test(tst_adaptive_cli SOURCES tst_adaptive_cli.cpp processrun.h)
target_compile_definitions(tst_adaptive_cli PRIVATE COACH_BINARY="$<TARGET_FILE:coach>")
add_dependencies(tst_adaptive_cli coach)

# The engine's documents: readers, writers, validator, hostile input.
sc_add_test(tst_planbaseio SOURCES tst_planbaseio.cpp LIBS sc::engine)
sc_add_test(tst_validation SOURCES tst_validation.cpp LIBS sc::engine)
sc_add_test(tst_hostile SOURCES tst_hostile.cpp LIBS sc::engine)
# The Strategist, driven through its real widgets.
if(SC_BUILD_GUI AND TARGET sc::editor)
    sc_add_test(tst_editor_browser SOURCES tst_editor_browser.cpp LIBS sc::editor)
    sc_add_test(tst_editor_draw SOURCES tst_editor_draw.cpp editordriver.h LIBS sc::editor)
    # The same drawing on a HiDPI screen: tools work in logical pixels.
    add_test(NAME tst_editor_draw_hidpi COMMAND tst_editor_draw)
    set_tests_properties(tst_editor_draw_hidpi PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_SCALE_FACTOR=2" TIMEOUT 300)
    sc_add_test(tst_editor_panels SOURCES tst_editor_panels.cpp editordriver.h LIBS sc::editor)
    sc_add_test(tst_editor_usability SOURCES tst_editor_usability.cpp editordriver.h
                LIBS sc::editor)
    sc_add_test(tst_editor_snapshot SOURCES tst_editor_snapshot.cpp editordriver.h LIBS sc::editor)
    sc_add_test(tst_editor_recovery SOURCES tst_editor_recovery.cpp editordriver.h LIBS sc::editor)
    sc_add_test(tst_editor_situation SOURCES tst_editor_situation.cpp situationfixture.h
        editordriver.h LIBS sc::editor)
    sc_add_test(tst_editor_situationfiles SOURCES tst_editor_situationfiles.cpp
        situationfixture.h editordriver.h LIBS sc::editor)
    # The Simulation panel: the Coach on a situation, through the real window.
    sc_add_test(tst_simulation_panel SOURCES tst_simulation_panel.cpp editordriver.h
        LIBS sc::editor)
    target_compile_definitions(tst_simulation_panel PRIVATE COACH_BINARY="$<TARGET_FILE:coach>")
    add_dependencies(tst_simulation_panel coach)
    # The panel's figures for docs/performance.md; run by hand, never by ctest.
    qt_add_executable(bench_panel bench/bench_panel.cpp)
    set_target_properties(bench_panel PROPERTIES MACOSX_BUNDLE OFF)
    target_link_libraries(bench_panel PRIVATE sc::editor sc::warnings)
endif()
# The field renderer through OSMesa: parts, promises and snapshot goldens.
sc_add_test(tst_render SOURCES tst_render.cpp tst_render_fixtures.h LIBS sc::render)
sc_add_test(tst_render_snapshot SOURCES tst_render_snapshot.cpp tst_render_fixtures.h
    LIBS sc::render)
# Regenerates tests/snapshots/*.png from the current renderer; see tests/snapshots/README.md.
add_custom_target(update-render-snapshots
    COMMAND ${CMAKE_COMMAND} -E env SC_UPDATE_SNAPSHOTS=1 QT_QPA_PLATFORM=offscreen
            $<TARGET_FILE:tst_render_snapshot>
    DEPENDS tst_render_snapshot
    COMMENT "Regenerating the render snapshot goldens in tests/snapshots"
    VERBATIM)
# coach render end to end, with no display.
sc_add_test(tst_render_cli SOURCES tst_render_cli.cpp LIBS Qt6::Gui)
target_compile_definitions(tst_render_cli PRIVATE COACH_BINARY="$<TARGET_FILE:coach>")
add_dependencies(tst_render_cli coach)
# coach map end to end: JSON against coach assess, errors, the picture.
sc_add_test(tst_map_cli SOURCES tst_map_cli.cpp LIBS sc::render)
target_compile_definitions(tst_map_cli PRIVATE COACH_BINARY="$<TARGET_FILE:coach>")
add_dependencies(tst_map_cli coach)
# The field canvas through its real widget: OSMesa under the offscreen
# platform, and QOpenGLWidget on an X server where xvfb-run is found.
if(SC_BUILD_GUI)
    sc_add_test(tst_render_canvas SOURCES tst_render_canvas.cpp tst_render_fixtures.h
        LIBS sc::canvas)
    find_program(SC_XVFB_RUN xvfb-run)
    if(SC_XVFB_RUN)
        add_test(NAME tst_render_canvas_xcb
            COMMAND ${SC_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:tst_render_canvas>)
        set_tests_properties(tst_render_canvas_xcb PROPERTIES
            ENVIRONMENT "QT_QPA_PLATFORM=xcb;SC_CANVAS_EXPECT_GL=1" TIMEOUT 300)
    endif()
endif()
# Fault injection: a full disk and a read-only directory through an
# LD_PRELOAD shim (no privileges needed), concurrent learners, held and
# stale locks, all on the real binaries.
enable_language(C)
add_library(sc_failwrite MODULE faultinject/failwrite.c)
target_link_libraries(sc_failwrite PRIVATE ${CMAKE_DL_LIBS})
sc_add_test(tst_faults SOURCES tst_faults.cpp)
target_compile_definitions(tst_faults PRIVATE
    COACH_BINARY="$<TARGET_FILE:coach>"
    PLANBASEGEN_BINARY="$<TARGET_FILE:sc-planbasegen>"
    FAILWRITE_LIBRARY="$<TARGET_FILE:sc_failwrite>")
add_dependencies(tst_faults coach sc-planbasegen sc_failwrite)
set_tests_properties(tst_faults PROPERTIES TIMEOUT 900)
