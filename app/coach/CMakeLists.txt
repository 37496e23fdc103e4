# SPDX-License-Identifier: GPL-3.0-or-later
# The coach command line: the engine (and, for render, the field renderer) without widgets.
qt_add_executable(coach
    main.cpp
    command.cpp command.h
    commands.cpp commands.h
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
set_target_properties(coach PROPERTIES MACOSX_BUNDLE OFF)
target_compile_definitions(coach PRIVATE SC_VERSION="${PROJECT_VERSION}")
target_link_libraries(coach PRIVATE sc::engine sc::render sc::warnings)
target_link_libraries(coach PRIVATE sc::ssl)
install(TARGETS coach RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
