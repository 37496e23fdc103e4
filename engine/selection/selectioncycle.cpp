// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/selectioncycle.h"

namespace sc {

const std::vector<ApplicablePlan> &SelectionCycle::find(const Situation &situation,
                                                        CheckStats *stats)
{
    return find(mCoach->prepare(situation), stats);
}

const std::vector<ApplicablePlan> &SelectionCycle::find(World world, CheckStats *stats)
{
    mWorld = std::move(world);
    mCoach->applicable(mWorld, mApplicable, stats);
    mAssessed.clear();
    return mApplicable;
}

const std::vector<PlanAssessment> &SelectionCycle::assess()
{
    mCoach->assess(mApplicable, mAssessed);
    return mAssessed;
}

int SelectionCycle::choose(Rng &rng) const
{
    return mCoach->choose(mAssessed, rng);
}

int SelectionCycle::pick(const Situation &situation, Rng &rng)
{
    find(situation);
    assess();
    return choose(rng);
}

void SelectionCycle::estimateChances()
{
    mCoach->estimateSelection(mAssessed);
}

Binding SelectionCycle::bindingOf(int index) const
{
    if (index < 0 || index >= int(mAssessed.size()))
        return {};
    return mCoach->bindingOf(mAssessed[std::size_t(index)].applicable, mWorld);
}

} // namespace sc
