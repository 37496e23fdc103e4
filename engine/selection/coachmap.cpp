// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/coachmap.h"

namespace sc {

std::optional<CoachMap> computeCoachMap(const Coach &coach, const Situation &situation,
                                        QString *error)
{
    // One world for all 80 cells: only the carrier's position and region
    // change. The ball is not part of the world; the carrier stays the
    // carrier wherever it goes (docs/formats.md, "What would the Coach pick here").
    World world = coach.prepare(situation);
    const int carrier = world.ballCarrier;
    if (carrier < 0) {
        if (error)
            *error = QStringLiteral("the situation has no ball carrier (no <ballcarrier> and no "
                                    "own robot within 200 mm of the ball)");
        return std::nullopt;
    }
    CoachMap map;
    map.ballCarrierId = world.ownIds[std::size_t(carrier)];
    std::vector<ApplicablePlan> plans;
    for (int region = 1; region <= kRegionCount; ++region) {
        const Vec2 centre = world.field.regionCenter(region);
        world.ownPositions[std::size_t(carrier)] = centre;
        world.ownRegions[std::size_t(carrier)] = world.field.regionAt(centre);
        CoachMapCell &cell = map.cells[std::size_t(region - 1)];
        cell.region = region;
        coach.applicable(world, plans);
        coach.assess(plans, cell.plans);
        coach.estimateSelection(cell.plans); // the options' rule; the paper's: unchanged
        for (const PlanAssessment &a : cell.plans) {
            if (cell.top < 0 || a.probability > cell.probability) {
                cell.top = a.applicable.plan;
                cell.probability = a.probability;
            }
        }
    }
    return map;
}

} // namespace sc
