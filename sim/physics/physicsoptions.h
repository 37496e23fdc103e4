// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace sc::sim {

/// The simulated robots and ball (docs/simulation.md, "The world"). Lengths
/// in mm, times in s, as the rest of the project; the physics world turns
/// them into ODE's metres.
struct PhysicsOptions
{
    double step = 0.005;           ///< s per physics step (at most 5 ms)
    double robotRadius = 90;       ///< mm: 180 mm across, the league's largest
    double robotHeight = 150;      ///< mm
    double dribblerDistance = 80;  ///< mm from the centre to the flat front
    double maxSpeed = 3000;        ///< mm/s, a robot's top speed
    double maxAcceleration = 3000; ///< mm/s^2, a robot's acceleration and braking
    double maxAngularSpeed = 8;    ///< rad/s
    double maxBallSpeed = 6500;    ///< mm/s: the league's limit, for every ball
    double maxKickSpeed = 6500;    ///< mm/s, a flat kick
    double ballRadius = 21.5;      ///< mm, the league's golf ball
    double ballMass = 0.046;       ///< kg
    /// mm/s^2: a ball slides after a kick or a bounce until its speed is
    /// 5/7 of what it was (a solid sphere starts rolling), then rolls.
    double slidingDeceleration = 3000;
    double rollingDeceleration = 400; ///< mm/s^2 on carpet
    double ballBounce = 0.5;          ///< restitution against robots and walls
    /// The dribbler catches a ball whose centre comes this close (mm) to
    /// its point in front of the robot, moving relative to the robot
    /// slower than catchSpeed.
    double catchDistance = 45;
    double catchSpeed = 4500;     ///< mm/s
    double holdTurnSpeed = 6;     ///< rad/s: a faster turn loses the ball
    double kickCooldown = 0.3;    ///< s after a kick before the dribbler catches again
    double kickAngleNoise = 0.01; ///< rad, standard deviation of a kick's direction
    double kickSpeedNoise = 0.02; ///< relative standard deviation of a kick's speed
    double boundaryWidth = 300;   ///< mm from the field lines to the boundary walls
    double wallThickness = 20;    ///< mm, goal posts, goal walls and boundary walls
};

} // namespace sc::sim
