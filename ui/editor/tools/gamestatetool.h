// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/tools/abstracttool.h"

namespace sc {

/// Makes the shown variant a set play: a click on the board adds a
/// `gamestate` condition (our direct free kick to start with) or, when the
/// variant has one, selects it, so that the Inspector edits its states. A
/// game state has no place on the field, so any click will do; steps have
/// none (the validator's rule), so the tool only works on a variant's page.
class GameStateTool : public AbstractTool
{
    Q_OBJECT
public:
    explicit GameStateTool(BoardController *board);

    void mousePressed(const CanvasMouseEvent &event) override;
    void activate() override { updateStatus(); }
    QCursor cursor() const override { return Qt::PointingHandCursor; }

    /// The variant's gamestate condition, -1 if none (or not a variant page).
    int gameStateIndex() const;

private:
    void updateStatus() override;
};

} // namespace sc
