# SPDX-License-Identifier: GPL-3.0-or-later
# The Strategist's editor: documents, undo commands, tools and panels.
# It draws through the canvas; a tree without one builds no editor.
if(NOT TARGET sc::canvas)
    message(STATUS "Strategist editor skipped: no sc::canvas target")
    return()
endif()
add_library(sc_editor STATIC
    shell/aboutbox.cpp shell/aboutbox.h
    tools/abstracttool.cpp tools/abstracttool.h
    shell/boardimagedialog.cpp shell/boardimagedialog.h
    shell/boardimagewriter.cpp shell/boardimagewriter.h
    plan/boardcontroller.cpp plan/boardcontroller.h
    coach/certaintychart.cpp coach/certaintychart.h
    tools/clickelementtool.cpp tools/clickelementtool.h
    coach/coachcontroller.cpp coach/coachcontroller.h
    coach/coachmaptab.cpp coach/coachmaptab.h
    coach/coachpanel.cpp coach/coachpanel.h
    coach/coachsession.cpp coach/coachsession.h
    documents/commandid.h
    tools/deletetool.cpp tools/deletetool.h
    documents/document.cpp documents/document.h
    documents/documentfollower.h
    documents/documentmanager.cpp documents/documentmanager.h
    tools/dragelementtool.cpp tools/dragelementtool.h
    shell/editormode.h
    plan/elementlist.cpp plan/elementlist.h
    plan/elementpathdata.h
    plan/elementtext.cpp plan/elementtext.h
    coach/executionpanel.cpp coach/executionpanel.h
    shell/exportactions.cpp shell/exportactions.h
    documents/filecontroller.cpp documents/filecontroller.h
    shell/formfocus.cpp shell/formfocus.h
    tools/gamestatetool.cpp tools/gamestatetool.h
    plan/inspector.cpp plan/inspector.h
    coach/learningchart.cpp coach/learningchart.h
    coach/learningpanel.cpp coach/learningpanel.h
    coach/learningrun.cpp coach/learningrun.h
    documents/linkedcommand.cpp documents/linkedcommand.h
    live/liveactions.cpp live/liveactions.h
    live/livecontroller.cpp live/livecontroller.h
    shell/mainwindow.cpp shell/mainwindow.h
    coach/memorypanel.cpp coach/memorypanel.h
    shell/multilineedit.cpp shell/multilineedit.h
    tools/painttool.cpp tools/painttool.h
    plan/palette.cpp plan/palette.h
    tools/placeroletool.cpp tools/placeroletool.h
    plan/planactions.cpp plan/planactions.h
    documents/planbasecommand.h
    documents/planbasecommands.cpp documents/planbasecommands.h
    documents/planbasedocument.cpp documents/planbasedocument.h
    plan/planbasetree.cpp plan/planbasetree.h
    documents/plancommands.cpp documents/plancommands.h
    plan/planedit.cpp plan/planedit.h
    plan/planplayer.cpp plan/planplayer.h
    coach/planestimateview.cpp coach/planestimateview.h
    coach/planstatustree.cpp coach/planstatustree.h
    shell/problemspanel.cpp shell/problemspanel.h
    documents/recoverymanager.cpp documents/recoverymanager.h
    tools/roleelementkind.cpp tools/roleelementkind.h
    tools/roleelementtool.cpp tools/roleelementtool.h
    coach/selectionoptionsrow.cpp coach/selectionoptionsrow.h
    tools/selecttool.cpp tools/selecttool.h
    situation/situationactions.cpp situation/situationactions.h
    documents/situationcommand.h
    documents/situationcommands.cpp documents/situationcommands.h
    situation/situationcontroller.cpp situation/situationcontroller.h
    documents/situationdocument.cpp documents/situationdocument.h
    situation/situationpalette.cpp situation/situationpalette.h
    tools/situationtool.cpp tools/situationtool.h
    plan/stepstrip.cpp plan/stepstrip.h
    shell/symbolicon.cpp shell/symbolicon.h
    plan/thumbnailrenderer.cpp plan/thumbnailrenderer.h
    live/timelinebar.cpp live/timelinebar.h
    tools/toolmanager.cpp tools/toolmanager.h
    tools/zonetool.cpp tools/zonetool.h
)
add_library(sc::editor ALIAS sc_editor)
sc_precompile(sc_editor <QAction> <QComboBox> <QCoreApplication> <QDir> <QFileDialog>
    <QFileInfo> <QFormLayout> <QHBoxLayout> <QHeaderView> <QKeyEvent> <QLabel>
    <QMessageBox> <QObject> <QPainter> <QPointer> <QTreeWidget> <QUndoStack>
    <QVBoxLayout> <QWidget>)
target_link_libraries(sc_editor
    PUBLIC sc::engine sc::ssl sc::render sc::canvas Qt6::Widgets Qt6::Charts
    PRIVATE sc::warnings Qt6::Svg)
# The Coach panel's Physics tab plays plans in the simulator and records
# them for Live mode: only in a build with the simulator and its recorder.
if(TARGET sc::sim_record)
    target_sources(sc_editor PRIVATE
        coach/physicspanel.cpp coach/physicspanel.h
        coach/physicsplayer.cpp coach/physicsplayer.h
        coach/physicsrun.cpp coach/physicsrun.h)
    target_link_libraries(sc_editor PUBLIC sc::sim sc::sim_record)
    target_compile_definitions(sc_editor PUBLIC SC_HAVE_PHYSICS=1)
endif()
