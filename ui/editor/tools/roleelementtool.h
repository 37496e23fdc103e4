// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/tools/abstracttool.h"
#include "ui/editor/tools/roleelementkind.h"

namespace sc {

/// What the drag and the click tools share: a gesture that starts with a
/// press on a role and adds one element of its RoleElementKind on release.
/// Only what is valid can be drawn: a pass starts at whoever holds the ball.
/// A refused start or release shows why as a not-allowed cursor, a tooltip
/// at the pointer and the status text.
class RoleElementTool : public AbstractTool
{
    Q_OBJECT
public:
    const RoleElementKind &kind() const { return mKind; }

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

protected:
    RoleElementTool(const RoleElementKind &kind, BoardController *board);

    /// Why releasing a gesture from @p source at @p event adds nothing;
    /// empty when it adds. commit() refuses through it.
    virtual QString endRefusal(const QString &source, const CanvasMouseEvent &event) const = 0;
    /// The refusal the pointer meets at @p event while a gesture is under
    /// way: by default the one a release there would meet.
    virtual QString gestureRefusal(const CanvasMouseEvent &event) const
    {
        return endRefusal(mSource, event);
    }
    /// Draws the gesture under way from mSource (besides its hovered role).
    virtual void decorateGesture(FieldScene &scene) const { Q_UNUSED(scene); }
    /// The status while a gesture from mSource is under way.
    virtual QString gestureStatus() const = 0;

    /// The role the gesture started at; empty when none is under way.
    QString source() const { return mSource; }
    QString hoveredRole() const { return mHoverRole; }
    int hoveredRegion() const { return mHoverRegion; }
    Vec2 pointer() const { return mPointer; }

private:
    bool canStartAt(const QString &role) const;
    /// Why a press on @p role cannot start this element; empty when it can
    /// (and beside the roles, where a press just does nothing). The one
    /// place that refuses a start, so the reason shown is the rule applied.
    QString startRefusal(const QString &role) const;
    /// The refusal a press or release at the pointer meets now.
    QString hoverRefusal(const CanvasMouseEvent &event) const;
    /// The role that acts when the palette item is dropped at @p event.
    QString dropSource(const CanvasMouseEvent &event) const;
    /// Adds the element from @p source to where @p event points; false if not valid there.
    bool commit(const QString &source, const CanvasMouseEvent &event);
    void updateStatus() override;
    /// Shows @p reason as a not-allowed cursor, a tooltip at the pointer
    /// and the status text; an empty reason takes them away.
    void setRefusal(const QString &reason, const CanvasMouseEvent &event);

    const RoleElementKind &mKind;
    QString mRefusal;
    int mRefusedRelease = -1; ///< the cell of the last refused release, -1 if none
    QString mSource;
    QString mHoverRole;
    int mHoverRegion = 0;
    Vec2 mPointer = Vec2::Zero();
};

} // namespace sc
