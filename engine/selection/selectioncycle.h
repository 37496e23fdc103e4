// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/selection/coach.h"
#include "engine/selection/rng.h"

#include <vector>

namespace sc {

/// The Coach's selection cycle (docs/architecture.md, "A decision"): the
/// world prepared from a situation, the applicable plans (lookup, then the
/// consistency check), their assessment by the experts, one chosen by the
/// Coach's selection rule (CoachOptions::selection), and, once its
/// execution ended, the outcome learned with its context records. Every
/// caller that picks a plan (TeamCoach, the live Coach, `coach pick`, the
/// simulator, the Strategist's Coach panel) runs this cycle, so none of them
/// can pick or learn by a rule of its own. The buffers are reused from cycle
/// to cycle: no allocation once warm. One cycle belongs to one thread.
class SelectionCycle
{
public:
    explicit SelectionCycle(const Coach &coach) : mCoach(&coach) {}

    /// Prepares @p situation and finds the applicable plans.
    const std::vector<ApplicablePlan> &find(const Situation &situation,
                                            CheckStats *stats = nullptr);
    /// The same in a world already prepared (its game state set).
    const std::vector<ApplicablePlan> &find(World world, CheckStats *stats = nullptr);
    /// Assesses what the last find() found.
    const std::vector<PlanAssessment> &assess();
    /// Chooses among the assessed plans by the Coach's selection rule: an
    /// index into assessed(), -1 when none is applicable.
    int choose(Rng &rng) const;
    /// find(), assess() and choose() at once.
    int pick(const Situation &situation, Rng &rng);
    /// Sets each assessed plan's probability to its chance of being chosen
    /// by the rule (Coach::estimateSelection; the paper's: unchanged).
    void estimateChances();

    const Coach &coach() const { return *mCoach; }
    const World &world() const { return mWorld; }
    const std::vector<ApplicablePlan> &applicable() const { return mApplicable; }
    const std::vector<PlanAssessment> &assessed() const { return mAssessed; }
    /// Role names to robot ids of assessed plan @p index.
    Binding bindingOf(int index) const;

    /// Learns how an execution of @p plan (found by a cycle) ended: every
    /// expert, and the plan's context records when the Coach keeps them.
    static void learn(Coach &coach, const ApplicablePlan &plan, const Outcome &outcome)
    {
        coach.learn(plan, outcome);
    }

private:
    const Coach *mCoach;
    World mWorld;
    std::vector<ApplicablePlan> mApplicable;
    std::vector<PlanAssessment> mAssessed;
};

} // namespace sc
