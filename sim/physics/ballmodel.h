// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/physics/physicsoptions.h"

namespace sc::sim {

/// How far and how long a kicked ball runs under the physics world's
/// friction (PhysicsOptions): sliding from the kick speed down to 5/7 of
/// it, then rolling. The skills aim their passes by it, so that the kick
/// they ask for is the one that arrives.
class BallModel
{
public:
    explicit BallModel(const PhysicsOptions &options) : mOptions(options) {}

    /// mm a ball kicked at @p v0 (mm/s) runs until its speed is @p v1 (< v0).
    double distance(double v0, double v1) const;
    /// The kick speed (mm/s, at most maxKickSpeed) for a ball that is still
    /// @p arrival mm/s fast after @p distance mm.
    double kickSpeedFor(double distance, double arrival) const;
    /// s a ball kicked at @p v0 needs for @p distance mm (infinite if it stops before).
    double timeFor(double v0, double distance) const;

private:
    PhysicsOptions mOptions;
};

} // namespace sc::sim
