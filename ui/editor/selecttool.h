// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/planbase.h"
#include "ui/editor/abstracttool.h"

#include <optional>
#include <set>

namespace sc {

/// Select and move: click a role, a zone or an arrow to select it (Shift
/// adds), drag selected roles and zones by whole regions (one undo step per
/// drag), drag on empty board for a rubber band.
class SelectTool : public AbstractTool
{
    Q_OBJECT
public:
    explicit SelectTool(BoardController *board);

    void mousePressed(const CanvasMouseEvent &event) override;
    void mouseMoved(const CanvasMouseEvent &event) override;
    void mouseReleased(const CanvasMouseEvent &event) override;
    void mouseDoubleClicked(const CanvasMouseEvent &event) override { Q_UNUSED(event); }
    void cancel() override;
    void decorate(FieldScene &scene) const override;
    void activate() override;
    /// Delete or Backspace removes what is selected, as one undo step.
    bool keyPressed(QKeyEvent *event) override;

    /// The page conditions selected on the board.
    const std::set<int> &selection() const { return mSelection; }

private:
    enum class Mode
    {
        Idle,
        Moving,
        RubberBand
    };
    void updateStatus();
    void deleteSelection();
    /// The page condition under the pointer: a role's assignment or a zone.
    int conditionAt(const CanvasMouseEvent &event) const;

    Mode mMode = Mode::Idle;
    std::set<int> mSelection;
    int mPressRegion = 0;
    Vec2 mPressPoint = Vec2::Zero();
    Vec2 mPointer = Vec2::Zero();
    std::optional<Plan> mDragStart;
    int mMergeKey = 0;
    QString mHoverRole;
    int mHoverRegion = 0;
};

} // namespace sc
