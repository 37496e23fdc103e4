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
    void hoverLeft() override;
    void decorate(FieldScene &scene) const override;
    QCursor cursor() const override;
    /// Why a press at the pointer would be refused; empty if it would not.
    QString refusal() const { return mRefusal; }

private:
    /// Passes, dribbles and shots: only the ball carrier starts them.
    bool byCarrier() const;
    bool canStartAt(const QString &role) const;
    /// Why a press on @p role cannot start this element; empty when it can
    /// (and beside the roles, where a press just does nothing). The one
    /// place that refuses a start, so the reason shown is the rule applied.
    QString startRefusal(const QString &role) const;
    /// Why releasing a gesture from @p source at @p event adds nothing;
    /// empty when it adds. commit() refuses through it.
    QString endRefusal(const QString &source, const CanvasMouseEvent &event) const;
    /// The refusal a press or release at the pointer meets now.
    QString hoverRefusal(const CanvasMouseEvent &event) const;
    bool needsRoleTarget() const { return mKind == Kind::Pass || mKind == Kind::PassLineFree; }
    bool isClick() const { return mKind == Kind::Goalshot || mKind == Kind::Free; }
    /// Adds the element from @p source to where @p event points; false if not valid there.
    bool commit(const QString &source, const CanvasMouseEvent &event);
    void updateStatus() override;
    /// Shows @p reason as a not-allowed cursor, a tooltip at the pointer
    /// and the status text; an empty reason takes them away.
    void setRefusal(const QString &reason, const CanvasMouseEvent &event);

    Kind mKind;
    QString mRefusal;
    int mRefusedRelease = -1; ///< the cell of the last refused release, -1 if none
    QString mSource;
    QString mHoverRole;
    int mHoverRegion = 0;
    Vec2 mPointer = Vec2::Zero();
};

} // namespace sc
