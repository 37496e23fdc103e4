// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/zonetool.h"

#include "ui/editor/documents/plancommands.h"
#include "ui/editor/plan/boardcontroller.h"
#include "ui/editor/plan/planedit.h"

namespace sc {

namespace {

ToolInfo zoneInfo(ZoneTool::Kind kind)
{
    if (kind == ZoneTool::Kind::Opponents)
        return {QStringLiteral("opponentZoneTool"),
                ZoneTool::tr("Opponent zone"),
                QKeySequence(Qt::Key_O),
                QStringLiteral("\u25a8"),
                ZoneTool::tr("Count opponents in a zone"),
                true};
    return {QStringLiteral("teammateZoneTool"),
            ZoneTool::tr("Teammate zone"),
            QKeySequence(Qt::Key_T),
            QStringLiteral("\u25a7"),
            ZoneTool::tr("Count teammates in a zone"),
            true};
}

} // namespace

ZoneTool::ZoneTool(Kind kind, BoardController *board)
    : AbstractTool(zoneInfo(kind), board), mKind(kind)
{
}

void ZoneTool::mousePressed(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton || !board()->plan() || event.region == 0)
        return;
    mStart = event.region;
    mHover = event.region;
    updateStatus();
    board()->refresh();
}

void ZoneTool::mouseMoved(const CanvasMouseEvent &event)
{
    mHover = event.region;
    updateStatus();
    board()->refresh();
}

void ZoneTool::mouseReleased(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton || !mStart)
        return;
    const int end = event.region ? event.region : mHover;
    const RegionSet regions = planedit::rectangle(mStart, end);
    mStart = 0;
    Condition zone;
    if (mKind == Kind::Opponents) {
        OpponentsCondition c;
        c.regions = regions;
        c.max = 1;
        zone = c;
    } else {
        TeammatesCondition c;
        c.regions = regions;
        c.min = 1;
        zone = c;
    }
    const int index = int(board()->conditions().size());
    board()->push(new AddCondition(board()->document(), board()->page(), zone));
    board()->select(board()->page().conditionPath(index));
    updateStatus();
}

void ZoneTool::cancel()
{
    mStart = 0;
    updateStatus();
}

void ZoneTool::decorate(FieldScene &scene) const
{
    if (mStart && mHover) {
        SceneRegionShade shade;
        shade.regions = planedit::rectangle(mStart, mHover);
        shade.color =
            mKind == Kind::Opponents ? QColor(231, 76, 60, 110) : QColor(52, 152, 219, 110);
        shade.dashedOutline = true;
        shade.hovered = true;
        scene.regions.push_back(shade);
    } else {
        hoverCell(scene, mHover);
    }
}

void ZoneTool::updateStatus()
{
    if (!board()->plan())
        return setStatusText(tr("Select a plan to draw zones on it."));
    const QString who = mKind == Kind::Opponents ? tr("opponents") : tr("teammates");
    if (mStart)
        return setStatusText(tr("Release to count %1 in %2; Esc cancels.")
                                 .arg(who, planedit::rectangle(mStart, mHover).toString()));
    setStatusText(tr("Click a region or drag a rectangle to count %1 there.").arg(who));
}

} // namespace sc
