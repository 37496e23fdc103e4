// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>
#include <vector>
namespace sc::sim {
/// One robot's state as the controllers see it (planbase coordinates: mm, origin at the centre, +x
/// towards the opponents' goal = the goal our team attacks).
struct BodyState
{
    int id = 0;
    Eigen::Vector2d position{0, 0};
    Eigen::Vector2d velocity{0, 0};
    double heading = 0;
};
/// What one robot is told to do for the next control period.
struct RobotCommand
{
    Eigen::Vector2d velocity{
        0, 0}; ///< mm/s, field frame, wanted velocity (the robot's own limits apply)
    double angularVelocity = 0; ///< rad/s
    double kickSpeed =
        0; ///< mm/s; > 0: kick flat along the heading now if the ball is at the dribbler
    bool dribble = false; ///< dribbler on
};
/// The world as a controller sees it each control period.
struct WorldView
{
    double time = 0;                                ///< s since the episode started
    Eigen::Vector2d ball{0, 0}, ballVelocity{0, 0}; ///< mm, mm/s
    std::vector<BodyState> ours, theirs; ///< our team attacks +x; "theirs" defend the +x goal
};
} // namespace sc::sim
