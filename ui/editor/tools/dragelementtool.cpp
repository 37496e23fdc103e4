// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/dragelementtool.h"

#include "ui/editor/plan/boardcontroller.h"

namespace sc {

DragElementTool::DragElementTool(const RoleElementKind &kind, BoardController *board)
    : RoleElementTool(kind, board)
{
    Q_ASSERT(kind.target != RoleElementKind::Target::None);
}

QString DragElementTool::endRefusal(const QString &source, const CanvasMouseEvent &event) const
{
    if (!targetsRole())
        return event.region == 0 ? roleElementText(kind().missedTargetRefusal) : QString();
    const QString target = board()->roleAt(event.field);
    if (target.isEmpty())
        return roleElementText(kind().missedTargetRefusal);
    if (target == source)
        return roleElementText(kind().selfTargetRefusal).arg(source);
    return {};
}

QString DragElementTool::gestureRefusal(const CanvasMouseEvent &event) const
{
    // A pass on its way to the receiver crosses open field: not refused yet.
    if (targetsRole() && board()->roleAt(event.field).isEmpty())
        return {};
    return endRefusal(source(), event);
}

void DragElementTool::decorateGesture(FieldScene &scene) const
{
    const auto from = board()->rolePosition(source());
    if (!from)
        return;
    SceneArrow preview;
    preview.hovered = true;
    preview.kind = kind().preview;
    preview.from = *from;
    const QString hovered = hoveredRole();
    if (targetsRole()) {
        const auto to = hovered != source() ? board()->rolePosition(hovered) : std::nullopt;
        preview.to = to ? *to : pointer();
        if (to)
            hoverRole(scene, hovered);
    } else {
        const int region = hoveredRegion();
        preview.to = region ? board()->field().regionCenter(region) : pointer();
        hoverCell(scene, region);
    }
    scene.arrows.push_back(preview);
}

QString DragElementTool::gestureStatus() const
{
    const QString hovered = hoveredRole();
    if (!targetsRole())
        return roleElementText(kind().releaseStatus).arg(hoveredRegion()).arg(source());
    if (!hovered.isEmpty() && hovered != source())
        return roleElementText(kind().releaseStatus).arg(hovered, source());
    return tr("Drag onto the receiving role; Esc cancels.");
}

} // namespace sc
