// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

#include <vector>

namespace sc::sim {

/// SSL robots are at most 180 mm across.
inline constexpr double kRobotRadius = 90;
/// No defender aims closer than this to another robot's centre.
inline constexpr double kClearance = 200;
/// mm/s^2: the braking a defender plans with, below the robots' 3 m/s^2
/// (PhysicsOptions::maxAcceleration), so that a stop ordered one control
/// period late still ends outside kClearance.
inline constexpr double kBraking = 2000;
/// mm: a little more than a robot covers in one control period at full
/// speed (60 Hz, 3 m/s: 50 mm): the approach is planned this much short.
inline constexpr double kControlLag = 80;

/// @p aim moved out of every circle of kClearance around @p others (a few
/// passes, so that a point between two robots settles); @p self breaks the
/// tie when the aim is a robot's very centre.
Eigen::Vector2d keepClear(Eigen::Vector2d aim, const Eigen::Vector2d &self,
                          const std::vector<Eigen::Vector2d> &others);
/// A velocity that arrives at @p aim without overshoot: proportional to the
/// distance, capped at @p speed, 0 once within a few millimetres.
Eigen::Vector2d steer(const Eigen::Vector2d &from, const Eigen::Vector2d &aim, double speed);
/// @p velocity with its approach to each of @p others no faster than a
/// stop at kBraking allows before kClearance (a robot cannot stop at once:
/// from 3 m/s it needs 1.5 m), plus a push apart when already closer;
/// capped at @p speed.
Eigen::Vector2d separate(Eigen::Vector2d velocity, const Eigen::Vector2d &self,
                         const std::vector<Eigen::Vector2d> &others, double speed);
/// @p v shortened to at most @p speed.
Eigen::Vector2d capped(const Eigen::Vector2d &v, double speed);

} // namespace sc::sim
