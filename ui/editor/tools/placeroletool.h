// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/tools/abstracttool.h"

namespace sc {

/// Places the ball carrier or a player role in the clicked region. A page
/// has one ball carrier: placing it again moves it. The role placed is the
/// one chosen with setRole(), or a new letter.
class PlaceRoleTool : public AbstractTool
{
    Q_OBJECT
public:
    enum class Kind
    {
        BallCarrier,
        Player
    };
    PlaceRoleTool(Kind kind, BoardController *board);

    /// The role the next click places; empty = a new role (or, for the ball
    /// carrier on a later step, whoever holds the ball then).
    void setRole(const QString &role) { mRole = role; }
    QString role() const { return mRole; }

    void mousePressed(const CanvasMouseEvent &event) override;
    void mouseMoved(const CanvasMouseEvent &event) override;
    void mouseReleased(const CanvasMouseEvent &event) override { Q_UNUSED(event); }
    void mouseDoubleClicked(const CanvasMouseEvent &event) override { Q_UNUSED(event); }
    void activate() override { updateStatus(); }
    void decorate(FieldScene &scene) const override;
    QCursor cursor() const override { return Qt::CrossCursor; }

    /// The role a click would place.
    QString roleToPlace() const;

private:
    void updateStatus() override;
    Kind mKind;
    QString mRole;
    int mHoverRegion = 0;
};

} // namespace sc
