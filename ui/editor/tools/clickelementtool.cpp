// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/clickelementtool.h"

namespace sc {

ClickElementTool::ClickElementTool(const RoleElementKind &kind, BoardController *board)
    : RoleElementTool(kind, board)
{
    Q_ASSERT(kind.target == RoleElementKind::Target::None);
}

QString ClickElementTool::endRefusal(const QString &source, const CanvasMouseEvent &event) const
{
    Q_UNUSED(source);
    Q_UNUSED(event);
    return {};
}

QString ClickElementTool::gestureStatus() const
{
    return tr("Release to add it.");
}

} // namespace sc
