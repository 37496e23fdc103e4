# SPDX-License-Identifier: GPL-3.0-or-later
# The coach command line. Every command but drawing is sc_coach_cli: Qt Core
# and the engine. `coach` is that alone, so validate, assess, pick, ... never
# load OpenGL, OSMesa or LLVM; coach-render adds the field renderer, and
# `coach` runs it (exec) for the command lines that draw.
add_library(sc_coach_cli STATIC
    coachmain.cpp coachmain.h
    command.cpp command.h
    commands.cpp commands.h
    drawing.cpp drawing.h
    imageoutput.cpp imageoutput.h
    inputs.cpp inputs.h
    session.cpp session.h
    applicablecommand.cpp
    assesscommand.cpp
    benchcommand.cpp
    learncommand.cpp
    livecommand.cpp
    mapcommand.cpp
    pickcommand.cpp
    replaycommand.cpp
    replaytimeline.cpp replaytimeline.h
    rendercommand.cpp
    simulatecommand.cpp
    validatecommand.cpp
)
target_link_libraries(sc_coach_cli PUBLIC sc::engine PRIVATE sc::warnings)
sc_precompile(sc_coach_cli <QCoreApplication> <QDir> <QFile> <QFileInfo> <QJsonArray>
    <QJsonDocument> <QJsonObject>)
# replay and live: the SSL log, vision and referee (protobuf, Qt Network; no drawing).
target_link_libraries(sc_coach_cli PUBLIC sc::ssl)

set(SC_COACH_RENDER_DIR ${CMAKE_INSTALL_LIBEXECDIR}/strategist-coach)
file(RELATIVE_PATH SC_COACH_RENDER_RELATIVE
    ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
    ${CMAKE_INSTALL_PREFIX}/${SC_COACH_RENDER_DIR})

qt_add_executable(coach main.cpp renderprocess.cpp renderprocess.h)
set_target_properties(coach PROPERTIES MACOSX_BUNDLE OFF)
target_compile_definitions(coach PRIVATE SC_COACH_RENDER_RELATIVE="${SC_COACH_RENDER_RELATIVE}")
target_link_libraries(coach PRIVATE sc_coach_cli sc::warnings)

qt_add_executable(coach-render rendermain.cpp renderdrawing.cpp renderdrawing.h)
set_target_properties(coach-render PROPERTIES MACOSX_BUNDLE OFF)
target_link_libraries(coach-render PRIVATE sc_coach_cli sc::render sc::warnings)
# `coach render` needs it: building coach builds both.
add_dependencies(coach coach-render)

install(TARGETS coach RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS coach-render RUNTIME DESTINATION ${SC_COACH_RENDER_DIR})
