# SPDX-License-Identifier: GPL-3.0-or-later
# Every test gets a home of its own: the Strategist's settings, recovery
# files and recent-file list (QSettings, QStandardPaths, also in QtTest's
# test mode, which lives under $HOME/.qttest) never leak from one test into
# another, so the whole suite runs in parallel (ctest -j).
function(sc_test_home test)
    set(home ${CMAKE_CURRENT_BINARY_DIR}/home/${test})
    file(MAKE_DIRECTORY ${home})
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT
        HOME=${home} XDG_CONFIG_HOME=${home}/.config XDG_DATA_HOME=${home}/.local/share
        XDG_CACHE_HOME=${home}/.cache XDG_STATE_HOME=${home}/.local/state)
endfunction()

# Everything ctest runs, so that a leg that only tests (the sanitizer leg)
# builds no benchmark or application it does not need: `cmake --build B
# --target sc-tests`.
add_custom_target(sc-tests)

# The tests' precompiled headers: one per set of libraries a test links
# (QtTest's headers depend on which Qt modules are linked), compiled once by
# a host target with nothing but the definitions every test has, and reused
# by each test of the set. A test's own definitions (COACH_BINARY, ...) do
# not appear in these headers, which is what reuse requires.
function(sc_test_precompiled test libs)
    if(NOT SC_PRECOMPILE_HEADERS)
        return()
    endif()
    string(MAKE_C_IDENTIFIER "sc_test_pch_${libs}" host)
    if(NOT TARGET ${host})
        file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${host}.cpp
             CONTENT "// SPDX-License-Identifier: GPL-3.0-or-later\n")
        add_library(${host} OBJECT ${CMAKE_CURRENT_BINARY_DIR}/${host}.cpp)
        sc_test_target_setup(${host} "${libs}")
        set(widgets)
        if("${libs}" MATCHES "editor")
            set(widgets <QApplication> <QLabel> <QLineEdit> <QListWidget> <QSpinBox>
                <QTreeWidget> <QUndoStack>)
        endif()
        target_precompile_headers(${host} PRIVATE ${SC_PCH_STD} <QTest> <QDir> <QFile>
            <QJsonArray> <QJsonDocument> <QJsonObject> <QProcess> <QRegularExpression>
            <QSignalSpy> <QTemporaryDir> ${widgets})
    endif()
    target_precompile_headers(${test} REUSE_FROM ${host})
endfunction()

function(sc_test_target_setup target libs)
    target_link_libraries(${target} PRIVATE Qt6::Test sc::warnings ${libs})
    # The tests live in rooms (engine/, cli/, ssl/, render/, editor/); what
    # they share (testplans.h, editordriver.h, ...) stays here.
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${target} PRIVATE
        SC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endfunction()

# One Qt Test executable per area; every test runs under the offscreen platform.
function(sc_add_test name)
    cmake_parse_arguments(ARG "GUI" "" "SOURCES;LIBS" ${ARGN})
    qt_add_executable(${name} ${ARG_SOURCES})
    sc_test_target_setup(${name} "${ARG_LIBS}")
    sc_test_precompiled(${name} "${ARG_LIBS}")
    set_target_properties(${name} PROPERTIES MACOSX_BUNDLE OFF)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
    sc_test_home(${name})
    add_dependencies(sc-tests ${name})
endfunction()

sc_add_test(tst_regions SOURCES engine/tst_regions.cpp LIBS sc::engine)
sc_add_test(tst_consistency SOURCES engine/tst_consistency.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_coach SOURCES engine/tst_coach.cpp testplans.h LIBS sc::engine)
# Properties on random planbases, situations and outcomes against a brute force.
sc_add_test(tst_properties SOURCES engine/tst_properties.cpp testplans.h LIBS sc::engine)
# The engine's const parts from several threads (also the TSan leg).
sc_add_test(tst_threads SOURCES engine/tst_threads.cpp LIBS sc::engine)
# 10 million cycles and 1 million learn updates with flat memory.
sc_add_test(tst_soak SOURCES engine/tst_soak.cpp LIBS sc::engine)
set_tests_properties(tst_soak PROPERTIES LABELS soak)
sc_add_test(tst_explain SOURCES engine/tst_explain.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_teamcoach SOURCES engine/tst_teamcoach.cpp LIBS sc::engine)
sc_add_test(tst_memorysync SOURCES engine/tst_memorysync.cpp LIBS sc::engine)
sc_add_test(tst_coachmap SOURCES engine/tst_coachmap.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_executor SOURCES engine/tst_executor.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_planrun SOURCES engine/tst_planrun.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_simulator SOURCES engine/tst_simulator.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_adaptive SOURCES engine/tst_adaptive.cpp testplans.h LIBS sc::engine)
sc_add_test(tst_plantimeline SOURCES engine/tst_plantimeline.cpp tst_render_fixtures.h LIBS sc::engine)

# Synthetic planbases for benchmarks (scripts/bench.sh) and tests.
qt_add_executable(sc-planbasegen bench/planbasegen.cpp)
set_target_properties(sc-planbasegen PROPERTIES MACOSX_BUNDLE OFF)
target_link_libraries(sc-planbasegen PRIVATE sc::engine sc::warnings)
if(SC_BUILD_GUI)
    # The learning curves of docs/adaptation.md (scripts/adaptation.sh).
    qt_add_executable(sc-adaptationplot bench/adaptationplot.cpp)
    set_target_properties(sc-adaptationplot PROPERTIES MACOSX_BUNDLE OFF)
    target_link_libraries(sc-adaptationplot PRIVATE sc::engine Qt6::Gui sc::warnings)
endif()

# The options the commands on PLANBASE SITUATION share, in-process.
sc_add_test(tst_sessionoptions SOURCES cli/tst_sessionoptions.cpp LIBS sc_coach_cli)
target_include_directories(tst_sessionoptions PRIVATE ${PROJECT_SOURCE_DIR}/app/coach)
sc_add_test(tst_cli SOURCES cli/tst_cli.cpp)
target_compile_definitions(tst_cli PRIVATE COACH_BINARY="$<TARGET_FILE:coach>"
    PLANBASEGEN_BINARY="$<TARGET_FILE:sc-planbasegen>" SC_PROJECT_VERSION="${PROJECT_VERSION}"
    SC_TEST_SSL=$<BOOL:${SC_BUILD_SSL}> SC_TEST_SIM=$<TARGET_EXISTS:coach-sim>)
add_dependencies(tst_cli coach sc-planbasegen)
if(SC_BUILD_GUI AND SC_BUILD_SSL)
    # A lean coach: no OpenGL, OSMesa, LLVM or Qt Gui unless it draws, no
    # protobuf or Qt Network unless it speaks SSL.
    sc_add_test(tst_lean SOURCES cli/tst_lean.cpp)
    target_compile_definitions(tst_lean PRIVATE COACH_BINARY="$<TARGET_FILE:coach>"
        COACH_RENDER_BINARY="$<TARGET_FILE:coach-render>"
        COACH_SSL_BINARY="$<TARGET_FILE:coach-ssl>")
    add_dependencies(tst_lean coach coach-render coach-ssl)
    if(TARGET coach-sim)
        target_compile_definitions(tst_lean PRIVATE COACH_SIM_BINARY="$<TARGET_FILE:coach-sim>")
        add_dependencies(tst_lean coach-sim)
    endif()
endif()
sc_add_test(tst_adaptive_cli SOURCES cli/tst_adaptive_cli.cpp processrun.h)
target_compile_definitions(tst_adaptive_cli PRIVATE COACH_BINARY="$<TARGET_FILE:coach>")
add_dependencies(tst_adaptive_cli coach)

# The engine's documents: readers, writers, validator, hostile input.
sc_add_test(tst_planbaseio SOURCES engine/tst_planbaseio.cpp LIBS sc::engine)
sc_add_test(tst_validation SOURCES engine/tst_validation.cpp LIBS sc::engine)
sc_add_test(tst_planfilter SOURCES engine/tst_planfilter.cpp LIBS sc::engine)
sc_add_test(tst_hostile SOURCES engine/tst_hostile.cpp LIBS sc::engine)
# The Strategist, driven through its real widgets.
if(SC_BUILD_GUI AND TARGET sc::editor)
    sc_add_test(tst_editor_browser SOURCES editor/tst_editor_browser.cpp LIBS sc::editor)
    sc_add_test(tst_editor_draw SOURCES editor/tst_editor_draw.cpp editordriver.h LIBS sc::editor)
    # The same drawing on a HiDPI screen: tools work in logical pixels.
    add_test(NAME tst_editor_draw_hidpi COMMAND tst_editor_draw)
    set_tests_properties(tst_editor_draw_hidpi PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_SCALE_FACTOR=2" TIMEOUT 300)
    sc_test_home(tst_editor_draw_hidpi)
    sc_add_test(tst_editor_setplays SOURCES editor/tst_editor_setplays.cpp editordriver.h situationfixture.h
        LIBS sc::editor)
    sc_add_test(tst_editor_panels SOURCES editor/tst_editor_panels.cpp editordriver.h LIBS sc::editor)
    sc_add_test(tst_editor_usability SOURCES editor/tst_editor_usability.cpp editordriver.h
                LIBS sc::editor)
    sc_add_test(tst_editor_history SOURCES editor/tst_editor_history.cpp editordriver.h LIBS sc::editor)
    # The document's typed change signal, command by command, redo and undo.
    sc_add_test(tst_editor_changes SOURCES editor/tst_editor_changes.cpp LIBS sc::editor)
    sc_add_test(tst_editor_play SOURCES editor/tst_editor_play.cpp editordriver.h LIBS sc::editor)
    sc_add_test(tst_editor_organise SOURCES editor/tst_editor_organise.cpp editordriver.h
                LIBS sc::editor)
    sc_add_test(tst_editor_snapshot SOURCES editor/tst_editor_snapshot.cpp editordriver.h LIBS sc::editor)
    sc_add_test(tst_editor_recovery SOURCES editor/tst_editor_recovery.cpp editordriver.h LIBS sc::editor)
    # The tools describe themselves: actions, keys, tooltips and the palette.
    sc_add_test(tst_editor_tools SOURCES editor/tst_editor_tools.cpp editordriver.h LIBS sc::editor)
    # Mirror as a new plan; board image and playbook exports through their dialogs.
    sc_add_test(tst_editor_export SOURCES editor/tst_editor_export.cpp editordriver.h LIBS sc::editor)
    sc_add_test(tst_editor_situation SOURCES editor/tst_editor_situation.cpp situationfixture.h
        editordriver.h LIBS sc::editor)
    sc_add_test(tst_editor_situationfiles SOURCES editor/tst_editor_situationfiles.cpp
        situationfixture.h editordriver.h LIBS sc::editor)
    # One document base: both kinds save, mark clean and fail alike.
    sc_add_test(tst_editor_documents SOURCES editor/tst_editor_documents.cpp situationfixture.h
        editordriver.h LIBS sc::editor)
    # The About box: version, commit and formats.
    sc_add_test(tst_editor_about SOURCES editor/tst_editor_about.cpp LIBS sc::editor)
    target_compile_definitions(tst_editor_about PRIVATE SC_PROJECT_VERSION="${PROJECT_VERSION}")
    # The Coach panel: the Coach on a situation, through the real window.
    sc_add_test(tst_editor_coachpanel SOURCES editor/tst_editor_coachpanel.cpp editordriver.h
        LIBS sc::editor)
    target_compile_definitions(tst_editor_coachpanel PRIVATE COACH_BINARY="$<TARGET_FILE:coach>")
    add_dependencies(tst_editor_coachpanel coach)
    # The Coach panel's Physics tab: plans played in the simulator, Run N, Live mode.
    if(TARGET sc::sim_record)
        sc_add_test(tst_editor_physics SOURCES editor/tst_editor_physics.cpp situationfixture.h
            editordriver.h LIBS sc::editor)
        set_tests_properties(tst_editor_physics PROPERTIES LABELS widgets)
    endif()
    # Live mode: a synthetic log (sc_loggen, below) opened and scrubbed, a game over UDP.
    sc_add_test(tst_editor_live SOURCES editor/tst_editor_live.cpp editordriver.h
        LIBS "sc::editor;sc_loggen")
    # The panel's figures for docs/performance.md; run by hand, never by ctest.
    qt_add_executable(bench_panel bench/bench_panel.cpp)
    set_target_properties(bench_panel PROPERTIES MACOSX_BUNDLE OFF)
    target_link_libraries(bench_panel PRIVATE sc::editor sc::warnings)
    # Label "widgets": the Strategist through QtWidgets. The sanitizer leg
    # runs them without leak detection (scripts/test-sanitizers.sh says why).
    set_tests_properties(tst_editor_browser tst_editor_draw tst_editor_draw_hidpi
        tst_editor_panels tst_editor_usability tst_editor_history tst_editor_play tst_editor_snapshot
        tst_editor_recovery tst_editor_situation tst_editor_situationfiles tst_editor_documents
        tst_editor_about tst_editor_coachpanel tst_editor_live tst_editor_export tst_editor_organise
        tst_editor_setplays tst_editor_tools tst_editor_changes
        PROPERTIES LABELS widgets)
endif()
if(SC_BUILD_GUI)
    # The field renderer through OSMesa: parts, promises and snapshot goldens.
    sc_add_test(tst_render SOURCES render/tst_render.cpp tst_render_fixtures.h LIBS sc::render)
    sc_add_test(tst_render_snapshot SOURCES render/tst_render_snapshot.cpp tst_render_fixtures.h
        LIBS sc::render)
    # Regenerates tests/snapshots/*.png from the current renderer; see tests/snapshots/README.md.
    add_custom_target(update-render-snapshots
        COMMAND ${CMAKE_COMMAND} -E env SC_UPDATE_SNAPSHOTS=1 QT_QPA_PLATFORM=offscreen
                $<TARGET_FILE:tst_render_snapshot>
        DEPENDS tst_render_snapshot
        COMMENT "Regenerating the render snapshot goldens in tests/snapshots"
        VERBATIM)
    # coach render end to end, with no display.
    sc_add_test(tst_render_cli SOURCES cli/tst_render_cli.cpp LIBS Qt6::Gui)
    target_compile_definitions(tst_render_cli PRIVATE COACH_BINARY="$<TARGET_FILE:coach>")
    add_dependencies(tst_render_cli coach)
    # coach map end to end: JSON against coach assess, errors, the picture.
    sc_add_test(tst_map_cli SOURCES cli/tst_map_cli.cpp LIBS sc::render)
    target_compile_definitions(tst_map_cli PRIVATE COACH_BINARY="$<TARGET_FILE:coach>")
    add_dependencies(tst_map_cli coach)
endif()
# The field canvas through its real widget: OSMesa under the offscreen
# platform, and QOpenGLWidget on an X server where xvfb-run is found.
if(SC_BUILD_GUI)
    sc_add_test(tst_render_canvas SOURCES render/tst_render_canvas.cpp tst_render_fixtures.h
        LIBS sc::canvas)
    find_program(SC_XVFB_RUN xvfb-run)
    if(SC_XVFB_RUN)
        add_test(NAME tst_render_canvas_xcb
            COMMAND ${SC_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:tst_render_canvas>)
        set_tests_properties(tst_render_canvas_xcb PROPERTIES
            ENVIRONMENT "QT_QPA_PLATFORM=xcb;SC_CANVAS_EXPECT_GL=1" TIMEOUT 300)
        sc_test_home(tst_render_canvas_xcb)
        # The X11 path dlopens and unloads Mesa's DRI driver, whose allocations
        # LeakSanitizer then sees from an unknown module: "widgets" (no leak
        # detection in the sanitizer leg) like the Strategist's tests.
        set_tests_properties(tst_render_canvas_xcb PROPERTIES LABELS widgets)
    endif()
endif()
# Fault injection: a full disk and a read-only directory through an
# LD_PRELOAD shim (no privileges needed), concurrent learners, held and
# stale locks, all on the real binaries.
enable_language(C)
add_library(sc_failwrite MODULE faultinject/failwrite.c)
target_link_libraries(sc_failwrite PRIVATE ${CMAKE_DL_LIBS})
sc_add_test(tst_faults SOURCES cli/tst_faults.cpp LIBS sc::engine)
target_compile_definitions(tst_faults PRIVATE
    COACH_BINARY="$<TARGET_FILE:coach>"
    PLANBASEGEN_BINARY="$<TARGET_FILE:sc-planbasegen>"
    FAILWRITE_LIBRARY="$<TARGET_FILE:sc_failwrite>")
add_dependencies(tst_faults coach sc-planbasegen sc_failwrite)
set_tests_properties(tst_faults PROPERTIES TIMEOUT 900)

if(SC_BUILD_SSL)
    # The SSL connection: our .proto files against hand-computed bytes, the log
    # reader on synthetic and broken logs, the world model and the replay.
    sc_add_test(tst_ssl_wire SOURCES ssl/tst_ssl_wire.cpp LIBS sc::ssl)
    # Synthetic SSL logs (a scripted game) for the replay tests and benchmarks.
    add_library(sc_loggen STATIC loggen/syntheticgame.cpp loggen/syntheticgame.h
        loggen/scenario.cpp loggen/scenario.h loggen/scenariowriter.cpp loggen/scenariowriter.h
        loggen/trackerpacket.cpp loggen/trackerpacket.h)
    target_include_directories(sc_loggen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/loggen)
    target_link_libraries(sc_loggen PUBLIC sc::ssl PRIVATE sc::warnings)
    qt_add_executable(sc-loggen loggen/main.cpp)
    set_target_properties(sc-loggen PROPERTIES MACOSX_BUNDLE OFF)
    target_link_libraries(sc-loggen PRIVATE sc_loggen sc::warnings)
    sc_add_test(tst_ssl_log SOURCES ssl/tst_ssl_log.cpp LIBS sc::ssl)
    sc_add_test(tst_ssl_world SOURCES ssl/tst_ssl_world.cpp LIBS sc_loggen)
    sc_add_test(tst_loggen SOURCES ssl/tst_loggen.cpp LIBS sc_loggen)
    sc_add_test(tst_liveoutcomes SOURCES ssl/tst_liveoutcomes.cpp LIBS sc_loggen)
    sc_add_test(tst_gamestate SOURCES ssl/tst_gamestate.cpp LIBS sc_loggen)
    sc_add_test(tst_replay SOURCES ssl/tst_replay.cpp processrun.h LIBS sc_loggen)
    target_compile_definitions(tst_replay PRIVATE COACH_BINARY="$<TARGET_FILE:coach>")
    add_dependencies(tst_replay coach)
    sc_add_test(tst_live SOURCES ssl/tst_live.cpp processrun.h LIBS sc_loggen)
    target_compile_definitions(tst_live PRIVATE COACH_BINARY="$<TARGET_FILE:coach>")
    add_dependencies(tst_live coach)
    # The live Coach's cost per datagram for docs/performance.md; run by hand, never by ctest.
    qt_add_executable(bench_live bench/bench_live.cpp)
    set_target_properties(bench_live PROPERTIES MACOSX_BUNDLE OFF)
    target_link_libraries(bench_live PRIVATE sc_loggen sc::warnings)
    # Live mode's scrubber on a long log (index, seeks, memory); run by hand.
    qt_add_executable(bench_timeline bench/bench_timeline.cpp)
    set_target_properties(bench_timeline PROPERTIES MACOSX_BUNDLE OFF)
    target_link_libraries(bench_timeline PRIVATE sc_loggen sc::warnings)
endif()

# The commit `coach --version` shows: a checkout's `git describe`, and
# "unknown" for a tree that is no checkout of its own (a tarball).
add_test(NAME tst_git_commit COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/git_commit
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/gitcommit_test.cmake)

# What a user sees of the command line, case by case (scripts/cli-golden.sh,
# 300-odd cases of every command), against tests/cli/golden.txt: a change to
# any output shows as a failing test and, once meant, as a diff of that file
# (--update). The goldens are the Release build's; the sanitizer leg's CLI
# coverage is tst_cli's (label "golden" excluded there).
if(SC_BUILD_GUI AND SC_BUILD_SSL)
    add_test(NAME tst_cli_golden
        COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/cli-golden.sh --check
            ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden.txt $<TARGET_FILE_DIR:coach>
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(tst_cli_golden PROPERTIES LABELS golden TIMEOUT 300)
    sc_test_home(tst_cli_golden)
    add_dependencies(sc-tests coach coach-render coach-ssl sc-loggen)
endif()

# A clone is complete: the paths and `coach` commands README.md and docs/
# name exist, and no file cites a document outside the tree.
add_test(NAME tst_docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_check.sh
    ${PROJECT_SOURCE_DIR} $<TARGET_FILE:coach>)

# strategist --help and --version with no display at all.
if(TARGET strategist)
    add_test(NAME tst_strategist_text COMMAND ${CMAKE_COMMAND}
        -DSTRATEGIST=$<TARGET_FILE:strategist>
        -P ${CMAKE_CURRENT_SOURCE_DIR}/package/strategist_text_test.cmake)
    add_dependencies(sc-tests strategist)
endif()

# The packages (label "package"): the engine's CMake package, installed
# into a temporary prefix and used by examples/embed.
add_test(NAME tst_embed_package COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embed_package
    -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DGENERATOR=${CMAKE_GENERATOR} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/embed_test.cmake)
# A build of the engine alone needs none of the GUI, SSL or test packages.
add_test(NAME tst_engine_only COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/engine_only
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/engine_only_test.cmake)
set_tests_properties(tst_engine_only PROPERTIES LABELS package)
# Both package tests install from the build tree (install_manifest.txt,
# _CPack_Packages): one at a time.
set_tests_properties(tst_embed_package PROPERTIES LABELS package TIMEOUT 300
    RESOURCE_LOCK install-from-build-tree)
# The Debian package, unpacked with dpkg -x (needs cpack, dpkg-dev, file).
find_program(SC_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(SC_BUILD_GUI AND SC_BUILD_SSL AND SC_DPKG_SHLIBDEPS)
    add_test(NAME tst_deb_package COMMAND ${CMAKE_COMMAND}
        -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/deb_package
        -DCPACK=${CMAKE_CPACK_COMMAND}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/package/deb_test.cmake)
    set_tests_properties(tst_deb_package PROPERTIES LABELS package TIMEOUT 300
        RESOURCE_LOCK install-from-build-tree)
endif()

# Plans played in physics (sim/, docs/simulation.md).
if(SC_BUILD_SIM)
    sc_add_test(tst_sim_physics SOURCES sim/tst_sim_physics.cpp LIBS sc::sim)
    sc_add_test(tst_sim_episode SOURCES sim/tst_sim_episode.cpp testplans.h LIBS sc::sim)
    if(SC_BUILD_SSL)
        # coach play and simulate --physics through `coach` (coach-sim).
        sc_add_test(tst_sim_play SOURCES sim/tst_sim_play.cpp sim/causescenes.h processrun.h
            LIBS sc::engine)
        target_compile_definitions(tst_sim_play PRIVATE COACH_BINARY="$<TARGET_FILE:coach>")
        add_dependencies(tst_sim_play coach coach-sim)
    endif()
    # The simulator's cost for docs/performance.md; run by hand, never by ctest.
    qt_add_executable(bench_sim bench/bench_sim.cpp)
    set_target_properties(bench_sim PROPERTIES MACOSX_BUNDLE OFF)
    target_link_libraries(bench_sim PRIVATE sc::sim sc::warnings)
    # The simulated defenders, pure geometry: positions integrated from their commands.
    sc_add_test(tst_defence SOURCES sim/tst_defence.cpp sim/defencescene.h LIBS sc::sim_defence)
endif()
