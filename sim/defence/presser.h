// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "sim/defence/controller.h"

namespace sc::sim {

/// Presses the ball carrier (the attacker nearest the ball): runs straight
/// at it and stops @p distance from its centre, short of contact, so the
/// carrier has to play the ball or lose it.
class Presser : public Controller
{
public:
    Presser(const Field &field, Limits limits, double distance);
    Eigen::Vector2d aim(const WorldView &seen, const BodyState &self) override;

    /// The attacker nearest the ball in @p view, or nullptr when there is none.
    static const BodyState *carrierIn(const WorldView &view);

private:
    Eigen::Vector2d mGoal;
    double mDistance;
};

} // namespace sc::sim
