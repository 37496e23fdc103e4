# SPDX-License-Identifier: GPL-3.0-or-later
# The Strategist's editor: documents, undo commands, tools and panels.
add_library(sc_editor STATIC
    documentmanager.cpp documentmanager.h
    elementlist.cpp elementlist.h
    elementpathdata.h
    elementtext.cpp elementtext.h
    mainwindow.cpp mainwindow.h
    planbasedocument.cpp planbasedocument.h
    planbasetree.cpp planbasetree.h
    problemspanel.cpp problemspanel.h
)
add_library(sc::editor ALIAS sc_editor)
target_link_libraries(sc_editor
    PUBLIC sc::engine Qt6::Widgets
    PRIVATE sc::warnings)
