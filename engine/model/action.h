// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <variant>
#include <vector>

namespace sc {

/// The kinds of action; the first three each have an expert.
enum class ActionKind
{
    Dribble,
    Pass,
    Goalshot,
    Move
};
inline constexpr int kActionKindCount = 4;

/// `dribble role to`: the ball carrier dribbles to region `to`.
struct DribbleAction
{
    QString role;
    int to = 0;
    bool operator==(const DribbleAction &) const = default;
};

/// `pass from to`: the ball carrier passes to the robot bound to `to`.
struct PassAction
{
    QString from;
    QString to;
    bool operator==(const PassAction &) const = default;
};

/// `goalshot role`: the ball carrier shoots at the goal.
struct GoalshotAction
{
    QString role;
    bool operator==(const GoalshotAction &) const = default;
};

/// `move role to`: a robot moves to region `to`.
struct MoveAction
{
    QString role;
    int to = 0;
    bool operator==(const MoveAction &) const = default;
};

using Action = std::variant<DribbleAction, PassAction, GoalshotAction, MoveAction>;

ActionKind actionKind(const Action &a);
/// "dribble", "pass", "goalshot", "move": the XML element and the expert record key.
QString actionKindName(ActionKind kind);
inline QString actionElementName(const Action &a)
{
    return actionKindName(actionKind(a));
}
/// The robot that performs the action (the passer for a pass).
QString actingRole(const Action &a);
/// Roles the action names, in attribute order.
std::vector<QString> actionRoles(const Action &a);
/// Target region of a dribble or move, 0 otherwise.
int actionTargetRegion(const Action &a);

} // namespace sc
