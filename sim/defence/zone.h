// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "engine/model/regionset.h"
#include "sim/defence/controller.h"

#include <optional>

namespace sc::sim {

/// Zonal defence: holds the centre of its regions and, when the ball moves
/// through them (a pass, a loose ball), steps onto the ball's line at the
/// point of it inside the zone nearest the robot. Balls whose line misses
/// the zone leave it at home.
class Zone : public Controller
{
public:
    /// Slower balls are rolling out, not passes to cut out.
    static constexpr double kPassSpeed = 500; ///< mm/s
    /// How far ahead a ball's line is followed, s.
    static constexpr double kLookAhead = 3;

    Zone(const Field &field, Limits limits, const RegionSet &regions);
    Eigen::Vector2d aim(const WorldView &seen, const BodyState &self) override;

    /// The mean of the zone's region centres, where it stands with no pass on.
    const Eigen::Vector2d &home() const { return mHome; }
    /// The point of the ball's line inside the zone nearest @p self, if the
    /// ball is moving through the zone.
    std::optional<Eigen::Vector2d> interception(const WorldView &seen,
                                                const Eigen::Vector2d &self) const;

private:
    Field mField;
    RegionSet mRegions;
    Eigen::Vector2d mHome;
};

} // namespace sc::sim
