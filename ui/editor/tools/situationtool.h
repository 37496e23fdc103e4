// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/canvas/canvasinputhandler.h"
#include "ui/editor/documents/situationdocument.h"
#include "ui/render/scene/fieldscene.h"

#include <QObject>
#include <QPoint>

#include <optional>

namespace sc {

class SituationController;

/// The one tool of Situation mode: drag robots and the ball (one undo step
/// per drag, the document following every move), click the field to add
/// the robot the palette chose, Delete removes the robot under the pointer
/// (else the selected one), double-click makes an own robot the ball
/// carrier (again: back to the automatic rule), right-click asks for the
/// context menu. Robots dropped outside the field are clamped inside.
class SituationTool : public QObject, public CanvasInputHandler
{
    Q_OBJECT
public:
    /// What a click on empty field does.
    enum class Placing
    {
        Nothing,
        OwnRobot,
        Opponent,
        Ball
    };

    explicit SituationTool(SituationController *controller);

    QString statusText() const { return mStatusText; }
    Placing placing() const { return mPlacing; }
    /// Arms a click on empty field to add a robot (or put the ball).
    void setPlacing(Placing placing);
    /// Adds what @p placing names at @p field (clamped into the field).
    void placeAt(Placing placing, const Vec2 &field);

    std::optional<RobotRef> selection() const { return mSelection; }
    void setSelection(std::optional<RobotRef> robot);
    std::optional<RobotRef> hovered() const { return mHover; }
    /// The robot a Delete or a context action applies to: hovered, else selected.
    std::optional<RobotRef> target() const { return mHover ? mHover : mSelection; }

    void deleteRobot(const RobotRef &robot);
    /// Toggles @p robot (own) as explicit ball carrier.
    void toggleBallCarrier(const RobotRef &robot);

    void mousePressed(const CanvasMouseEvent &event) override;
    void mouseMoved(const CanvasMouseEvent &event) override;
    void mouseReleased(const CanvasMouseEvent &event) override;
    void mouseDoubleClicked(const CanvasMouseEvent &event) override;
    bool keyPressed(QKeyEvent *event) override;
    void hoverLeft() override;

    /// Drops the drag in progress, putting the robot back (Esc).
    void cancel();
    /// Hover, selection, the ball's hover ring and the robot about to be placed.
    void decorate(FieldScene &scene) const;

signals:
    void statusTextChanged(const QString &text);
    void placingChanged(sc::SituationTool::Placing placing);
    /// target() changed: another robot is hovered or selected, or none.
    void targetChanged();
    /// Right button on the canvas at @p globalPos; the selection is the robot there.
    void contextMenuRequested(const QPoint &globalPos);

private:
    enum class Drag
    {
        None,
        Robot,
        Ball
    };
    void updateStatus();
    Vec2 clamped(const Vec2 &p) const;
    void moveDragged(const Vec2 &to);

    SituationController *mController;
    QString mStatusText;
    Placing mPlacing = Placing::Nothing;
    Drag mDrag = Drag::None;
    RobotRef mDragged;
    Vec2 mDragStart = Vec2::Zero();
    Vec2 mGrabOffset = Vec2::Zero();
    bool mCarryBall = false;
    int mMergeKey = 0;
    std::optional<RobotRef> mSelection;
    std::optional<RobotRef> mHover;
    bool mHoverBall = false;
    std::optional<Vec2> mPointer;
    int mRegion = 0;
    std::optional<RobotRef> mLastTarget;
};

} // namespace sc
