// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/tools/roleelementtool.h"

namespace sc {

/// Adds what a role does or must have on its own: click the role (a goal
/// shot by the ball carrier, a free-space condition on any role).
class ClickElementTool : public RoleElementTool
{
    Q_OBJECT
public:
    /// @p kind has no target and outlives the tool.
    ClickElementTool(const RoleElementKind &kind, BoardController *board);

private:
    /// A click has no end to refuse: the start was the whole rule.
    QString endRefusal(const QString &source, const CanvasMouseEvent &event) const override;
    QString gestureStatus() const override;
};

} // namespace sc
