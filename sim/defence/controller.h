// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/opponentprofile.h"
#include "sim/robotcommand.h"

#include <Eigen/Core>

#include <vector>

namespace sc::sim {

/// How fast a defender may go and how late it sees the world: what makes a
/// simulated opponent beatable, and what the opponent file tunes.
struct Limits
{
    double speed = 0;    ///< mm/s
    double reaction = 0; ///< s
};

/// A role's numbers when the opponent file leaves them out (docs/formats.md,
/// "Simulated opponents: behaviours" lists them).
struct RoleDefaults
{
    Limits limits;
    double distance = 0; ///< mm: keeper off its line, marker and presser off the attacker
};
RoleDefaults roleDefaults(OpponentProfile::Role role);
/// The behaviour's numbers, each the file's or else the role's default.
Limits limitsOf(const OpponentProfile::Behaviour &behaviour);
double distanceOf(const OpponentProfile::Behaviour &behaviour);

/// The robot with @p id in @p bodies, or nullptr.
const BodyState *findBody(const std::vector<BodyState> &bodies, int id);

/// One defender's behaviour: from the world as it was `reaction` seconds
/// ago, where the robot wants to be. Driving there (speed limit, keeping
/// clear of other robots) is the Defence's, the same for every behaviour.
class Controller
{
public:
    explicit Controller(Limits limits) : mLimits(limits) {}
    virtual ~Controller() = default;
    Controller(const Controller &) = delete;
    Controller &operator=(const Controller &) = delete;

    /// @p seen is the delayed world; @p self is where the robot is now (a
    /// robot knows its own position without the delay of watching others).
    virtual Eigen::Vector2d aim(const WorldView &seen, const BodyState &self) = 0;
    const Limits &limits() const { return mLimits; }

private:
    Limits mLimits;
};

} // namespace sc::sim
