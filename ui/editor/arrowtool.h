// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/abstracttool.h"

namespace sc {

/// Draws what starts at a role: a pass (ball carrier to a teammate), a
/// dribble (ball carrier to a region), a move (any role to a region), a goal
/// shot (click the ball carrier), a pass line that must stay free (role to
/// role) and a free-space condition (click a role). Only what is valid can
/// be drawn: a pass starts at whoever holds the ball and ends on a role the
/// plan has.
class ArrowTool : public AbstractTool
{
    Q_OBJECT
public:
    enum class Kind
    {
        Pass,
        Dribble,
        Move,
        Goalshot,
        PassLineFree,
        Free
    };
    ArrowTool(Kind kind, BoardController *board);

    Kind kind() const { return mKind; }

    void mousePressed(const CanvasMouseEvent &event) override;
    void mouseMoved(const CanvasMouseEvent &event) override;
    void mouseReleased(const CanvasMouseEvent &event) override;
    void mouseDoubleClicked(const CanvasMouseEvent &event) override { Q_UNUSED(event); }
    void dropAt(const CanvasMouseEvent &event) override;
    void activate() override { updateStatus(); }
    void cancel() override;
    void decorate(FieldScene &scene) const override;
    QCursor cursor() const override;
    /// Why a press at the pointer would be refused; empty if it would not.
    QString refusal() const { return mRefusal; }

private:
    bool canStartAt(const QString &role) const;
    bool needsRoleTarget() const { return mKind == Kind::Pass || mKind == Kind::PassLineFree; }
    bool isClick() const { return mKind == Kind::Goalshot || mKind == Kind::Free; }
    /// Adds the element from @p source to where @p event points; false if not valid there.
    bool commit(const QString &source, const CanvasMouseEvent &event);
    void updateStatus() override;
    /// Not-allowed cursor and the reason at the pointer when the hovered
    /// role cannot start this action.
    void updateRefusal(const CanvasMouseEvent &event);

    Kind mKind;
    QString mRefusal;
    QString mSource;
    QString mHoverRole;
    int mHoverRegion = 0;
    Vec2 mPointer = Vec2::Zero();
};

} // namespace sc
