// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/regionset.h"
#include "ui/editor/tools/abstracttool.h"

namespace sc {

/// Paints the region set of the selected condition (a role's regions or a
/// head-count zone): click and drag over cells to add them (wherever the
/// stroke starts), right button, Alt or Ctrl to remove, Shift drags a
/// rectangle. The cursor and the hover cell show the mode before the press.
/// One stroke is one undo step; the set never becomes empty.
class PaintRegionsTool : public AbstractTool
{
    Q_OBJECT
public:
    explicit PaintRegionsTool(BoardController *board);

    void mousePressed(const CanvasMouseEvent &event) override;
    void mouseMoved(const CanvasMouseEvent &event) override;
    void mouseReleased(const CanvasMouseEvent &event) override;
    void mouseDoubleClicked(const CanvasMouseEvent &event) override { Q_UNUSED(event); }
    bool keyPressed(QKeyEvent *event) override;
    bool keyReleased(QKeyEvent *event) override;
    void activate() override { updateStatus(); }
    void cancel() override;
    void decorate(FieldScene &scene) const override;
    QCursor cursor() const override;

private:
    enum class Mode
    {
        Idle,
        Add,
        Remove
    };
    /// The page condition being painted, -1 when none has regions.
    int target() const;
    void paint(int region);
    RegionSet strokeResult(int region) const;
    void updateStatus() override;
    /// What a press would do now; shown by the cursor and the hover cell.
    bool removing() const;
    void setRemoveHeld(bool held);

    Mode mMode = Mode::Idle;
    bool mRectangle = false;
    bool mRemoveHeld = false; ///< Alt or Ctrl held at the last event
    Qt::MouseButton mButton = Qt::NoButton;
    int mStart = 0;
    int mHover = 0;
    RegionSet mBefore;
    int mMergeKey = 0;
};

} // namespace sc
