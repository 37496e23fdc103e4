// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/arrowtool.h"

#include "ui/editor/boardcontroller.h"
#include "ui/editor/documentmanager.h"
#include "ui/editor/plancommands.h"
#include "ui/editor/planedit.h"

#include "ui/canvas/fieldcanvas.h"

#include <QToolTip>

namespace sc {

namespace {

QString toolName(ArrowTool::Kind kind)
{
    switch (kind) {
    case ArrowTool::Kind::Pass:
        return ArrowTool::tr("Pass");
    case ArrowTool::Kind::Dribble:
        return ArrowTool::tr("Dribble");
    case ArrowTool::Kind::Move:
        return ArrowTool::tr("Move");
    case ArrowTool::Kind::Goalshot:
        return ArrowTool::tr("Goal shot");
    case ArrowTool::Kind::PassLineFree:
        return ArrowTool::tr("Pass line free");
    case ArrowTool::Kind::Free:
        return ArrowTool::tr("Free");
    }
    return {};
}

const char *const kObjectNames[] = {"passTool",     "dribbleTool",      "moveTool",
                                    "goalshotTool", "passLineFreeTool", "freeTool"};

} // namespace

ArrowTool::ArrowTool(Kind kind, BoardController *board)
    : AbstractTool(toolName(kind), QString::fromLatin1(kObjectNames[int(kind)]), board), mKind(kind)
{
}

bool ArrowTool::canStartAt(const QString &role) const
{
    if (role.isEmpty() || !board()->plan())
        return false;
    switch (mKind) {
    case Kind::Pass:
    case Kind::Dribble:
    case Kind::Goalshot:
        // Only the ball carrier passes, dribbles and shoots.
        return role == board()->ballHolder();
    case Kind::Move:
    case Kind::PassLineFree:
    case Kind::Free:
        return true;
    }
    return false;
}

QCursor ArrowTool::cursor() const
{
    return mRefusal.isEmpty() ? Qt::PointingHandCursor : Qt::ForbiddenCursor;
}

void ArrowTool::updateRefusal(const CanvasMouseEvent &event)
{
    QString reason;
    const QString role = board()->roleAt(event.field);
    const bool byCarrier = mKind == Kind::Pass || mKind == Kind::Dribble || mKind == Kind::Goalshot;
    if (mSource.isEmpty() && byCarrier && !role.isEmpty() && !canStartAt(role)) {
        const QString holder = board()->ballHolder();
        reason = holder.isEmpty()
                     ? tr("%1 does not hold the ball: place a ball carrier first.").arg(role)
                 : mKind == Kind::Pass ? tr("%1 does not hold the ball: only %2 can pass "
                                            "here.")
                                             .arg(role, holder)
                 : mKind == Kind::Dribble ? tr("%1 does not hold the ball: only %2 can "
                                               "dribble here.")
                                                .arg(role, holder)
                                          : tr("%1 does not hold the ball: only %2 can "
                                               "shoot here.")
                                                .arg(role, holder);
    }
    if (reason == mRefusal)
        return;
    mRefusal = reason;
    FieldCanvas *canvas = board()->canvas();
    if (board()->isActive() && board()->tool() == this)
        canvas->setCursor(cursor());
    if (reason.isEmpty())
        QToolTip::hideText();
    else
        QToolTip::showText(canvas->mapToGlobal(event.widgetPos.toPoint()), reason, canvas);
}

void ArrowTool::mousePressed(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    const QString role = board()->roleAt(event.field);
    mSource = canStartAt(role) ? role : QString();
    updateRefusal(event);
    mPointer = event.field;
    updateStatus();
    board()->refresh();
}

void ArrowTool::mouseMoved(const CanvasMouseEvent &event)
{
    mPointer = event.field;
    mHoverRole = board()->roleAt(event.field);
    mHoverRegion = event.region;
    updateRefusal(event);
    updateStatus();
    board()->refresh();
}

void ArrowTool::mouseReleased(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton || mSource.isEmpty())
        return;
    const QString source = mSource;
    mSource.clear();
    commit(source, event);
    updateStatus();
    board()->refresh();
}

void ArrowTool::dropAt(const CanvasMouseEvent &event)
{
    // Dropped from the palette: the ball carrier acts, or the role dropped on.
    const QString onRole = board()->roleAt(event.field);
    QString source;
    switch (mKind) {
    case Kind::Pass:
    case Kind::Dribble:
    case Kind::Goalshot:
    case Kind::PassLineFree:
        source = board()->ballHolder();
        break;
    case Kind::Free:
        source = onRole;
        break;
    case Kind::Move: {
        const ElementPath path = board()->manager()->currentPath();
        if (path.condition >= 0 && path.condition < int(board()->conditions().size()))
            source = assignedRole(board()->conditions()[path.condition]);
        break;
    }
    }
    if (!source.isEmpty())
        commit(source, event);
    board()->refresh();
}

bool ArrowTool::commit(const QString &source, const CanvasMouseEvent &event)
{
    const QString target = board()->roleAt(event.field);
    const BoardPage page = board()->page();
    const Plan *plan = board()->plan();
    if (!plan || page.step >= int(plan->steps.size()))
        return false;
    auto addAction = [&](const Action &action) {
        const int index = int(plan->steps[page.step].actions.size());
        board()->push(new AddAction(board()->document(), page, action));
        board()->select(page.actionPath(index));
        return true;
    };
    auto addCondition = [&](const Condition &condition) {
        const int index = int(board()->conditions().size());
        board()->push(new AddCondition(board()->document(), page, condition));
        board()->select(page.conditionPath(index));
        return true;
    };
    switch (mKind) {
    case Kind::Pass:
        if (target.isEmpty() || target == source)
            return false;
        return addAction(PassAction{source, target});
    case Kind::PassLineFree:
        if (target.isEmpty() || target == source)
            return false;
        return addCondition(PassLineFreeCondition{source, target});
    case Kind::Dribble:
        if (event.region == 0)
            return false;
        return addAction(DribbleAction{source, event.region});
    case Kind::Move:
        if (event.region == 0)
            return false;
        return addAction(MoveAction{source, event.region});
    case Kind::Goalshot:
        return addAction(GoalshotAction{source});
    case Kind::Free:
        return addCondition(FreeCondition{source});
    }
    return false;
}

void ArrowTool::cancel()
{
    mSource.clear();
    mRefusal.clear();
    updateStatus();
}

void ArrowTool::decorate(FieldScene &scene) const
{
    if (mSource.isEmpty()) {
        if (canStartAt(mHoverRole))
            hoverRole(scene, mHoverRole);
        return;
    }
    hoverRole(scene, mSource);
    const auto from = board()->rolePosition(mSource);
    if (!from || isClick())
        return;
    SceneArrow preview;
    preview.hovered = true;
    preview.from = *from;
    if (needsRoleTarget()) {
        preview.kind = ArrowKind::Pass;
        const auto to = mHoverRole != mSource ? board()->rolePosition(mHoverRole) : std::nullopt;
        preview.to = to ? *to : mPointer;
        if (to)
            hoverRole(scene, mHoverRole);
    } else {
        preview.kind = mKind == Kind::Dribble ? ArrowKind::Dribble : ArrowKind::Move;
        preview.to = mHoverRegion ? board()->field().regionCenter(mHoverRegion) : mPointer;
        hoverCell(scene, mHoverRegion);
    }
    scene.arrows.push_back(preview);
}

void ArrowTool::updateStatus()
{
    if (!board()->plan())
        return setStatusText(tr("Select a plan to draw on it."));
    if (!mRefusal.isEmpty())
        return setStatusText(mRefusal);
    const QString holder = board()->ballHolder();
    if (!mSource.isEmpty()) {
        switch (mKind) {
        case Kind::Pass:
        case Kind::PassLineFree:
            return setStatusText(!mHoverRole.isEmpty() && mHoverRole != mSource
                                     ? tr("Release on %1: %2 from %3 to %1.")
                                           .arg(mHoverRole, toolName(mKind).toLower(), mSource)
                                     : tr("Drag onto the receiving role; Esc cancels."));
        case Kind::Dribble:
        case Kind::Move:
            return setStatusText(
                tr("Release in region %1: %2 %3 there.")
                    .arg(mHoverRegion)
                    .arg(mSource, mKind == Kind::Dribble ? tr("dribbles") : tr("moves")));
        case Kind::Goalshot:
        case Kind::Free:
            return setStatusText(tr("Release to add it."));
        }
    }
    switch (mKind) {
    case Kind::Pass:
        return setStatusText(
            holder.isEmpty() ? tr("Place a ball carrier first: passes start at the ball.")
                             : tr("Drag from ball carrier %1 to a teammate to pass.").arg(holder));
    case Kind::Dribble:
        return setStatusText(
            holder.isEmpty()
                ? tr("Place a ball carrier first: dribbles start at the ball.")
                : tr("Drag from ball carrier %1 to a region to dribble there.").arg(holder));
    case Kind::Goalshot:
        return setStatusText(holder.isEmpty()
                                 ? tr("Place a ball carrier first.")
                                 : tr("Click ball carrier %1 to shoot at goal.").arg(holder));
    case Kind::Move:
        return setStatusText(tr("Drag a role to a region: it moves there."));
    case Kind::PassLineFree:
        return setStatusText(
            tr("Drag from one role to another: the pass line between them must be free."));
    case Kind::Free:
        return setStatusText(tr("Click a role: no opponent may be near it."));
    }
}

} // namespace sc
