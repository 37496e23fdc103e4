# SPDX-License-Identifier: GPL-3.0-or-later
if(NOT TARGET sc::editor)
    return()
endif()
qt_add_executable(strategist WIN32 MACOSX_BUNDLE main.cpp)
target_link_libraries(strategist PRIVATE sc::editor sc::warnings)

install(TARGETS strategist
    BUNDLE DESTINATION .
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/resources/strategist.desktop
    DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/strategist.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
