// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/defence/keeper.h"

#include "sim/defence/steering.h"

#include <algorithm>
#include <cmath>

namespace sc::sim {

Keeper::Keeper(const Field &field, Limits limits, double offLine)
    : Controller(limits), mField(field), mOffLine(offLine)
{
}

double Keeper::clampToMouth(double y) const
{
    const double half = std::max(0.0, mField.goalWidth / 2 - kRobotRadius);
    return std::clamp(y, -half, half);
}

std::optional<double> Keeper::shotCrossing(const WorldView &seen) const
{
    const Eigen::Vector2d &b = seen.ball;
    const Eigen::Vector2d &v = seen.ballVelocity;
    const double x = lineX();
    if (v.x() <= 0 || v.norm() < kShotSpeed || b.x() >= x)
        return std::nullopt;
    // Only balls that would go in (or just past a post) are shots.
    const double atGoalLine = b.y() + v.y() * (mField.length / 2 - b.x()) / v.x();
    if (std::abs(atGoalLine) > mField.goalWidth / 2 + kRobotRadius)
        return std::nullopt;
    return b.y() + v.y() * (x - b.x()) / v.x();
}

Eigen::Vector2d Keeper::aim(const WorldView &seen, const BodyState &)
{
    const double x = lineX();
    if (const auto crossing = shotCrossing(seen))
        return {x, clampToMouth(*crossing)};
    const Eigen::Vector2d &b = seen.ball;
    if (b.x() >= x) // beside or behind the keeper's line: mirror the ball
        return {x, clampToMouth(b.y())};
    // The point of the segment ball -> goal centre on the keeper's line.
    const double goalX = mField.length / 2;
    const double s = (goalX - x) / (goalX - b.x());
    return {x, clampToMouth(s * b.y())};
}

} // namespace sc::sim
