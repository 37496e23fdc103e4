// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "sim/defence/controller.h"

#include <optional>

namespace sc::sim {

/// Keeps goal at x = +length/2: on a line a little in front of the goal
/// line, between the ball and the goal centre, clamped to the goal mouth.
/// A shot (the ball moving towards the goal mouth at kShotSpeed or more)
/// sends it to where the ball crosses its line instead.
class Keeper : public Controller
{
public:
    /// Slower balls are passes or rolling balls the keeper just follows.
    static constexpr double kShotSpeed = 1000; ///< mm/s

    /// @p offLine: how far in front of the goal line it stands, mm.
    Keeper(const Field &field, Limits limits, double offLine);
    Eigen::Vector2d aim(const WorldView &seen, const BodyState &self) override;

    /// The keeper's line, x in mm.
    double lineX() const { return mField.length / 2 - mOffLine; }
    /// @p y within the goal mouth, less a robot radius at each post.
    double clampToMouth(double y) const;

private:
    /// Where a shot crosses the keeper's line (y), if the ball is one.
    std::optional<double> shotCrossing(const WorldView &seen) const;

    Field mField;
    double mOffLine;
};

} // namespace sc::sim
