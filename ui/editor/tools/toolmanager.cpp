// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/toolmanager.h"

#include "ui/editor/plan/boardcontroller.h"
#include "ui/editor/tools/clickelementtool.h"
#include "ui/editor/tools/deletetool.h"
#include "ui/editor/tools/dragelementtool.h"
#include "ui/editor/tools/gamestatetool.h"
#include "ui/editor/tools/painttool.h"
#include "ui/editor/tools/placeroletool.h"
#include "ui/editor/tools/selecttool.h"
#include "ui/editor/tools/zonetool.h"

#include <QAction>
#include <QActionGroup>

namespace sc {

namespace {

/// A click tool for the kinds without a target, else a drag tool.
AbstractTool *makeRoleElementTool(const RoleElementKind &kind, BoardController *board)
{
    if (kind.target == RoleElementKind::Target::None)
        return new ClickElementTool(kind, board);
    return new DragElementTool(kind, board);
}

} // namespace

ToolManager::ToolManager(BoardController *board, QObject *parent)
    : QObject(parent), mBoard(board), mGroup(new QActionGroup(this))
{
    mGroup->setExclusive(true);
    mSelect = new SelectTool(board);
    mPlayer = new PlaceRoleTool(PlaceRoleTool::Kind::Player, board);
    add(mSelect);
    add(new PlaceRoleTool(PlaceRoleTool::Kind::BallCarrier, board));
    add(mPlayer);
    add(new ZoneTool(ZoneTool::Kind::Opponents, board));
    add(new ZoneTool(ZoneTool::Kind::Teammates, board));
    for (const RoleElementKind &kind : roleElementKinds())
        add(makeRoleElementTool(kind, board));
    add(new GameStateTool(board));
    add(new PaintRegionsTool(board));
    add(new DeleteTool(board));
    activate(mSelect);
}

void ToolManager::add(AbstractTool *tool)
{
    auto *action = new QAction(tool->name(), this);
    action->setObjectName(tool->objectName() + QStringLiteral("Action"));
    action->setCheckable(true);
    action->setShortcut(tool->shortcut());
    action->setIconText(tool->iconText());
    action->setIcon(tool->icon());
    action->setToolTip(tool->toolTip());
    action->setStatusTip(tool->help());
    mGroup->addAction(action);
    connect(action, &QAction::triggered, this, [this, tool] { activate(tool); });
    connect(tool, &AbstractTool::leaveRequested, this, [this] { activate(mSelect); });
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
