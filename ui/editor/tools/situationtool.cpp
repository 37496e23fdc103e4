// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/situationtool.h"

#include "ui/canvas/fieldcanvas.h"
#include "ui/editor/documents/situationcommands.h"
#include "ui/editor/situation/situationcontroller.h"
#include "ui/render/scene/renderstyle.h"
#include "ui/render/scene/situationscene.h"

#include <QKeyEvent>

#include <algorithm>

namespace sc {

namespace {
QString robotName(const RobotRef &robot)
{
    return robot.team == Team::Own ? SituationTool::tr("Robot %1").arg(robot.id)
                                   : SituationTool::tr("Opponent %1").arg(robot.id);
}
} // namespace

SituationTool::SituationTool(SituationController *controller)
    : QObject(controller), mController(controller)
{
    setObjectName(QStringLiteral("situationTool"));
    connect(controller, &SituationController::situationChanged, this, [this] {
        // A robot removed by undo is no longer hovered or selected.
        SituationDocument *document = mController->document();
        auto gone = [document](const std::optional<RobotRef> &r) {
            return r && (!document || !document->robot(r->team, r->id));
        };
        if (gone(mSelection))
            mSelection.reset();
        if (gone(mHover))
            mHover.reset();
        updateStatus();
    });
    updateStatus();
}

void SituationTool::setPlacing(Placing placing)
{
    if (placing == mPlacing)
        return;
    mPlacing = placing;
    updateStatus();
    mController->refresh();
    emit placingChanged(placing);
}

Vec2 SituationTool::clamped(const Vec2 &p) const
{
    const Field f = mController->field();
    return {std::clamp(p.x(), -f.length / 2, f.length / 2),
            std::clamp(p.y(), -f.width / 2, f.width / 2)};
}

void SituationTool::placeAt(Placing placing, const Vec2 &field)
{
    SituationDocument *document = mController->document();
    if (!document || placing == Placing::Nothing)
        return;
    const Vec2 at = clamped(field);
    if (placing == Placing::Ball) {
        mController->push(new MoveBall(document, at));
        return;
    }
    const Team team = placing == Placing::OwnRobot ? Team::Own : Team::Opponent;
    const Robot robot{document->lowestFreeId(team), at, 0};
    mController->push(new AddRobot(document, team, robot));
    setSelection(RobotRef{team, robot.id});
}

void SituationTool::setSelection(std::optional<RobotRef> robot)
{
    mSelection = robot;
    updateStatus();
    mController->refresh();
}

void SituationTool::deleteRobot(const RobotRef &robot)
{
    SituationDocument *document = mController->document();
    if (!document || !document->robot(robot.team, robot.id))
        return;
    mController->push(new RemoveRobot(document, robot.team, robot.id));
}

void SituationTool::toggleBallCarrier(const RobotRef &robot)
{
    SituationDocument *document = mController->document();
    if (!document || robot.team != Team::Own || !document->robot(Team::Own, robot.id))
        return;
    const bool explicitNow = document->situation().ballCarrierId == robot.id;
    mController->push(
        new SetBallCarrier(document, explicitNow ? std::nullopt : std::optional<int>(robot.id)));
}

void SituationTool::mousePressed(const CanvasMouseEvent &event)
{
    SituationDocument *document = mController->document();
    if (!document)
        return;
    const std::optional<RobotRef> hit = mController->robotAt(event.field);
    if (event.button == Qt::RightButton) {
        setSelection(hit);
        emit contextMenuRequested(mController->canvas()->mapToGlobal(event.widgetPos.toPoint()));
        return;
    }
    if (event.button != Qt::LeftButton)
        return;
    mMergeKey = MoveRobot::newMergeKey();
    // What is drawn may be an animation frame: drag only what the document has.
    const Robot *robot = hit ? document->robot(hit->team, hit->id) : nullptr;
    if (mController->isOnBall(event.field) && document->situation().ball &&
        mPlacing != Placing::Ball) {
        mDrag = Drag::Ball;
        mDragStart = *document->situation().ball;
        mGrabOffset = mDragStart - event.field;
    } else if (robot) {
        mDrag = Drag::Robot;
        mDragged = *hit;
        mDragStart = robot->position;
        mGrabOffset = mDragStart - event.field;
        const int carrier = document->situation().ballCarrierIndex();
        mCarryBall = hit->team == Team::Own && carrier >= 0 &&
                     document->situation().own[std::size_t(carrier)].id == hit->id;
        setSelection(hit);
    } else if (mPlacing != Placing::Nothing) {
        placeAt(mPlacing, event.field);
    } else {
        setSelection(std::nullopt);
    }
    updateStatus();
    mController->refresh();
}

void SituationTool::moveDragged(const Vec2 &to)
{
    SituationDocument *document = mController->document();
    if (!document)
        return;
    if (mDrag == Drag::Ball)
        mController->push(new MoveBall(document, to, mMergeKey));
    else if (mDrag == Drag::Robot)
        mController->push(
            new MoveRobot(document, mDragged.team, mDragged.id, to, mCarryBall, mMergeKey));
}

void SituationTool::mouseMoved(const CanvasMouseEvent &event)
{
    mPointer = event.field;
    mRegion = event.region;
    if (mDrag != Drag::None && (event.buttons & Qt::LeftButton)) {
        moveDragged(clamped(event.field + mGrabOffset));
    } else {
        mHover = mController->robotAt(event.field);
        mHoverBall = mController->isOnBall(event.field);
    }
    updateStatus();
    mController->refresh();
}

void SituationTool::mouseReleased(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    mDrag = Drag::None;
    mHover = mController->robotAt(event.field);
    mHoverBall = mController->isOnBall(event.field);
    updateStatus();
    mController->refresh();
}

void SituationTool::mouseDoubleClicked(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    if (const std::optional<RobotRef> hit = mController->robotAt(event.field))
        toggleBallCarrier(*hit);
}

bool SituationTool::keyPressed(QKeyEvent *event)
{
    switch (event->key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        if (const std::optional<RobotRef> robot = target())
            deleteRobot(*robot);
        return true;
    case Qt::Key_Escape:
        if (mDrag == Drag::None)
            setPlacing(Placing::Nothing);
        cancel();
        mController->refresh();
        return true;
    default:
        return false;
    }
}

void SituationTool::hoverLeft()
{
    mHover.reset();
    mHoverBall = false;
    mPointer.reset();
    updateStatus();
    mController->refresh();
}

void SituationTool::cancel()
{
    // Back where the drag found it, merged into the drag: nothing left to undo.
    if (mDrag != Drag::None)
        moveDragged(mDragStart);
    mDrag = Drag::None;
    updateStatus();
}

void SituationTool::decorate(FieldScene &scene) const
{
    const auto is = [](const SceneRobot &r, const std::optional<RobotRef> &ref) {
        return ref && !r.ghost && r.id == ref->id &&
               (r.team == SceneTeam::Own) == (ref->team == Team::Own);
    };
    for (SceneRobot &robot : scene.robots) {
        robot.selected = robot.selected || is(robot, mSelection);
        robot.hovered = robot.hovered || (mDrag == Drag::None && is(robot, mHover));
    }
    if (mHoverBall && !mHover && scene.ball && mDrag == Drag::None)
        scene.circles.push_back({*scene.ball, scene.ballRadius * 2, style::kBall, true});
    scene.hoverCell = mRegion;
    if (mPlacing == Placing::Nothing || !mPointer || mHover || mDrag != Drag::None)
        return;
    if (mPlacing == Placing::Ball) {
        scene.circles.push_back({clamped(*mPointer), scene.ballRadius, style::kBall, true});
        return;
    }
    SceneRobot ghost;
    ghost.team = mPlacing == Placing::OwnRobot ? SceneTeam::Own : SceneTeam::Opponent;
    ghost.position = clamped(*mPointer);
    ghost.ghost = true;
    scene.robots.push_back(ghost);
}

void SituationTool::updateStatus()
{
    SituationDocument *document = mController->document();
    QString text;
    if (!document) {
        text = tr("No situation: File \u25b8 New situation or Open situation\u2026");
    } else if (mDrag == Drag::Robot) {
        text = tr("Release to drop %1; Esc puts it back.").arg(robotName(mDragged));
    } else if (mDrag == Drag::Ball) {
        text = tr("Release to drop the ball; Esc puts it back.");
    } else if (mHoverBall && !mHover) {
        text = tr("The ball: drag to move it.");
    } else if (mHover && mHover->team == Team::Own) {
        text = tr("%1: drag to move it; double-click gives it the ball (again: the automatic "
                  "rule); Delete removes it; right-click for more.")
                   .arg(robotName(*mHover));
    } else if (mHover) {
        text = tr("%1: drag to move it; Delete removes it.").arg(robotName(*mHover));
    } else if (mPlacing == Placing::OwnRobot || mPlacing == Placing::Opponent) {
        const Team team = mPlacing == Placing::OwnRobot ? Team::Own : Team::Opponent;
        text = tr("Click the field to add %1; Esc stops adding.")
                   .arg(robotName(RobotRef{team, document->lowestFreeId(team)}).toLower());
    } else if (mPlacing == Placing::Ball) {
        text = tr("Click the field to put the ball there; Esc stops.");
    } else {
        QString carrier = ballCarrierText(document->situation());
        carrier[0] = carrier[0].toUpper();
        text = tr("Drag robots and the ball; add robots from the palette. %1.").arg(carrier);
    }
    if (target() != mLastTarget) {
        mLastTarget = target();
        emit targetChanged();
    }
    if (text == mStatusText)
        return;
    mStatusText = text;
    emit statusTextChanged(text);
}

} // namespace sc
