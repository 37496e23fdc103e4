// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/action.h"

namespace sc {

ActionKind actionKind(const Action &a)
{
    return static_cast<ActionKind>(a.index());
}

QString actionKindName(ActionKind kind)
{
    switch (kind) {
    case ActionKind::Dribble:
        return QStringLiteral("dribble");
    case ActionKind::Pass:
        return QStringLiteral("pass");
    case ActionKind::Goalshot:
        return QStringLiteral("goalshot");
    case ActionKind::Move:
        return QStringLiteral("move");
    }
    return {};
}

QString actingRole(const Action &a)
{
    switch (actionKind(a)) {
    case ActionKind::Dribble:
        return std::get<DribbleAction>(a).role;
    case ActionKind::Pass:
        return std::get<PassAction>(a).from;
    case ActionKind::Goalshot:
        return std::get<GoalshotAction>(a).role;
    case ActionKind::Move:
        return std::get<MoveAction>(a).role;
    }
    return {};
}

std::vector<QString> actionRoles(const Action &a)
{
    if (const auto *p = std::get_if<PassAction>(&a))
        return {p->from, p->to};
    return {actingRole(a)};
}

int actionTargetRegion(const Action &a)
{
    if (const auto *d = std::get_if<DribbleAction>(&a))
        return d->to;
    if (const auto *m = std::get_if<MoveAction>(&a))
        return m->to;
    return 0;
}

} // namespace sc
