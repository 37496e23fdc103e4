// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "sim/defence/controller.h"

#include <optional>

namespace sc::sim {

/// Man-marking: stays goal side of one attacker, @p distance from its
/// centre on the line to the defended goal's centre, so that a pass to the
/// attacker runs into the marker and the attacker cannot turn to goal.
class Marker : public Controller
{
public:
    /// @p attacker: the robot id of "ours" to mark; nullopt (no attacker
    /// left to give it at the start): whichever attacker is nearest.
    Marker(const Field &field, Limits limits, std::optional<int> attacker, double distance);
    Eigen::Vector2d aim(const WorldView &seen, const BodyState &self) override;

private:
    const BodyState *attackerIn(const WorldView &seen, const BodyState &self) const;

    Eigen::Vector2d mGoal;
    std::optional<int> mAttacker;
    double mDistance;
};

} // namespace sc::sim
