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

struct KindInfo
{
    const char *objectName;
    const char *shortcut;
    const char16_t *iconText;
    const char *help;
};

const KindInfo kKindInfo[] = {
    {"passTool", "S", u"\u2192",
     QT_TRANSLATE_NOOP("sc::ArrowTool", "Drag from the ball carrier to a teammate")},
    {"dribbleTool", "D", u"\u219d",
     QT_TRANSLATE_NOOP("sc::ArrowTool", "Drag from the ball carrier to a region")},
    {"moveTool", "M", u"\u21e2",
     QT_TRANSLATE_NOOP("sc::ArrowTool", "Drag a role to the region it runs to")},
    {"goalshotTool", "G", u"\u21a0",
     QT_TRANSLATE_NOOP("sc::ArrowTool", "Click the ball carrier to shoot")},
    {"passLineFreeTool", "L", u"\u2550",
     QT_TRANSLATE_NOOP("sc::ArrowTool", "Drag between two roles: the pass line must be free")},
    {"freeTool", "F", u"\u25cc",
     QT_TRANSLATE_NOOP("sc::ArrowTool", "Click a role: no opponent may be near it")},
};

ToolInfo arrowInfo(ArrowTool::Kind kind)
{
    const KindInfo &info = kKindInfo[int(kind)];
    return {QString::fromLatin1(info.objectName),
            toolName(kind),
            QKeySequence(QString::fromLatin1(info.shortcut)),
            QString::fromUtf16(info.iconText),
            ArrowTool::tr(info.help),
            true};
}

} // namespace

ArrowTool::ArrowTool(Kind kind, BoardController *board)
    : AbstractTool(arrowInfo(kind), board), mKind(kind)
{
}

bool ArrowTool::byCarrier() const
{
    return mKind == Kind::Pass || mKind == Kind::Dribble || mKind == Kind::Goalshot;
}

bool ArrowTool::canStartAt(const QString &role) const
{
    return !role.isEmpty() && board()->plan() && startRefusal(role).isEmpty();
}

QString ArrowTool::startRefusal(const QString &role) const
{
    if (role.isEmpty() || !board()->plan() || !byCarrier())
        return {};
    // Only the ball carrier passes, dribbles and shoots.
    const QString holder = board()->ballHolder();
    if (role == holder)
        return {};
    if (holder.isEmpty())
        return tr("%1 does not hold the ball: place a ball carrier first.").arg(role);
    switch (mKind) {
    case Kind::Pass:
        return tr("%1 does not hold the ball: only %2 can pass here.").arg(role, holder);
    case Kind::Dribble:
        return tr("%1 does not hold the ball: only %2 can dribble here.").arg(role, holder);
    default:
        return tr("%1 does not hold the ball: only %2 can shoot here.").arg(role, holder);
    }
}

QString ArrowTool::endRefusal(const QString &source, const CanvasMouseEvent &event) const
{
    const QString target = board()->roleAt(event.field);
    switch (mKind) {
    case Kind::Pass:
        if (target.isEmpty())
            return tr("A pass ends on a teammate: release on a role.");
        if (target == source)
            return tr("%1 cannot pass to itself: release on a teammate.").arg(source);
        return {};
    case Kind::PassLineFree:
        if (target.isEmpty())
            return tr("A pass line ends on a teammate: release on a role.");
        if (target == source)
            return tr("A pass line joins two roles: release on a teammate of %1.").arg(source);
        return {};
    case Kind::Dribble:
    case Kind::Move:
        if (event.region == 0)
            return tr("%1 ends in a region: release on the field.").arg(toolName(mKind));
        return {};
    case Kind::Goalshot:
    case Kind::Free:
        return {};
    }
    return {};
}

QCursor ArrowTool::cursor() const
{
    return mRefusal.isEmpty() ? Qt::PointingHandCursor : Qt::ForbiddenCursor;
}

QString ArrowTool::hoverRefusal(const CanvasMouseEvent &event) const
{
    if (mSource.isEmpty())
        return startRefusal(board()->roleAt(event.field));
    // A pass on its way to the receiver crosses open field: not refused yet.
    if (needsRoleTarget() && board()->roleAt(event.field).isEmpty())
        return {};
    return endRefusal(mSource, event);
}

void ArrowTool::setRefusal(const QString &reason, const CanvasMouseEvent &event)
{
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
    mRefusedRelease = -1;
    setRefusal(hoverRefusal(event), event);
    mPointer = event.field;
    updateStatus();
    board()->refresh();
}

void ArrowTool::mouseMoved(const CanvasMouseEvent &event)
{
    mPointer = event.field;
    mHoverRole = board()->roleAt(event.field);
    mHoverRegion = event.region;
    // A refused release keeps its reason while the pointer stays in its cell.
    if (mRefusedRelease != event.region) {
        mRefusedRelease = -1;
        setRefusal(hoverRefusal(event), event);
    }
    updateStatus();
    board()->refresh();
}

void ArrowTool::mouseReleased(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton || mSource.isEmpty())
        return;
    const QString source = mSource;
    mSource.clear();
    setRefusal({}, event);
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
    updateStatus();
    board()->refresh();
}

bool ArrowTool::commit(const QString &source, const CanvasMouseEvent &event)
{
    const QString target = board()->roleAt(event.field);
    const BoardPage page = board()->page();
    const Plan *plan = board()->plan();
    if (!plan || page.step >= int(plan->steps.size()))
        return false;
    if (const QString reason = endRefusal(source, event); !reason.isEmpty()) {
        mRefusedRelease = event.region;
        setRefusal(reason, event);
        return false;
    }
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
        return addAction(PassAction{source, target});
    case Kind::PassLineFree:
        return addCondition(PassLineFreeCondition{source, target});
    case Kind::Dribble:
        return addAction(DribbleAction{source, event.region});
    case Kind::Move:
        return addAction(MoveAction{source, event.region});
    case Kind::Goalshot:
        return addAction(GoalshotAction{source});
    case Kind::Free:
        return addCondition(FreeCondition{source});
    }
    return false;
}

void ArrowTool::hoverLeft()
{
    mRefusedRelease = -1;
    setRefusal({}, {});
    updateStatus();
    AbstractTool::hoverLeft();
}

void ArrowTool::cancel()
{
    mSource.clear();
    mRefusal.clear();
    mRefusedRelease = -1;
    QToolTip::hideText();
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
