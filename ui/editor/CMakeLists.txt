# SPDX-License-Identifier: GPL-3.0-or-later
# The Strategist's editor: documents, undo commands, tools and panels.
# It draws through the canvas; a tree without one builds no editor.
if(NOT TARGET sc::canvas)
    message(STATUS "Strategist editor skipped: no sc::canvas target")
    return()
endif()
add_library(sc_editor STATIC
    aboutbox.cpp aboutbox.h
    abstracttool.cpp abstracttool.h
    boardimagedialog.cpp boardimagedialog.h
    boardimagewriter.cpp boardimagewriter.h
    boardcontroller.cpp boardcontroller.h
    certaintychart.cpp certaintychart.h
    clickelementtool.cpp clickelementtool.h
    coachcontroller.cpp coachcontroller.h
    coachmaptab.cpp coachmaptab.h
    coachpanel.cpp coachpanel.h
    coachsession.cpp coachsession.h
    commandid.h
    deletetool.cpp deletetool.h
    document.cpp document.h
    documentfollower.h
    documentmanager.cpp documentmanager.h
    dragelementtool.cpp dragelementtool.h
    editormode.h
    elementlist.cpp elementlist.h
    elementpathdata.h
    elementtext.cpp elementtext.h
    executionpanel.cpp executionpanel.h
    exportactions.cpp exportactions.h
    filecontroller.cpp filecontroller.h
    formfocus.cpp formfocus.h
    gamestatetool.cpp gamestatetool.h
    inspector.cpp inspector.h
    learningchart.cpp learningchart.h
    learningpanel.cpp learningpanel.h
    learningrun.cpp learningrun.h
    liveactions.cpp liveactions.h
    livecontroller.cpp livecontroller.h
    mainwindow.cpp mainwindow.h
    memorypanel.cpp memorypanel.h
    multilineedit.cpp multilineedit.h
    painttool.cpp painttool.h
    palette.cpp palette.h
    placeroletool.cpp placeroletool.h
    planactions.cpp planactions.h
    planbasecommand.h
    planbasecommands.cpp planbasecommands.h
    planbasedocument.cpp planbasedocument.h
    planbasetree.cpp planbasetree.h
    plancommands.cpp plancommands.h
    planedit.cpp planedit.h
    planplayer.cpp planplayer.h
    planestimateview.cpp planestimateview.h
    planstatustree.cpp planstatustree.h
    problemspanel.cpp problemspanel.h
    recoverymanager.cpp recoverymanager.h
    roleelementkind.cpp roleelementkind.h
    roleelementtool.cpp roleelementtool.h
    selectionoptionsrow.cpp selectionoptionsrow.h
    selecttool.cpp selecttool.h
    situationactions.cpp situationactions.h
    situationcommand.h
    situationcommands.cpp situationcommands.h
    situationcontroller.cpp situationcontroller.h
    situationdocument.cpp situationdocument.h
    situationpalette.cpp situationpalette.h
    situationtool.cpp situationtool.h
    stepstrip.cpp stepstrip.h
    symbolicon.cpp symbolicon.h
    thumbnailrenderer.cpp thumbnailrenderer.h
    timelinebar.cpp timelinebar.h
    toolmanager.cpp toolmanager.h
    zonetool.cpp zonetool.h
)
add_library(sc::editor ALIAS sc_editor)
sc_precompile(sc_editor <QAction> <QComboBox> <QCoreApplication> <QDir> <QFileDialog>
    <QFileInfo> <QFormLayout> <QHBoxLayout> <QHeaderView> <QKeyEvent> <QLabel>
    <QMessageBox> <QObject> <QPainter> <QPointer> <QTreeWidget> <QUndoStack>
    <QVBoxLayout> <QWidget>)
target_link_libraries(sc_editor
    PUBLIC sc::engine sc::ssl sc::render sc::canvas Qt6::Widgets Qt6::Charts
    PRIVATE sc::warnings Qt6::Svg)
