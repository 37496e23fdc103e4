// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/defence/zone.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sc::sim {

namespace {

/// The part [t0, t1] of a + t (b - a), t in [0, 1], inside the rectangle
/// lo-hi (Liang-Barsky), or nullopt when the segment misses it.
std::optional<std::pair<double, double>> clip(const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                                              const Eigen::Vector2d &lo, const Eigen::Vector2d &hi)
{
    double t0 = 0, t1 = 1;
    const Eigen::Vector2d d = b - a;
    for (int axis = 0; axis < 2; ++axis) {
        if (std::abs(d[axis]) < 1e-12) {
            if (a[axis] < lo[axis] || a[axis] > hi[axis])
                return std::nullopt;
            continue;
        }
        double enter = (lo[axis] - a[axis]) / d[axis];
        double leave = (hi[axis] - a[axis]) / d[axis];
        if (enter > leave)
            std::swap(enter, leave);
        t0 = std::max(t0, enter);
        t1 = std::min(t1, leave);
        if (t0 > t1)
            return std::nullopt;
    }
    return std::pair{t0, t1};
}

} // namespace

Zone::Zone(const Field &field, Limits limits, const RegionSet &regions)
    : Controller(limits), mField(field), mRegions(regions), mHome(0, 0)
{
    const std::vector<int> list = regions.toList();
    for (int region : list)
        mHome += field.regionCenter(region);
    if (!list.empty())
        mHome /= double(list.size());
}

std::optional<Eigen::Vector2d> Zone::interception(const WorldView &seen,
                                                  const Eigen::Vector2d &self) const
{
    if (seen.ballVelocity.norm() < kPassSpeed)
        return std::nullopt;
    const Eigen::Vector2d a = seen.ball;
    const Eigen::Vector2d b = a + seen.ballVelocity * kLookAhead;
    const Eigen::Vector2d d = b - a;
    // Where on the line the robot would meet the ball soonest by stepping sideways.
    const double nearest = std::clamp((self - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    std::optional<Eigen::Vector2d> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int region : mRegions.toList()) {
        const auto part = clip(a, b, mField.regionMin(region), mField.regionMax(region));
        if (!part)
            continue;
        const Eigen::Vector2d p = a + d * std::clamp(nearest, part->first, part->second);
        if ((p - self).norm() < bestDistance) {
            best = p;
            bestDistance = (p - self).norm();
        }
    }
    return best;
}

Eigen::Vector2d Zone::aim(const WorldView &seen, const BodyState &self)
{
    return interception(seen, self.position).value_or(mHome);
}

} // namespace sc::sim
