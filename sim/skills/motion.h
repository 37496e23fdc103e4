// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/physics/physicsoptions.h"
#include "sim/robotcommand.h"

#include <Eigen/Core>

#include <vector>

namespace sc::sim {

/// The robots' low-level motion for the skills (docs/simulation.md,
/// "Skills"): a velocity that reaches a point within the robot's limits
/// and goes around the robots in the way, and a turn towards a heading.
class Motion
{
public:
    explicit Motion(const PhysicsOptions &options) : mOptions(options) {}

    /// A velocity towards @p target at most @p speed, slowing so as to stop
    /// on it at maxAcceleration, around every robot of @p others (centres).
    Eigen::Vector2d towards(const BodyState &self, const Eigen::Vector2d &target, double speed,
                            const std::vector<Eigen::Vector2d> &others) const;
    /// The angular velocity that turns @p self to @p heading, at most @p speed.
    double turnTo(const BodyState &self, double heading, double speed) const;
    /// Whether @p self faces @p heading within @p tolerance (rad) and has stopped turning.
    static bool faces(const BodyState &self, double heading, double tolerance);
    /// Whether the ball at @p ball sits at @p self's dribbler.
    bool hasBall(const BodyState &self, const Eigen::Vector2d &ball) const;
    /// The centres of every robot of @p view but @p self.
    static std::vector<Eigen::Vector2d> othersOf(const WorldView &view, const BodyState &self);

private:
    /// A sideways detour when a robot of @p others stands on the way to @p target.
    Eigen::Vector2d detour(const BodyState &self, const Eigen::Vector2d &target,
                           const std::vector<Eigen::Vector2d> &others) const;

    PhysicsOptions mOptions;
};

} // namespace sc::sim
