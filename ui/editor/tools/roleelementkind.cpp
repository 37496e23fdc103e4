// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/roleelementkind.h"

#include <QCoreApplication>

namespace sc {

namespace {

#define SC_TEXT(text) QT_TRANSLATE_NOOP("sc::RoleElementTool", text)

using Kind = RoleElementKind;

const RoleElementKind kKinds[] = {
    {
        .objectName = "passTool",
        .name = SC_TEXT("Pass"),
        .shortcut = "S",
        .iconText = u"\u2192",
        .help = SC_TEXT("Drag from the ball carrier to a teammate"),
        .starter = Kind::Starter::BallCarrier,
        .target = Kind::Target::Role,
        .dropSource = Kind::DropSource::BallCarrier,
        .preview = ArrowKind::Pass,
        .idleStatus = SC_TEXT("Drag from ball carrier %1 to a teammate to pass."),
        .noCarrierStatus = SC_TEXT("Place a ball carrier first: passes start at the ball."),
        .notCarrierRefusal = SC_TEXT("%1 does not hold the ball: only %2 can pass here."),
        .releaseStatus = SC_TEXT("Release on %1: pass from %2 to %1."),
        .missedTargetRefusal = SC_TEXT("A pass ends on a teammate: release on a role."),
        .selfTargetRefusal = SC_TEXT("%1 cannot pass to itself: release on a teammate."),
        .build = [](const RoleElementEnds &e) -> RoleElement {
            return Action(PassAction{e.source, e.targetRole});
        },
    },
    {
        .objectName = "dribbleTool",
        .name = SC_TEXT("Dribble"),
        .shortcut = "D",
        .iconText = u"\u219d",
        .help = SC_TEXT("Drag from the ball carrier to a region"),
        .starter = Kind::Starter::BallCarrier,
        .target = Kind::Target::Region,
        .dropSource = Kind::DropSource::BallCarrier,
        .preview = ArrowKind::Dribble,
        .idleStatus = SC_TEXT("Drag from ball carrier %1 to a region to dribble there."),
        .noCarrierStatus = SC_TEXT("Place a ball carrier first: dribbles start at the ball."),
        .notCarrierRefusal = SC_TEXT("%1 does not hold the ball: only %2 can dribble here."),
        .releaseStatus = SC_TEXT("Release in region %1: %2 dribbles there."),
        .missedTargetRefusal = SC_TEXT("Dribble ends in a region: release on the field."),
        .build = [](const RoleElementEnds &e) -> RoleElement {
            return Action(DribbleAction{e.source, e.region});
        },
    },
    {
        .objectName = "moveTool",
        .name = SC_TEXT("Move"),
        .shortcut = "M",
        .iconText = u"\u21e2",
        .help = SC_TEXT("Drag a role to the region it runs to"),
        .starter = Kind::Starter::AnyRole,
        .target = Kind::Target::Region,
        .dropSource = Kind::DropSource::SelectedRole,
        .preview = ArrowKind::Move,
        .idleStatus = SC_TEXT("Drag a role to a region: it moves there."),
        .releaseStatus = SC_TEXT("Release in region %1: %2 moves there."),
        .missedTargetRefusal = SC_TEXT("Move ends in a region: release on the field."),
        .build = [](const RoleElementEnds &e) -> RoleElement {
            return Action(MoveAction{e.source, e.region});
        },
    },
    {
        .objectName = "goalshotTool",
        .name = SC_TEXT("Goal shot"),
        .shortcut = "G",
        .iconText = u"\u21a0",
        .help = SC_TEXT("Click the ball carrier to shoot"),
        .starter = Kind::Starter::BallCarrier,
        .target = Kind::Target::None,
        .dropSource = Kind::DropSource::BallCarrier,
        .idleStatus = SC_TEXT("Click ball carrier %1 to shoot at goal."),
        .noCarrierStatus = SC_TEXT("Place a ball carrier first."),
        .notCarrierRefusal = SC_TEXT("%1 does not hold the ball: only %2 can shoot here."),
        .build = [](const RoleElementEnds &e) -> RoleElement {
            return Action(GoalshotAction{e.source});
        },
    },
    {
        .objectName = "passLineFreeTool",
        .name = SC_TEXT("Pass line free"),
        .shortcut = "L",
        .iconText = u"\u2550",
        .help = SC_TEXT("Drag between two roles: the pass line must be free"),
        .starter = Kind::Starter::AnyRole,
        .target = Kind::Target::Role,
        .dropSource = Kind::DropSource::BallCarrier,
        .preview = ArrowKind::Pass,
        .idleStatus =
            SC_TEXT("Drag from one role to another: the pass line between them must be free."),
        .releaseStatus = SC_TEXT("Release on %1: pass line free from %2 to %1."),
        .missedTargetRefusal = SC_TEXT("A pass line ends on a teammate: release on a role."),
        .selfTargetRefusal = SC_TEXT("A pass line joins two roles: release on a teammate of %1."),
        .build = [](const RoleElementEnds &e) -> RoleElement {
            return Condition(PassLineFreeCondition{e.source, e.targetRole});
        },
    },
    {
        .objectName = "freeTool",
        .name = SC_TEXT("Free"),
        .shortcut = "F",
        .iconText = u"\u25cc",
        .help = SC_TEXT("Click a role: no opponent may be near it"),
        .starter = Kind::Starter::AnyRole,
        .target = Kind::Target::None,
        .dropSource = Kind::DropSource::RoleDroppedOn,
        .idleStatus = SC_TEXT("Click a role: no opponent may be near it."),
        .build = [](const RoleElementEnds &e) -> RoleElement {
            return Condition(FreeCondition{e.source});
        },
    },
};

#undef SC_TEXT

} // namespace

std::span<const RoleElementKind> roleElementKinds()
{
    return kKinds;
}

QString roleElementText(const char *text)
{
    return text ? QCoreApplication::translate("sc::RoleElementTool", text) : QString();
}

} // namespace sc
