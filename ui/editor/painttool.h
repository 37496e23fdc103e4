// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/regionset.h"
#include "ui/editor/abstracttool.h"

namespace sc {

/// Paints the region set of the selected condition (a role's regions or a
/// head-count zone): click and drag over cells to add them, start on a cell
/// of the set to remove instead, Ctrl always removes, Shift drags a
/// rectangle. One stroke is one undo step; the set never becomes empty.
class PaintRegionsTool : public AbstractTool
{
    Q_OBJECT
public:
    explicit PaintRegionsTool(BoardController *board);

    void mousePressed(const CanvasMouseEvent &event) override;
    void mouseMoved(const CanvasMouseEvent &event) override;
    void mouseReleased(const CanvasMouseEvent &event) override;
    void mouseDoubleClicked(const CanvasMouseEvent &event) override { Q_UNUSED(event); }
    void activate() override { updateStatus(); }
    void cancel() override;
    void decorate(FieldScene &scene) const override;
    QCursor cursor() const override { return Qt::CrossCursor; }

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
    void updateStatus();

    Mode mMode = Mode::Idle;
    bool mRectangle = false;
    int mStart = 0;
    int mHover = 0;
    RegionSet mBefore;
    int mMergeKey = 0;
};

} // namespace sc
