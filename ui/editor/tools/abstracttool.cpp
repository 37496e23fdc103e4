// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/abstracttool.h"

#include "ui/editor/plan/boardcontroller.h"
#include "ui/editor/shell/symbolicon.h"

#include <QGuiApplication>
#include <QKeyEvent>

namespace sc {

AbstractTool::AbstractTool(ToolInfo info, BoardController *board)
    : QObject(board), mInfo(std::move(info)), mBoard(board)
{
    setObjectName(mInfo.objectName);
    // Another plan, step or planbase, or an undo: what a click would do
    // changes with it, and the status bar must not keep the old text.
    auto follow = [this] {
        if (mBoard->tool() == this)
            updateStatus();
    };
    connect(board, &BoardController::pageChanged, this, follow);
    connect(board, &BoardController::contentChanged, this, follow);
}

QIcon AbstractTool::icon() const
{
    return symbolIcon(mInfo.iconText);
}

QString AbstractTool::toolTip() const
{
    return QStringLiteral("%1 (%2) \u2014 %3")
        .arg(mInfo.name, mInfo.shortcut.toString(), mInfo.help);
}

void AbstractTool::activate() {}

void AbstractTool::deactivate()
{
    cancel();
}

void AbstractTool::dropAt(const CanvasMouseEvent &event)
{
    CanvasMouseEvent click = event;
    click.button = Qt::LeftButton;
    click.buttons = Qt::LeftButton;
    mousePressed(click);
    click.buttons = Qt::NoButton;
    mouseReleased(click);
}

bool AbstractTool::keyPressed(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Escape) {
        // The first Esc of a drag takes the drag back; one with no button
        // held leaves the tool.
        const bool dragging = QGuiApplication::mouseButtons() != Qt::NoButton;
        cancel();
        mBoard->refresh();
        if (!dragging)
            emit leaveRequested();
        return true;
    }
    return false;
}

void AbstractTool::hoverLeft()
{
    mBoard->refresh();
}

void AbstractTool::setStatusText(const QString &text)
{
    if (text == mStatusText)
        return;
    mStatusText = text;
    emit statusTextChanged(text);
}

void AbstractTool::hoverRole(FieldScene &scene, const QString &role)
{
    if (role.isEmpty())
        return;
    for (SceneRobot &robot : scene.robots)
        if (robot.role == role && robot.team == SceneTeam::Own)
            robot.hovered = true;
    for (SceneRegionShade &shade : scene.regions)
        if (shade.role == role)
            shade.hovered = true;
}

} // namespace sc
