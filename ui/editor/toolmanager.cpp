// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/toolmanager.h"

#include "ui/editor/arrowtool.h"
#include "ui/editor/boardcontroller.h"
#include "ui/editor/deletetool.h"
#include "ui/editor/gamestatetool.h"
#include "ui/editor/painttool.h"
#include "ui/editor/placeroletool.h"
#include "ui/editor/selecttool.h"
#include "ui/editor/symbolicon.h"
#include "ui/editor/zonetool.h"

#include <QAction>
#include <QActionGroup>
#include <QHash>

namespace sc {

QString ToolManager::help(const QString &objectName)
{
    static const QHash<QString, const char *> texts = {
        {QStringLiteral("selectTool"),
         QT_TR_NOOP("Select roles, zones and arrows; drag to move them")},
        {QStringLiteral("ballCarrierTool"), QT_TR_NOOP("Place the robot that holds the ball")},
        {QStringLiteral("playerTool"), QT_TR_NOOP("Place a player role")},
        {QStringLiteral("opponentZoneTool"), QT_TR_NOOP("Count opponents in a zone")},
        {QStringLiteral("teammateZoneTool"), QT_TR_NOOP("Count teammates in a zone")},
        {QStringLiteral("passTool"), QT_TR_NOOP("Drag from the ball carrier to a teammate")},
        {QStringLiteral("dribbleTool"), QT_TR_NOOP("Drag from the ball carrier to a region")},
        {QStringLiteral("moveTool"), QT_TR_NOOP("Drag a role to the region it runs to")},
        {QStringLiteral("goalshotTool"), QT_TR_NOOP("Click the ball carrier to shoot")},
        {QStringLiteral("passLineFreeTool"),
         QT_TR_NOOP("Drag between two roles: the pass line must be free")},
        {QStringLiteral("freeTool"), QT_TR_NOOP("Click a role: no opponent may be near it")},
        {QStringLiteral("gameStateTool"),
         QT_TR_NOOP("Click the board: the variant applies in set pieces (kick-off, free kick)")},
        {QStringLiteral("paintTool"), QT_TR_NOOP("Paint the selected condition's regions")},
        {QStringLiteral("deleteTool"), QT_TR_NOOP("Click what to delete")},
    };
    return tr(texts.value(objectName, ""));
}

ToolManager::ToolManager(BoardController *board, QObject *parent)
    : QObject(parent), mBoard(board), mGroup(new QActionGroup(this))
{
    mGroup->setExclusive(true);
    mSelect = new SelectTool(board);
    mPlayer = new PlaceRoleTool(PlaceRoleTool::Kind::Player, board);
    add(mSelect, QStringLiteral("V"), QStringLiteral("\u2196"));
    add(new PlaceRoleTool(PlaceRoleTool::Kind::BallCarrier, board), QStringLiteral("C"),
        QStringLiteral("\u25c9"));
    add(mPlayer, QStringLiteral("P"), QStringLiteral("\u25cb"));
    add(new ZoneTool(ZoneTool::Kind::Opponents, board), QStringLiteral("O"),
        QStringLiteral("\u25a8"));
    add(new ZoneTool(ZoneTool::Kind::Teammates, board), QStringLiteral("T"),
        QStringLiteral("\u25a7"));
    add(new ArrowTool(ArrowTool::Kind::Pass, board), QStringLiteral("S"), QStringLiteral("\u2192"));
    add(new ArrowTool(ArrowTool::Kind::Dribble, board), QStringLiteral("D"),
        QStringLiteral("\u219d"));
    add(new ArrowTool(ArrowTool::Kind::Move, board), QStringLiteral("M"), QStringLiteral("\u21e2"));
    add(new ArrowTool(ArrowTool::Kind::Goalshot, board), QStringLiteral("G"),
        QStringLiteral("\u21a0"));
    add(new ArrowTool(ArrowTool::Kind::PassLineFree, board), QStringLiteral("L"),
        QStringLiteral("\u2550"));
    add(new ArrowTool(ArrowTool::Kind::Free, board), QStringLiteral("F"), QStringLiteral("\u25cc"));
    add(new GameStateTool(board), QStringLiteral("K"), QStringLiteral("\u2691"));
    add(new PaintRegionsTool(board), QStringLiteral("R"), QStringLiteral("\u25a6"));
    add(new DeleteTool(board), QStringLiteral("X"), QStringLiteral("\u2715"));
    activate(mSelect);
}

void ToolManager::add(AbstractTool *tool, const QString &shortcut, const QString &iconText)
{
    auto *action = new QAction(tool->name(), this);
    action->setObjectName(tool->objectName() + QStringLiteral("Action"));
    action->setCheckable(true);
    action->setShortcut(QKeySequence(shortcut));
    action->setIconText(iconText);
    action->setIcon(symbolIcon(iconText));
    action->setToolTip(
        QStringLiteral("%1 (%2) \u2014 %3").arg(tool->name(), shortcut, help(tool->objectName())));
    action->setStatusTip(help(tool->objectName()));
    mGroup->addAction(action);
    connect(action, &QAction::triggered, this, [this, tool] { activate(tool); });
    mTools.push_back(tool);
    mActions.push_back(action);
}

QList<QAction *> ToolManager::actions() const
{
    return {mActions.begin(), mActions.end()};
}

QAction *ToolManager::actionFor(const AbstractTool *tool) const
{
    for (size_t i = 0; i < mTools.size(); ++i)
        if (mTools[i] == tool)
            return mActions[i];
    return nullptr;
}

AbstractTool *ToolManager::tool(const QString &objectName) const
{
    for (AbstractTool *t : mTools)
        if (t->objectName() == objectName)
            return t;
    return nullptr;
}

AbstractTool *ToolManager::activeTool() const
{
    return mBoard->tool();
}

void ToolManager::activate(AbstractTool *tool)
{
    if (QAction *action = actionFor(tool))
        action->setChecked(true);
    mBoard->setTool(tool);
    emit toolActivated(tool);
}

} // namespace sc
