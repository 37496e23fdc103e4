// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/coach.h"

#include "engine/execution/plantimeline.h"
#include "engine/selection/thompsonsampler.h"

namespace sc {

Coach::Coach(Planbase planbase, CheckOptions options)
    : mPlanbase(std::move(planbase)), mExperts(makeStandardExperts()), mChecker(options)
{
    mCompiled.reserve(mPlanbase.plans.size());
    for (int p = 0; p < int(mPlanbase.plans.size()); ++p) {
        const CompiledPlan &cp = mCompiled.emplace_back(CompiledPlan::compile(mPlanbase.plans[p]));
        for (int s = 0; s < kGameStateCount; ++s)
            if (cp.gameStates.contains(GameState(s)))
                for (int r : cp.ballCarrierRegions.toList())
                    mPlansByRegion[std::size_t(s)][std::size_t(r)].push_back(p);
    }
}

Factors Coach::thompsonFactors() const
{
    if (mOptions.sharpen <= 0)
        return mOptions.factors;
    const double w = mOptions.thompsonWeight(mMemory.observations(StandardExpert::tableName()));
    return {mOptions.factors.success * w, mOptions.factors.failure * w};
}

const std::vector<int> &Coach::possiblyApplicable(const World &world) const
{
    return mPlansByRegion[std::size_t(world.gameState)][std::size_t(world.ballCarrierRegion())];
}

bool Coach::variantConsistent(int plan, int variant, const World &world,
                              std::vector<int> &robotOfRole, CheckStats *stats) const
{
    const CompiledPlan &cp = mCompiled[plan];
    robotOfRole.assign(cp.roles.size(), -1);
    return mChecker.check(cp.variants[variant], world, robotOfRole, stats);
}

void Coach::applicable(const World &world, std::vector<ApplicablePlan> &out,
                       CheckStats *stats) const
{
    std::size_t n = 0;
    for (int p : possiblyApplicable(world)) {
        if (out.size() <= n)
            out.emplace_back();
        ApplicablePlan &a = out[n];
        const CompiledPlan &cp = mCompiled[p];
        std::uint64_t budget = mChecker.options().nodeBudget; // one per plan and cycle
        for (int v = 0; v < int(cp.variants.size()); ++v) {
            a.robotOfRole.assign(cp.roles.size(), -1);
            const CheckResult r =
                mChecker.checkBounded(cp.variants[v], world, a.robotOfRole, budget, stats);
            if (r == CheckResult::Consistent) {
                a.plan = p;
                a.variant = v;
                a.contexts.reset();
                if (mOptions.context)
                    a.contexts = std::make_shared<const ActionContexts>(contextsOf(a, world));
                ++n;
                break;
            }
            if (r == CheckResult::BudgetExhausted) {
                // Not proven this cycle: treated as not applicable, and said so.
                if (stats) {
                    ++stats->budgetExhausted;
                    stats->exhaustedPlans.push_back(p);
                }
                break;
            }
        }
    }
    out.resize(n);
}

std::vector<ApplicablePlan> Coach::applicable(const World &world, CheckStats *stats) const
{
    std::vector<ApplicablePlan> out;
    applicable(world, out, stats);
    return out;
}

void Coach::assess(const std::vector<ApplicablePlan> &plans, std::vector<PlanAssessment> &out) const
{
    out.resize(plans.size());
    double total = 0;
    for (std::size_t i = 0; i < plans.size(); ++i) {
        PlanAssessment &a = out[i];
        a.applicable = plans[i];
        a.experts.resize(mExperts.size());
        const Plan &plan = mPlanbase.plans[plans[i].plan];
        const CompiledPlan &cp = mCompiled[plans[i].plan];
        a.score = 1;
        for (std::size_t e = 0; e < mExperts.size(); ++e) {
            a.experts[e] =
                mExperts[e]->assess(plan, cp, mMemory, mOptions.factors, plans[i].contexts.get());
            a.score *= a.experts[e];
        }
        total += a.score;
    }
    for (PlanAssessment &a : out)
        a.probability = total > 0 ? a.score / total : 1.0 / double(out.size());
}

std::vector<PlanAssessment> Coach::assess(const std::vector<ApplicablePlan> &plans) const
{
    std::vector<PlanAssessment> out;
    assess(plans, out);
    return out;
}

std::vector<double> Coach::assessPlan(const Plan &plan) const
{
    // The experts read the plan's name and its action counts only.
    CompiledPlan counts;
    counts.actionCounts = CompiledPlan::countActions(plan);
    std::vector<double> values;
    for (const auto &e : mExperts)
        values.push_back(e->assess(plan, counts, mMemory, mOptions.factors));
    return values;
}

int Coach::choose(const std::vector<PlanAssessment> &assessments, Rng &rng) const
{
    if (assessments.empty())
        return -1;
    switch (mOptions.selection) {
    case SelectionRule::Proportional:
        break;
    case SelectionRule::GreedyMode:
        return bestScore(assessments);
    case SelectionRule::Thompson:
        return ThompsonSampler(*this, assessments).choose(rng);
    }
    return draw(assessments, rng);
}

int Coach::bestScore(const std::vector<PlanAssessment> &assessments)
{
    int best = assessments.empty() ? -1 : 0;
    for (int i = 1; i < int(assessments.size()); ++i)
        if (assessments[std::size_t(i)].score > assessments[std::size_t(best)].score)
            best = i;
    return best;
}

void Coach::estimateSelection(std::vector<PlanAssessment> &assessments) const
{
    if (assessments.empty() || mOptions.selection == SelectionRule::Proportional)
        return;
    if (mOptions.selection == SelectionRule::GreedyMode) {
        const int best = bestScore(assessments);
        for (int i = 0; i < int(assessments.size()); ++i)
            assessments[std::size_t(i)].probability = i == best ? 1 : 0;
        return;
    }
    Rng rng(mOptions.sampleSeed);
    const std::vector<double> p =
        ThompsonSampler(*this, assessments).estimate(std::max(1, mOptions.samples), rng);
    for (std::size_t i = 0; i < assessments.size(); ++i)
        assessments[i].probability = p[i];
}

int Coach::draw(const std::vector<PlanAssessment> &assessments, Rng &rng)
{
    if (assessments.empty())
        return -1;
    return drawAt(assessments, rng.uniform());
}

int Coach::drawAt(const std::vector<PlanAssessment> &assessments, double u)
{
    if (assessments.empty())
        return -1;
    double cumulative = 0;
    for (int i = 0; i < int(assessments.size()); ++i) {
        cumulative += assessments[i].probability;
        if (u < cumulative)
            return i;
    }
    return int(assessments.size()) - 1; // rounding left u just above the sum
}

Binding Coach::bindingOf(const ApplicablePlan &plan, const World &world) const
{
    Binding b;
    const CompiledPlan &cp = mCompiled[plan.plan];
    for (int r = 0; r < int(cp.roles.size()) && r < int(plan.robotOfRole.size()); ++r)
        if (plan.robotOfRole[r] >= 0)
            b.insert(cp.roles[r], world.ownIds[plan.robotOfRole[r]]);
    return b;
}

void Coach::learn(int plan, const Outcome &outcome)
{
    learn(plan, outcome, nullptr);
}

void Coach::learn(const ApplicablePlan &plan, const Outcome &outcome)
{
    learn(plan.plan, outcome, plan.contexts.get());
}

void Coach::learn(int plan, const Outcome &outcome, const ActionContexts *contexts)
{
    const Plan &p = mPlanbase.plans[std::size_t(plan)];
    bool changed = false;
    if (mOptions.detectChange) {
        // The plan's own record, before this outcome, is what it predicted.
        const Record own = mMemory.record(StandardExpert().name(), p.name);
        changed = mChangeDetector.observe(p.name, Beta22(own, mOptions.factors).mode(),
                                          own.success + own.failure, outcome.isSuccess());
    }
    learnOutcome(mExperts, p, outcome, mMemory, {contexts, mOptions.discount});
    if (changed)
        ChangeDetector::forget(mMemory);
}

ActionContexts Coach::contextsOf(const ApplicablePlan &plan, const World &world) const
{
    // The timeline places bound roles at their robots: a situation with the
    // world's own robots where the world has them, the carrier explicit.
    Situation s;
    for (std::size_t i = 0; i < world.ownIds.size(); ++i)
        s.own.push_back({world.ownIds[i], world.ownPositions[i], world.ownRegions[i]});
    if (world.ballCarrier >= 0)
        s.ballCarrierId = world.ownIds[std::size_t(world.ballCarrier)];
    const Binding binding = bindingOf(plan, world);
    const Plan &p = mPlanbase.plans[std::size_t(plan.plan)];
    const PlanTimeline timeline(p, world.field, plan.variant, &s, &binding);
    return actionContextsOf(p, timeline);
}

} // namespace sc
