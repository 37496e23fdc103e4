// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/gamestate.h"
#include "engine/model/regionset.h"

#include <QString>

#include <variant>
#include <vector>

namespace sc {

/// The three condition classes of the paper, in the order they are proven.
enum class ConditionClass
{
    Assignment,
    Dependent,
    Independent
};

/// `ballcarrier role regions`: role holds the ball and stands in regions.
struct BallCarrierCondition
{
    QString role;
    RegionSet regions;
    bool operator==(const BallCarrierCondition &) const = default;
};

/// `player role regions`: role is an own robot (all-different) in regions.
struct PlayerCondition
{
    QString role;
    RegionSet regions;
    bool operator==(const PlayerCondition &) const = default;
};

/// `passlinefree from to [clearance]`: no opponent within clearance mm of the segment.
struct PassLineFreeCondition
{
    static constexpr double kDefaultClearance = 200;
    QString from;
    QString to;
    double clearance = kDefaultClearance;
    bool operator==(const PassLineFreeCondition &) const = default;
};

/// `free role [radius]`: no opponent within radius mm of the robot.
struct FreeCondition
{
    static constexpr double kDefaultRadius = 500;
    QString role;
    double radius = kDefaultRadius;
    bool operator==(const FreeCondition &) const = default;
};

/// `opponents` / `teammates regions [min] [max]`: a head count in regions.
struct CountCondition
{
    static constexpr int kUnbounded = -1;
    RegionSet regions;
    int min = 0;
    int max = kUnbounded;
    bool contains(int n) const { return n >= min && (max == kUnbounded || n <= max); }
    bool operator==(const CountCondition &) const = default;
};

struct OpponentsCondition : CountCondition
{
    bool operator==(const OpponentsCondition &) const = default;
};

struct TeammatesCondition : CountCondition
{
    bool operator==(const TeammatesCondition &) const = default;
};

/// `gamestate is`: the game is in one of the states (running play or a set
/// piece, from the referee command and our colour). A variant without one
/// applies in running play only; only variants may have one (validator).
struct GameStateCondition
{
    GameStates states;
    bool operator==(const GameStateCondition &) const = default;
};

using Condition =
    std::variant<BallCarrierCondition, PlayerCondition, PassLineFreeCondition, FreeCondition,
                 OpponentsCondition, TeammatesCondition, GameStateCondition>;

ConditionClass conditionClass(const Condition &c);
/// The element name used in the XML documents ("ballcarrier", "player", ...).
QString conditionElementName(const Condition &c);
/// Roles the condition names, in attribute order.
std::vector<QString> conditionRoles(const Condition &c);
/// The role an Assignment condition binds; empty for other classes.
QString assignedRole(const Condition &c);
/// The regions the condition names (ballcarrier, player, opponents,
/// teammates); nullptr for the others.
const RegionSet *conditionRegions(const Condition &c);

} // namespace sc
