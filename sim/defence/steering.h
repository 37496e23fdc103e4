// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

#include <vector>

namespace sc::sim {

/// SSL robots are at most 180 mm across.
inline constexpr double kRobotRadius = 90;
/// No defender aims closer than this to another robot's centre.
inline constexpr double kClearance = 200;
/// From this distance on a defender starts to slow its approach to a robot.
inline constexpr double kSlowdownRange = 260;

/// @p aim moved out of every circle of kClearance around @p others (a few
/// passes, so that a point between two robots settles); @p self breaks the
/// tie when the aim is a robot's very centre.
Eigen::Vector2d keepClear(Eigen::Vector2d aim, const Eigen::Vector2d &self,
                          const std::vector<Eigen::Vector2d> &others);
/// A velocity that arrives at @p aim without overshoot: proportional to the
/// distance, capped at @p speed, 0 once within a few millimetres.
Eigen::Vector2d steer(const Eigen::Vector2d &from, const Eigen::Vector2d &aim, double speed);
/// @p velocity without the part that would drive closer than kClearance to
/// one of @p others (faded in from kSlowdownRange), plus a push apart when
/// already closer; capped at @p speed.
Eigen::Vector2d separate(Eigen::Vector2d velocity, const Eigen::Vector2d &self,
                         const std::vector<Eigen::Vector2d> &others, double speed);
/// @p v shortened to at most @p speed.
Eigen::Vector2d capped(const Eigen::Vector2d &v, double speed);

} // namespace sc::sim
