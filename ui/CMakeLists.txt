# SPDX-License-Identifier: GPL-3.0-or-later
# Qt Widgets and the field renderer; each library only where its sources exist.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
    add_subdirectory(render)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/canvas/CMakeLists.txt)
    add_subdirectory(canvas)
endif()
if(SC_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/editor/CMakeLists.txt)
    add_subdirectory(editor)
endif()
