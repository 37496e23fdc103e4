// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/roleelementtool.h"

#include "ui/canvas/fieldcanvas.h"
#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/plancommands.h"
#include "ui/editor/plan/boardcontroller.h"

#include <QToolTip>

namespace sc {

namespace {

ToolInfo toolInfo(const RoleElementKind &kind)
{
    return {QString::fromLatin1(kind.objectName),
            roleElementText(kind.name),
            QKeySequence(QString::fromLatin1(kind.shortcut)),
            kind.iconText.toString(),
            roleElementText(kind.help),
            true};
}

} // namespace

RoleElementTool::RoleElementTool(const RoleElementKind &kind, BoardController *board)
    : AbstractTool(toolInfo(kind), board), mKind(kind)
{
}

bool RoleElementTool::canStartAt(const QString &role) const
{
    return !role.isEmpty() && board()->plan() && startRefusal(role).isEmpty();
}

QString RoleElementTool::startRefusal(const QString &role) const
{
    if (role.isEmpty() || !board()->plan() ||
        mKind.starter != RoleElementKind::Starter::BallCarrier)
        return {};
    const QString holder = board()->ballHolder();
    if (role == holder)
        return {};
    if (holder.isEmpty())
        return tr("%1 does not hold the ball: place a ball carrier first.").arg(role);
    return roleElementText(mKind.notCarrierRefusal).arg(role, holder);
}

QCursor RoleElementTool::cursor() const
{
    return mRefusal.isEmpty() ? Qt::PointingHandCursor : Qt::ForbiddenCursor;
}

QString RoleElementTool::hoverRefusal(const CanvasMouseEvent &event) const
{
    if (mSource.isEmpty())
        return startRefusal(board()->roleAt(event.field));
    return gestureRefusal(event);
}

void RoleElementTool::setRefusal(const QString &reason, const CanvasMouseEvent &event)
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

void RoleElementTool::mousePressed(const CanvasMouseEvent &event)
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

void RoleElementTool::mouseMoved(const CanvasMouseEvent &event)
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

void RoleElementTool::mouseReleased(const CanvasMouseEvent &event)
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

QString RoleElementTool::dropSource(const CanvasMouseEvent &event) const
{
    switch (mKind.dropSource) {
    case RoleElementKind::DropSource::BallCarrier:
        return board()->ballHolder();
    case RoleElementKind::DropSource::RoleDroppedOn:
        return board()->roleAt(event.field);
    case RoleElementKind::DropSource::SelectedRole: {
        const ElementPath path = board()->manager()->currentPath();
        if (path.condition >= 0 && path.condition < int(board()->conditions().size()))
            return assignedRole(board()->conditions()[path.condition]);
        return {};
    }
    }
    return {};
}

void RoleElementTool::dropAt(const CanvasMouseEvent &event)
{
    if (const QString source = dropSource(event); !source.isEmpty())
        commit(source, event);
    updateStatus();
    board()->refresh();
}

bool RoleElementTool::commit(const QString &source, const CanvasMouseEvent &event)
{
    const BoardPage page = board()->page();
    const Plan *plan = board()->plan();
    if (!plan || page.step >= int(plan->steps.size()))
        return false;
    if (const QString reason = endRefusal(source, event); !reason.isEmpty()) {
        mRefusedRelease = event.region;
        setRefusal(reason, event);
        return false;
    }
    const RoleElement element = mKind.build({source, board()->roleAt(event.field), event.region});
    if (const Action *action = std::get_if<Action>(&element)) {
        const int index = int(plan->steps[page.step].actions.size());
        board()->push(new AddAction(board()->document(), page, *action));
        board()->select(page.actionPath(index));
    } else {
        const int index = int(board()->conditions().size());
        board()->push(new AddCondition(board()->document(), page, std::get<Condition>(element)));
        board()->select(page.conditionPath(index));
    }
    return true;
}

void RoleElementTool::hoverLeft()
{
    mRefusedRelease = -1;
    setRefusal({}, {});
    updateStatus();
    AbstractTool::hoverLeft();
}

void RoleElementTool::cancel()
{
    mSource.clear();
    mRefusal.clear();
    mRefusedRelease = -1;
    QToolTip::hideText();
    updateStatus();
}

void RoleElementTool::decorate(FieldScene &scene) const
{
    if (mSource.isEmpty()) {
        if (canStartAt(mHoverRole))
            hoverRole(scene, mHoverRole);
        return;
    }
    hoverRole(scene, mSource);
    decorateGesture(scene);
}

void RoleElementTool::updateStatus()
{
    if (!board()->plan())
        return setStatusText(tr("Select a plan to draw on it."));
    if (!mRefusal.isEmpty())
        return setStatusText(mRefusal);
    if (!mSource.isEmpty())
        return setStatusText(gestureStatus());
    if (mKind.starter != RoleElementKind::Starter::BallCarrier)
        return setStatusText(roleElementText(mKind.idleStatus));
    const QString holder = board()->ballHolder();
    setStatusText(holder.isEmpty() ? roleElementText(mKind.noCarrierStatus)
                                   : roleElementText(mKind.idleStatus).arg(holder));
}

} // namespace sc
