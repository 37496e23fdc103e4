// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/painttool.h"

#include "ui/editor/boardcontroller.h"
#include "ui/editor/documentmanager.h"
#include "ui/editor/elementtext.h"
#include "ui/editor/plancommands.h"
#include "ui/editor/planedit.h"

namespace sc {

PaintRegionsTool::PaintRegionsTool(BoardController *board)
    : AbstractTool(tr("Paint regions"), QStringLiteral("paintTool"), board)
{
}

int PaintRegionsTool::target() const
{
    const ElementPath path = board()->manager()->currentPath();
    if (path.condition < 0 || BoardPage::of(path) != board()->page())
        return -1;
    const auto &conditions = board()->conditions();
    if (path.condition >= int(conditions.size()) ||
        !planedit::regionsOf(conditions[path.condition]))
        return -1;
    return path.condition;
}

void PaintRegionsTool::mousePressed(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton || !board()->plan() || event.region == 0)
        return;
    int index = target();
    if (index < 0) {
        // Nothing to paint yet: a click on a role or zone picks it.
        const QString role = board()->roleAt(event.field);
        int hit =
            role.isEmpty() ? board()->assignmentAt(event.region) : board()->assignmentOf(role);
        if (hit < 0)
            hit = board()->zoneAt(event.region);
        if (hit >= 0)
            board()->select(board()->page().conditionPath(hit));
        updateStatus();
        return;
    }
    mBefore = *planedit::regionsOf(board()->conditions()[index]);
    mRectangle = event.modifiers & Qt::ShiftModifier;
    const bool remove =
        (event.modifiers & Qt::ControlModifier) || (!mRectangle && mBefore.contains(event.region));
    mMode = remove ? Mode::Remove : Mode::Add;
    mStart = event.region;
    mHover = event.region;
    mMergeKey = EditPlan::newMergeKey();
    paint(event.region);
}

RegionSet PaintRegionsTool::strokeResult(int region) const
{
    const int index = target();
    RegionSet regions =
        index >= 0 ? *planedit::regionsOf(board()->conditions()[index]) : RegionSet{};
    const RegionSet touched =
        mRectangle ? planedit::rectangle(mStart, region) : RegionSet::single(region);
    if (mRectangle)
        regions = mBefore;
    for (int r : touched.toList()) {
        if (mMode == Mode::Add)
            regions.insert(r);
        else
            regions.remove(r);
    }
    return regions;
}

void PaintRegionsTool::paint(int region)
{
    const int index = target();
    if (index < 0 || region == 0 || mMode == Mode::Idle)
        return;
    const RegionSet regions = strokeResult(region);
    if (regions.isEmpty() || regions == *planedit::regionsOf(board()->conditions()[index]))
        return;
    board()->push(new SetRegions(board()->document(), board()->page().conditionPath(index), regions,
                                 mMergeKey));
}

void PaintRegionsTool::mouseMoved(const CanvasMouseEvent &event)
{
    if (event.region != mHover) {
        mHover = event.region;
        paint(event.region);
    }
    updateStatus();
    board()->refresh();
}

void PaintRegionsTool::mouseReleased(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    mMode = Mode::Idle;
    mRectangle = false;
    updateStatus();
}

void PaintRegionsTool::cancel()
{
    const int index = target();
    if (mMode != Mode::Idle && index >= 0 && !mBefore.isEmpty())
        board()->push(new SetRegions(board()->document(), board()->page().conditionPath(index),
                                     mBefore, mMergeKey));
    mMode = Mode::Idle;
    updateStatus();
}

void PaintRegionsTool::decorate(FieldScene &scene) const
{
    hoverCell(scene, mHover);
}

void PaintRegionsTool::updateStatus()
{
    const int index = target();
    if (index < 0)
        return setStatusText(tr("Click a role or zone to paint its regions."));
    const QString what = describeCondition(board()->conditions()[index]);
    if (mMode == Mode::Add)
        return setStatusText(tr("Adding regions to %1; Esc undoes the stroke.").arg(what));
    if (mMode == Mode::Remove)
        return setStatusText(tr("Removing regions from %1; Esc undoes the stroke.").arg(what));
    const RegionSet regions = *planedit::regionsOf(board()->conditions()[index]);
    if (mHover && regions.contains(mHover))
        return setStatusText(tr("Click or drag to remove region %1 from %2 (Shift: rectangle).")
                                 .arg(mHover)
                                 .arg(what));
    setStatusText(
        tr("Click or drag to add regions to %1 (Shift: rectangle, Ctrl: remove).").arg(what));
}

} // namespace sc
