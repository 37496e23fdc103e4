// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/skills/motion.h"

#include "sim/defence/steering.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sc::sim {

namespace {

/// mm: a robot closer than this to the straight way is in the way.
constexpr double kPassBy = 260;
/// 1/s: how hard a turn follows the heading error.
constexpr double kTurnGain = 6;

} // namespace

Eigen::Vector2d Motion::detour(const BodyState &self, const Eigen::Vector2d &target,
                               const std::vector<Eigen::Vector2d> &others) const
{
    const Eigen::Vector2d way = target - self.position;
    const double length = way.norm();
    if (length < 1)
        return target;
    const Eigen::Vector2d along = way / length, side(-along.y(), along.x());
    // The nearest robot standing on the way, if any, is passed on its far side.
    double nearest = length;
    Eigen::Vector2d aim = target;
    for (const Eigen::Vector2d &o : others) {
        const Eigen::Vector2d rel = o - self.position;
        const double ahead = rel.dot(along), off = rel.dot(side);
        if (ahead <= 0 || ahead >= nearest || std::abs(off) >= kPassBy ||
            (target - o).norm() < kPassBy)
            continue;
        nearest = ahead;
        const double pass = off > 0 ? -1 : 1; // the side the way already leans to
        aim = o + side * pass * (kPassBy + 40);
    }
    return aim;
}

Eigen::Vector2d Motion::towards(const BodyState &self, const Eigen::Vector2d &target, double speed,
                                const std::vector<Eigen::Vector2d> &others) const
{
    const Eigen::Vector2d aim = detour(self, target, others);
    const Eigen::Vector2d way = aim - self.position;
    const double distance = (target - self.position).norm();
    if (distance < 5)
        return separate({0, 0}, self.position, others, speed);
    // The speed from which braking at 80 % of the limit stops on the target.
    const double braking = std::sqrt(2 * 0.8 * mOptions.maxAcceleration * distance);
    const double v = std::min({speed, braking, mOptions.maxSpeed});
    return separate(way.normalized() * v, self.position, others, speed);
}

double Motion::turnTo(const BodyState &self, double heading, double speed) const
{
    const double error = std::remainder(heading - self.heading, 2 * std::numbers::pi);
    return std::clamp(kTurnGain * error, -speed, speed);
}

bool Motion::faces(const BodyState &self, double heading, double tolerance)
{
    return std::abs(std::remainder(heading - self.heading, 2 * std::numbers::pi)) <= tolerance;
}

bool Motion::hasBall(const BodyState &self, const Eigen::Vector2d &ball) const
{
    const Eigen::Vector2d point =
        self.position + (mOptions.dribblerDistance + mOptions.ballRadius) *
                            Eigen::Vector2d(std::cos(self.heading), std::sin(self.heading));
    return (ball - point).norm() <= mOptions.catchDistance;
}

std::vector<Eigen::Vector2d> Motion::othersOf(const WorldView &view, const BodyState &self)
{
    std::vector<Eigen::Vector2d> out;
    for (const auto *team : {&view.ours, &view.theirs})
        for (const BodyState &b : *team)
            if (&b != &self)
                out.push_back(b.position);
    return out;
}

} // namespace sc::sim
