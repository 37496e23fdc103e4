// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/tools/abstracttool.h"

namespace sc {

/// Draws an opponent or teammate head-count zone: click a region or drag a
/// rectangle of regions. Opponent zones start as "at most 1", teammate
/// zones as "at least 1"; the inspector edits the bounds.
class ZoneTool : public AbstractTool
{
    Q_OBJECT
public:
    enum class Kind
    {
        Opponents,
        Teammates
    };
    ZoneTool(Kind kind, BoardController *board);

    void mousePressed(const CanvasMouseEvent &event) override;
    void mouseMoved(const CanvasMouseEvent &event) override;
    void mouseReleased(const CanvasMouseEvent &event) override;
    void mouseDoubleClicked(const CanvasMouseEvent &event) override { Q_UNUSED(event); }
    void activate() override { updateStatus(); }
    void cancel() override;
    void decorate(FieldScene &scene) const override;
    QCursor cursor() const override { return Qt::CrossCursor; }

private:
    void updateStatus() override;
    Kind mKind;
    int mStart = 0;
    int mHover = 0;
};

} // namespace sc
