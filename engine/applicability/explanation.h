// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/selection/coach.h"

#include <QString>

#include <vector>

namespace sc {

/// Why one variant has no consistent binding (docs/formats.md, "Why a plan is not applicable").
struct VariantExplanation
{
    int variant = -1;   ///< 0-based
    int condition = -1; ///< 0-based document index of the first condition k such that conditions
                        ///< 0..k have no consistent binding together; -1 when the variant is
                        ///< consistent
    QString kind;       ///< element name of condition k: "ballcarrier", "player", "passlinefree",
                        ///< "free", "opponents", "teammates", "gamestate"; also "gamestate" with
                        ///< condition -1 when the variant has no gamestate condition and the game
                        ///< is not running (see runningOnly)
    QString text;       ///< a sentence for a coach, without the "variant N:" prefix
    /// No condition fails: the variant has no gamestate condition, so it
    /// applies in running play only, and the game is in a set piece.
    bool runningOnly = false;

    bool isConsistent() const { return condition < 0 && !runningOnly; }
};

struct PlanExplanation
{
    int plan = -1;
    std::vector<VariantExplanation> variants;
};

/// Every variant of @p plan explained in @p world. @p plan indexes
/// coach.planbase().plans; @p world comes from coach.prepare(). Uses the
/// Coach's compiled plans and a ConsistencyChecker of its own: as
/// thread-safe as Coach::applicable().
PlanExplanation explainPlan(const Coach &coach, int plan, const World &world);

/// Every plan of the planbase that is not in @p applicable, in planbase
/// order (also plans that are not possibly applicable).
std::vector<PlanExplanation> explainNotApplicable(const Coach &coach, const World &world,
                                                  const std::vector<ApplicablePlan> &applicable);

} // namespace sc
