// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/deletetool.h"

#include "ui/editor/documents/plancommands.h"
#include "ui/editor/plan/boardcontroller.h"
#include "ui/editor/plan/elementtext.h"
#include "ui/editor/plan/planedit.h"

namespace sc {

DeleteTool::DeleteTool(BoardController *board)
    : AbstractTool({QStringLiteral("deleteTool"), tr("Delete"), QKeySequence(Qt::Key_X),
                    QStringLiteral("\u2715"), tr("Click what to delete")},
                   board)
{
}

void DeleteTool::mousePressed(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton || !board()->plan())
        return;
    const BoardPage page = board()->page();
    // Roles first, then arrows, then zones: the topmost drawn thing wins.
    if (const QString role = board()->roleAt(event.field); !role.isEmpty())
        board()->push(new RemoveRole(board()->document(), page, role));
    else if (const int action = board()->actionAt(event.field); action >= 0)
        board()->push(new RemoveAction(board()->document(), page.actionPath(action)));
    else if (const int zone = board()->zoneAt(event.region); zone >= 0)
        board()->push(new RemoveCondition(board()->document(), page.conditionPath(zone)));
    mouseMoved(event);
}

void DeleteTool::mouseMoved(const CanvasMouseEvent &event)
{
    mHoverRole = board()->roleAt(event.field);
    mHoverAction = mHoverRole.isEmpty() ? board()->actionAt(event.field) : -1;
    mHoverZone = mHoverRole.isEmpty() && mHoverAction < 0 ? board()->zoneAt(event.region) : -1;
    updateStatus();
    board()->refresh();
}

void DeleteTool::decorate(FieldScene &scene) const
{
    hoverRole(scene, mHoverRole);
    if (mHoverZone >= 0 && mHoverZone < int(board()->conditions().size())) {
        const RegionSet *regions = planedit::regionsOf(board()->conditions()[mHoverZone]);
        for (SceneRegionShade &shade : scene.regions)
            if (regions && shade.role.isEmpty() && shade.regions == *regions)
                shade.hovered = true;
    }
    if (mHoverAction >= 0 && board()->plan()) {
        // The arrows of a step are drawn in the order of its actions.
        int seen = -1;
        for (SceneArrow &arrow : scene.arrows)
            if (!arrow.dimmed && ++seen == mHoverAction)
                arrow.hovered = true;
    }
}

void DeleteTool::updateStatus()
{
    const Plan *plan = board()->plan();
    if (!plan)
        return setStatusText(tr("Select a plan to delete from it."));
    if (!mHoverRole.isEmpty() && !planedit::pageNamesRole(*plan, board()->page(), mHoverRole))
        return setStatusText(tr("Step %1 does not name role %2: it stands where the earlier "
                                "steps left it. Delete it in the step that places it.")
                                 .arg(board()->page().step + 1)
                                 .arg(mHoverRole));
    if (!mHoverRole.isEmpty())
        return setStatusText(tr("Click to delete role %1 from step %2, with what names it there.")
                                 .arg(mHoverRole)
                                 .arg(board()->page().step + 1));
    if (mHoverAction >= 0)
        return setStatusText(
            tr("Click to delete \u201c%1\u201d.")
                .arg(describeAction(plan->steps[board()->page().step].actions[mHoverAction])));
    if (mHoverZone >= 0)
        return setStatusText(
            tr("Click to delete %1.").arg(describeCondition(board()->conditions()[mHoverZone])));
    setStatusText(tr("Click a role, an arrow or a zone to delete it."));
}

} // namespace sc
