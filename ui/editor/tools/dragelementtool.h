// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/tools/roleelementtool.h"

namespace sc {

/// Draws what runs from a role to somewhere: press on the role, drag, and
/// release on the target role (a pass, a free pass line) or region (a
/// dribble, a move). The arrow follows the pointer while dragging.
class DragElementTool : public RoleElementTool
{
    Q_OBJECT
public:
    /// @p kind has a Role or Region target and outlives the tool.
    DragElementTool(const RoleElementKind &kind, BoardController *board);

private:
    bool targetsRole() const { return kind().target == RoleElementKind::Target::Role; }
    QString endRefusal(const QString &source, const CanvasMouseEvent &event) const override;
    QString gestureRefusal(const CanvasMouseEvent &event) const override;
    void decorateGesture(FieldScene &scene) const override;
    QString gestureStatus() const override;
};

} // namespace sc
