// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/placeroletool.h"

#include "ui/editor/documents/plancommands.h"
#include "ui/editor/plan/boardcontroller.h"
#include "ui/editor/plan/planedit.h"

namespace sc {

namespace {

ToolInfo placeRoleInfo(PlaceRoleTool::Kind kind)
{
    if (kind == PlaceRoleTool::Kind::BallCarrier)
        return {QStringLiteral("ballCarrierTool"),
                PlaceRoleTool::tr("Ball carrier"),
                QKeySequence(Qt::Key_C),
                QStringLiteral("\u25c9"),
                PlaceRoleTool::tr("Place the robot that holds the ball"),
                true};
    return {QStringLiteral("playerTool"),
            PlaceRoleTool::tr("Player role"),
            QKeySequence(Qt::Key_P),
            QStringLiteral("\u25cb"),
            PlaceRoleTool::tr("Place a player role"),
            true};
}

} // namespace

PlaceRoleTool::PlaceRoleTool(Kind kind, BoardController *board)
    : AbstractTool(placeRoleInfo(kind), board), mKind(kind)
{
}

QString PlaceRoleTool::roleToPlace() const
{
    const Plan *plan = board()->plan();
    if (!plan)
        return {};
    if (!mRole.isEmpty())
        return mRole;
    if (mKind == Kind::BallCarrier) {
        // The ball carrier of the page, else whoever holds the ball by then.
        QString holder = board()->ballHolder();
        if (!holder.isEmpty())
            return holder;
    }
    return planedit::nextRoleName(*plan);
}

void PlaceRoleTool::mousePressed(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton || !board()->plan() || event.region == 0)
        return;
    const BoardPage page = board()->page();
    const QString role = roleToPlace();
    const auto &conditions = board()->conditions();
    int existing = board()->assignmentOf(role);
    if (mKind == Kind::BallCarrier)
        for (int i = 0; i < int(conditions.size()); ++i)
            if (std::holds_alternative<BallCarrierCondition>(conditions[i]))
                existing = i;
    const RegionSet here = RegionSet::single(event.region);
    if (existing >= 0) {
        // Placing a role that is already on the page moves it here.
        Condition moved = conditions[existing];
        *planedit::regionsOf(moved) = here;
        board()->push(new SetCondition(board()->document(), page.conditionPath(existing), moved, 0,
                                       tr("Place %1 in %2").arg(role).arg(event.region)));
        board()->select(page.conditionPath(existing));
        return;
    }
    Condition condition = mKind == Kind::BallCarrier ? Condition(BallCarrierCondition{role, here})
                                                     : Condition(PlayerCondition{role, here});
    const int index = int(conditions.size());
    board()->push(new AddCondition(board()->document(), page, condition));
    board()->select(page.conditionPath(index));
    updateStatus();
}

void PlaceRoleTool::mouseMoved(const CanvasMouseEvent &event)
{
    mHoverRegion = event.region;
    updateStatus();
    board()->refresh();
}

void PlaceRoleTool::decorate(FieldScene &scene) const
{
    hoverCell(scene, mHoverRegion);
}

void PlaceRoleTool::updateStatus()
{
    if (!board()->plan())
        return setStatusText(tr("Select a plan to place roles on it."));
    const QString role = roleToPlace();
    const bool exists = board()->assignmentOf(role) >= 0;
    const QString where = mHoverRegion ? tr("region %1").arg(mHoverRegion) : tr("a region");
    if (mKind == Kind::BallCarrier)
        setStatusText(exists ? tr("Click %1 to move ball carrier %2 there.").arg(where, role)
                             : tr("Click %1 to place the ball carrier %2 there.").arg(where, role));
    else
        setStatusText(exists ? tr("Click %1 to move player %2 there.").arg(where, role)
                             : tr("Click %1 to place player %2 there.").arg(where, role));
}

} // namespace sc
