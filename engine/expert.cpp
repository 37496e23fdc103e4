// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/expert.h"

#include "engine/compiledplan.h"
#include "engine/memory.h"
#include "engine/planbase.h"

namespace sc {

double Expert::assess(const Plan &plan, const CompiledPlan &compiled, const CoachMemory &memory,
                      Factors factors) const
{
    double value = 1;
    const QString table = name();
    for (const RecordUse &use : recordsFor(plan, compiled)) {
        const double estimate = Beta22(memory.record(table, use.key), factors).mode();
        for (int i = 0; i < use.uses; ++i)
            value *= estimate;
    }
    return value;
}

std::vector<RecordUse> ActionExpert::recordsFor(const Plan &, const CompiledPlan &compiled) const
{
    const int uses = compiled.actionCounts[int(mKind)];
    if (uses == 0)
        return {};
    return {{name(), uses}};
}

void ActionExpert::learn(const Plan &plan, const Outcome &outcome, CoachMemory &memory) const
{
    const int steps = int(plan.steps.size());
    int lastSuccessStep = steps; // steps 1..lastSuccessStep count as successes
    switch (outcome.kind) {
    case Outcome::Kind::Success:
        break;
    case Outcome::Kind::GoalOpportunity:
        lastSuccessStep = outcome.step > 0 ? outcome.step : steps;
        break;
    case Outcome::Kind::Failed:
        lastSuccessStep = outcome.step - 1;
        break;
    case Outcome::Kind::Aborted:
        lastSuccessStep = outcome.step;
        break;
    }
    Record *record = nullptr;
    auto rec = [&]() -> Record & {
        if (!record)
            record = &memory.recordRef(name(), name());
        return *record;
    };
    for (int s = 0; s < std::min(lastSuccessStep, steps); ++s)
        for (const Action &a : plan.steps[s].actions)
            if (actionKind(a) == mKind)
                Record::countOne(rec().success);
    if (outcome.kind == Outcome::Kind::Failed && outcome.step >= 1 && outcome.step <= steps) {
        const auto &actions = plan.steps[outcome.step - 1].actions;
        if (outcome.action >= 1 && outcome.action <= int(actions.size()) &&
            actionKind(actions[outcome.action - 1]) == mKind)
            Record::countOne(rec().failure);
    }
}

std::vector<RecordUse> StandardExpert::recordsFor(const Plan &plan, const CompiledPlan &) const
{
    return {{plan.name, 1}};
}

void StandardExpert::learn(const Plan &plan, const Outcome &outcome, CoachMemory &memory) const
{
    Record &r = memory.recordRef(name(), plan.name);
    if (outcome.isSuccess())
        Record::countOne(r.success);
    else
        Record::countOne(r.failure);
}

std::vector<std::unique_ptr<Expert>> makeStandardExperts()
{
    std::vector<std::unique_ptr<Expert>> experts;
    experts.push_back(std::make_unique<ActionExpert>(ActionKind::Dribble));
    experts.push_back(std::make_unique<ActionExpert>(ActionKind::Pass));
    experts.push_back(std::make_unique<ActionExpert>(ActionKind::Goalshot));
    experts.push_back(std::make_unique<StandardExpert>());
    return experts;
}

void learnOutcome(const std::vector<std::unique_ptr<Expert>> &experts, const Plan &plan,
                  const Outcome &outcome, CoachMemory &memory)
{
    for (const auto &e : experts)
        e->learn(plan, outcome, memory);
}

} // namespace sc
