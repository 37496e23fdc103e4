# SPDX-License-Identifier: GPL-3.0-or-later
# The field renderer (no Widgets: the coach CLI links it), the canvas widget
# and the Strategist's editor.
add_subdirectory(render)
if(SC_BUILD_GUI)
    add_subdirectory(canvas)
endif()
# The Strategist's Live mode replays SSL logs: the editor needs SC_BUILD_SSL.
if(SC_BUILD_GUI AND SC_BUILD_SSL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/editor/CMakeLists.txt)
    add_subdirectory(editor)
endif()
