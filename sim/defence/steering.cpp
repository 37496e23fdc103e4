// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/defence/steering.h"

#include <algorithm>
#include <cmath>

namespace sc::sim {

namespace {

/// 1/s: the robot covers a quarter of the remaining way each 1/4 s.
constexpr double kGain = 4;
/// mm: close enough; stops jitter around the aim.
constexpr double kArrived = 5;

} // namespace

Eigen::Vector2d keepClear(Eigen::Vector2d aim, const Eigen::Vector2d &self,
                          const std::vector<Eigen::Vector2d> &others)
{
    for (int pass = 0; pass < 4; ++pass) {
        bool moved = false;
        for (const Eigen::Vector2d &o : others) {
            Eigen::Vector2d away = aim - o;
            if (away.norm() >= kClearance)
                continue;
            if (away.norm() < 1e-6)
                away = self - o;
            if (away.norm() < 1e-6)
                away = Eigen::Vector2d(-1, 0); // towards our side of the field
            aim = o + away.normalized() * kClearance;
            moved = true;
        }
        if (!moved)
            break;
    }
    return aim;
}

Eigen::Vector2d steer(const Eigen::Vector2d &from, const Eigen::Vector2d &aim, double speed)
{
    const Eigen::Vector2d way = aim - from;
    if (way.norm() < kArrived)
        return Eigen::Vector2d::Zero();
    return capped(way * kGain, speed);
}

Eigen::Vector2d separate(Eigen::Vector2d velocity, const Eigen::Vector2d &self,
                         const std::vector<Eigen::Vector2d> &others, double speed)
{
    for (const Eigen::Vector2d &o : others) {
        const Eigen::Vector2d towards = o - self;
        const double distance = towards.norm();
        if (distance < 1e-6)
            continue;
        const Eigen::Vector2d n = towards / distance;
        const double room = std::max(0.0, distance - kClearance - kControlLag);
        const double allowed = std::sqrt(2 * kBraking * room);
        const double approach = velocity.dot(n);
        if (approach > allowed)
            velocity -= n * (approach - allowed);
        if (distance < kClearance)
            velocity -= n * speed * (kClearance - distance) / kClearance;
    }
    return capped(velocity, speed);
}

Eigen::Vector2d capped(const Eigen::Vector2d &v, double speed)
{
    const double n = v.norm();
    if (n <= speed)
        return v;
    return n > 0 ? Eigen::Vector2d(v * (speed / n)) : Eigen::Vector2d::Zero();
}

} // namespace sc::sim
