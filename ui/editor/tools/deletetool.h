// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/tools/abstracttool.h"

namespace sc {

/// Deletes what is clicked: a role (with what names it on this step), an
/// action arrow or a head-count zone. Hover shows what a click would remove.
class DeleteTool : public AbstractTool
{
    Q_OBJECT
public:
    explicit DeleteTool(BoardController *board);

    void mousePressed(const CanvasMouseEvent &event) override;
    void mouseMoved(const CanvasMouseEvent &event) override;
    void mouseReleased(const CanvasMouseEvent &event) override { Q_UNUSED(event); }
    void mouseDoubleClicked(const CanvasMouseEvent &event) override { Q_UNUSED(event); }
    void activate() override { updateStatus(); }
    void decorate(FieldScene &scene) const override;
    QCursor cursor() const override { return Qt::ForbiddenCursor; }

private:
    void updateStatus() override;
    QString mHoverRole;
    int mHoverAction = -1;
    int mHoverZone = -1;
};

} // namespace sc
