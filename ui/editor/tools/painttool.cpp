// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/painttool.h"

#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/plancommands.h"
#include "ui/editor/plan/boardcontroller.h"
#include "ui/editor/plan/elementtext.h"
#include "ui/editor/plan/planedit.h"

#include "ui/canvas/fieldcanvas.h"

#include <QKeyEvent>
#include <QPainter>
#include <QPixmap>

namespace sc {

namespace {

bool removeModifiers(Qt::KeyboardModifiers modifiers)
{
    return modifiers & (Qt::AltModifier | Qt::ControlModifier);
}

// A crosshair with a plus or minus badge: the stroke's mode at the pointer.
QCursor markCursor(bool add)
{
    QPixmap pixmap(24, 24);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    for (const QColor &color : {QColor(Qt::black), QColor(Qt::white)}) {
        p.setPen(QPen(color, color == Qt::black ? 3 : 1));
        p.drawLine(8, 1, 8, 15);
        p.drawLine(1, 8, 15, 8);
    }
    p.setPen(Qt::NoPen);
    p.setBrush(add ? QColor(0x2e, 0x8b, 0x3e) : QColor(0xc0, 0x39, 0x2b));
    p.drawEllipse(QRectF(13, 13, 10, 10));
    p.setPen(QPen(Qt::white, 2));
    p.drawLine(QPointF(15.5, 18), QPointF(20.5, 18));
    if (add)
        p.drawLine(QPointF(18, 15.5), QPointF(18, 20.5));
    p.end();
    return QCursor(pixmap, 8, 8);
}

} // namespace

PaintRegionsTool::PaintRegionsTool(BoardController *board)
    : AbstractTool({QStringLiteral("paintTool"), tr("Paint regions"), QKeySequence(Qt::Key_R),
                    QStringLiteral("\u25a6"), tr("Paint the selected condition's regions")},
                   board)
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
    const bool right = event.button == Qt::RightButton;
    if ((event.button != Qt::LeftButton && !right) || mMode != Mode::Idle || !board()->plan() ||
        event.region == 0)
        return;
    setRemoveHeld(removeModifiers(event.modifiers));
    int index = target();
    if (index < 0) {
        if (right)
            return;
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
    mMode = right || mRemoveHeld ? Mode::Remove : Mode::Add;
    mButton = event.button;
    mStart = event.region;
    mHover = event.region;
    mMergeKey = EditPlan::newMergeKey();
    paint(event.region);
    board()->refresh();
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
    if (mMode == Mode::Idle)
        setRemoveHeld(removeModifiers(event.modifiers));
    if (event.region != mHover) {
        mHover = event.region;
        paint(event.region);
    }
    updateStatus();
    board()->refresh();
}

void PaintRegionsTool::mouseReleased(const CanvasMouseEvent &event)
{
    if (mMode == Mode::Idle || event.button != mButton)
        return;
    mMode = Mode::Idle;
    mButton = Qt::NoButton;
    mRectangle = false;
    setRemoveHeld(removeModifiers(event.modifiers));
    updateStatus();
    board()->refresh();
}

bool PaintRegionsTool::keyPressed(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Alt || event->key() == Qt::Key_Control) {
        setRemoveHeld(true);
        return true;
    }
    return AbstractTool::keyPressed(event);
}

bool PaintRegionsTool::keyReleased(QKeyEvent *event)
{
    if (event->key() != Qt::Key_Alt && event->key() != Qt::Key_Control)
        return false;
    // The release still reports the key's own modifier: only the other one counts.
    const Qt::KeyboardModifier released =
        event->key() == Qt::Key_Alt ? Qt::AltModifier : Qt::ControlModifier;
    setRemoveHeld(removeModifiers(event->modifiers() & ~released));
    return true;
}

bool PaintRegionsTool::removing() const
{
    return mMode == Mode::Idle ? mRemoveHeld : mMode == Mode::Remove;
}

QCursor PaintRegionsTool::cursor() const
{
    static const QCursor add = markCursor(true);
    static const QCursor remove = markCursor(false);
    return removing() ? remove : add;
}

void PaintRegionsTool::setRemoveHeld(bool held)
{
    if (held == mRemoveHeld)
        return;
    mRemoveHeld = held;
    if (board()->isActive() && board()->tool() == this)
        board()->canvas()->setCursor(cursor());
    updateStatus();
    board()->refresh();
}

void PaintRegionsTool::cancel()
{
    const int index = target();
    if (mMode != Mode::Idle && index >= 0 && !mBefore.isEmpty())
        board()->push(new SetRegions(board()->document(), board()->page().conditionPath(index),
                                     mBefore, mMergeKey));
    mMode = Mode::Idle;
    mButton = Qt::NoButton;
    updateStatus();
}

void PaintRegionsTool::decorate(FieldScene &scene) const
{
    hoverCell(scene, mHover);
    if (target() >= 0)
        scene.hoverCellMark = removing() ? SceneCellMark::Remove : SceneCellMark::Add;
}

void PaintRegionsTool::updateStatus()
{
    if (!board()->plan())
        return setStatusText(tr("Select a plan to paint regions on it."));
    const int index = target();
    if (index < 0)
        return setStatusText(tr("Click a role or zone to paint its regions."));
    // Quoted: the condition reads as a sentence ("A has the ball in 35").
    const QString what =
        QStringLiteral("\u201c%1\u201d").arg(describeCondition(board()->conditions()[index]));
    if (mMode == Mode::Add)
        return setStatusText(tr("Adding regions to %1; Esc undoes the stroke.").arg(what));
    if (mMode == Mode::Remove)
        return setStatusText(tr("Removing regions from %1; Esc undoes the stroke.").arg(what));
    if (mRemoveHeld)
        return setStatusText(
            tr("Click or drag to remove regions from %1 (Shift: rectangle).").arg(what));
    setStatusText(tr("Click or drag to add regions to %1 (Shift: rectangle; right button, Alt "
                     "or Ctrl: remove).")
                      .arg(what));
}

} // namespace sc
