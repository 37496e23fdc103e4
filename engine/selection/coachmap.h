// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/selection/coach.h"

#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace sc {

/// What the Coach would make of one region as the ball carrier's position.
struct CoachMapCell
{
    int region = 0;         ///< 1..80
    int top = -1;           ///< plan index with the highest probability (first in planbase order on
                            ///< a tie), -1 if none applicable
    double probability = 0; ///< its probability
    std::vector<PlanAssessment> plans; ///< the applicable plans' assessments in planbase order
};

/// The Coach map (docs/formats.md, "What would the Coach pick here"): region by region, what the
/// Coach would pick.
struct CoachMap
{
    int ballCarrierId = -1;
    std::array<CoachMapCell, kRegionCount> cells; ///< cells[r - 1] is region r
};

/// For each region: the ball carrier and the ball moved to the region's centre, everything else
/// fixed, assessed exactly as Coach::assess does, with the probabilities of
/// the coach's selection rule (Coach::estimateSelection). nullopt (with @p error) when the
/// situation has no ball carrier.
std::optional<CoachMap> computeCoachMap(const Coach &coach, const Situation &situation,
                                        QString *error);

} // namespace sc
