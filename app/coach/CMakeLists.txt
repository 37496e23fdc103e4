# SPDX-License-Identifier: GPL-3.0-or-later
# The coach command line. Every command but drawing and SSL is sc_coach_cli:
# Qt Core and the engine. `coach` is that alone, so validate, assess, pick,
# ... never load OpenGL, OSMesa, LLVM, protobuf or Qt Network. Two helper
# programs add what the rest need, and `coach` runs them (exec) for those
# command lines (Command::program): coach-render the field renderer (render,
# map --output), coach-ssl the SSL connection (replay, live).
add_library(sc_coach_cli STATIC
    coachmain.cpp coachmain.h
    command.cpp command.h
    commands.cpp commands.h
    render/drawing.cpp render/drawing.h
    render/imageoutput.cpp render/imageoutput.h
    inputs.cpp inputs.h
    session.cpp session.h
    sessionoptions.cpp sessionoptions.h
    simcommands.cpp simcommands.h
    live/sslcommands.cpp live/sslcommands.h
    applicablecommand.cpp
    assesscommand.cpp
    benchcommand.cpp
    learncommand.cpp
    mapcommand.cpp
    pickcommand.cpp
    render/rendercommand.cpp
    simulatecommand.cpp
    validatecommand.cpp
)
target_link_libraries(sc_coach_cli PUBLIC sc::engine PRIVATE sc::warnings)
sc_precompile(sc_coach_cli <QCoreApplication> <QDir> <QFile> <QFileInfo> <QJsonArray>
    <QJsonDocument> <QJsonObject>)

set(SC_COACH_LIBEXEC_DIR ${CMAKE_INSTALL_LIBEXECDIR}/strategist-coach)
file(RELATIVE_PATH SC_COACH_LIBEXEC_RELATIVE
    ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
    ${CMAKE_INSTALL_PREFIX}/${SC_COACH_LIBEXEC_DIR})

qt_add_executable(coach main.cpp helperprogram.cpp helperprogram.h)
set_target_properties(coach PROPERTIES MACOSX_BUNDLE OFF)
target_compile_definitions(coach PRIVATE
    SC_COACH_LIBEXEC_RELATIVE="${SC_COACH_LIBEXEC_RELATIVE}")
target_link_libraries(coach PRIVATE sc_coach_cli sc::warnings)

# The helpers are optional (SC_BUILD_GUI, SC_BUILD_SSL): without one, the
# commands it runs say that it is missing.
if(SC_BUILD_GUI)
    qt_add_executable(coach-render render/rendermain.cpp render/renderdrawing.cpp render/renderdrawing.h)
    set_target_properties(coach-render PROPERTIES MACOSX_BUNDLE OFF)
    target_link_libraries(coach-render PRIVATE sc_coach_cli sc::render sc::warnings)
    # `coach render` and `coach map --output` need it: building coach builds it.
    add_dependencies(coach coach-render)
    install(TARGETS coach-render RUNTIME DESTINATION ${SC_COACH_LIBEXEC_DIR})
endif()

# replay and live: SSL logs, vision and referee (protobuf, zlib, Qt Network).
if(SC_BUILD_SSL)
    qt_add_executable(coach-ssl live/sslmain.cpp
        live/decisionoutput.cpp live/decisionoutput.h
        live/livecommand.cpp
        live/livememory.cpp live/livememory.h
        live/logsender.cpp live/logsender.h
        live/replaycommand.cpp
        live/replaytimeline.cpp live/replaytimeline.h
        live/signalwatcher.cpp live/signalwatcher.h
        live/sslcoachoptions.cpp live/sslcoachoptions.h
        live/sslruns.h)
    set_target_properties(coach-ssl PROPERTIES MACOSX_BUNDLE OFF)
    target_link_libraries(coach-ssl PRIVATE sc_coach_cli sc::ssl sc::warnings)
    # `coach replay` and `coach live` need it.
    add_dependencies(coach coach-ssl)
    install(TARGETS coach-ssl RUNTIME DESTINATION ${SC_COACH_LIBEXEC_DIR})
endif()

# play and simulate --physics: the physics simulator (ODE) and, for
# --record, the SSL log writer (protobuf).
if(SC_BUILD_SIM AND SC_BUILD_SSL)
    qt_add_executable(coach-sim sim/simmain.cpp
        sim/playargs.cpp sim/playargs.h
        sim/playcommand.cpp sim/playcommand.h
        sim/playoutput.cpp sim/playoutput.h)
    set_target_properties(coach-sim PROPERTIES MACOSX_BUNDLE OFF)
    target_link_libraries(coach-sim PRIVATE sc_coach_cli sc::sim sc::sim_record sc::warnings)
    # `coach play` and `coach simulate --physics` need it.
    add_dependencies(coach coach-sim)
    install(TARGETS coach-sim RUNTIME DESTINATION ${SC_COACH_LIBEXEC_DIR})
endif()

install(TARGETS coach RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
