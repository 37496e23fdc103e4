// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/physics/ballmodel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sc::sim {

namespace {

constexpr double kRolling = 5.0 / 7.0; // a solid sphere rolls from 5/7 of its sliding speed

/// Time and distance to slow from @p a to @p b at deceleration @p d.
double runDistance(double a, double b, double d)
{
    return (a * a - b * b) / (2 * d);
}

} // namespace

double BallModel::distance(double v0, double v1) const
{
    const double rolls = kRolling * v0;
    if (v1 >= rolls)
        return runDistance(v0, v1, mOptions.slidingDeceleration);
    return runDistance(v0, rolls, mOptions.slidingDeceleration) +
           runDistance(rolls, std::max(v1, 0.0), mOptions.rollingDeceleration);
}

double BallModel::kickSpeedFor(double distance, double arrival) const
{
    // distance = v0^2 (1 - k^2) / 2s + (k^2 v0^2 - arrival^2) / 2r, solved for v0.
    const double s = mOptions.slidingDeceleration, r = mOptions.rollingDeceleration;
    const double k2 = kRolling * kRolling;
    const double v2 =
        (distance + arrival * arrival / (2 * r)) / ((1 - k2) / (2 * s) + k2 / (2 * r));
    double v0 = std::sqrt(std::max(v2, 0.0));
    if (kRolling * v0 < arrival) // arrives while still sliding
        v0 = std::sqrt(arrival * arrival + 2 * s * distance);
    return std::min(v0, mOptions.maxKickSpeed);
}

double BallModel::timeFor(double v0, double distance) const
{
    const double s = mOptions.slidingDeceleration, r = mOptions.rollingDeceleration;
    const double rolls = kRolling * v0;
    const double slideDistance = runDistance(v0, rolls, s);
    const auto timeAt = [](double v, double d, double x) {
        const double disc = v * v - 2 * d * x;
        return disc < 0 ? std::numeric_limits<double>::infinity() : (v - std::sqrt(disc)) / d;
    };
    if (distance <= slideDistance)
        return timeAt(v0, s, distance);
    return (v0 - rolls) / s + timeAt(rolls, r, distance - slideDistance);
}

} // namespace sc::sim
