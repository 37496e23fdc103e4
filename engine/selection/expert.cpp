// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/expert.h"

#include "engine/applicability/compiledplan.h"
#include "engine/model/planbase.h"
#include "engine/selection/memory.h"

#include <algorithm>

namespace sc {

double Expert::estimate(const RecordUse &use, const CoachMemory &memory, Factors factors) const
{
    const Record kindWide = memory.record(name(), use.key);
    if (use.context.isEmpty())
        return Beta22(kindWide, factors).mode();
    return blendedEstimate(memory.record(name(), use.context), kindWide, factors);
}

double Expert::assess(const Plan &plan, const CompiledPlan &compiled, const CoachMemory &memory,
                      Factors factors, const ActionContexts *contexts) const
{
    double value = 1;
    for (const RecordUse &use : recordsFor(plan, compiled, contexts)) {
        const double e = estimate(use, memory, factors);
        for (int i = 0; i < use.uses; ++i)
            value *= e;
    }
    return value;
}

std::vector<RecordUse> ActionExpert::recordsFor(const Plan &plan, const CompiledPlan &compiled,
                                                const ActionContexts *contexts) const
{
    const int uses = compiled.actionCounts[int(mKind)];
    if (uses == 0)
        return {};
    if (!contexts)
        return {{name(), uses, {}}};
    std::vector<RecordUse> out; // one use per distinct context, in order of play
    for (std::size_t s = 0; s < plan.steps.size() && s < contexts->size(); ++s) {
        const auto &actions = plan.steps[s].actions;
        for (std::size_t a = 0; a < actions.size() && a < (*contexts)[s].size(); ++a) {
            if (actionKind(actions[a]) != mKind)
                continue;
            const QString &context = (*contexts)[s][a];
            auto same = std::find_if(out.begin(), out.end(),
                                     [&](const RecordUse &u) { return u.context == context; });
            if (same != out.end())
                ++same->uses;
            else
                out.push_back({name(), 1, context});
        }
    }
    return out;
}

namespace {

/// The records one outcome updates, each discounted once, when first touched.
class RecordUpdater
{
public:
    RecordUpdater(CoachMemory &memory, const QString &table, double discount)
        : mMemory(memory), mTable(table), mDiscount(discount)
    {
    }
    Record &operator()(const QString &key)
    {
        Record &r = mMemory.recordRef(mTable, key);
        if (std::find(mTouched.begin(), mTouched.end(), key) == mTouched.end()) {
            mTouched.push_back(key);
            r.discount(mDiscount);
        }
        return r;
    }

private:
    CoachMemory &mMemory;
    const QString &mTable;
    double mDiscount;
    std::vector<QString> mTouched;
};

/// Steps 1..n of the plan whose actions count a success (docs/formats.md, "5. Assessment and
/// learning").
int lastSuccessStep(const Plan &plan, const Outcome &outcome)
{
    const int steps = int(plan.steps.size());
    switch (outcome.kind) {
    case Outcome::Kind::Success:
        return steps;
    case Outcome::Kind::GoalOpportunity:
        return outcome.step > 0 ? outcome.step : steps;
    case Outcome::Kind::Failed:
        return outcome.step - 1;
    case Outcome::Kind::Aborted:
        return outcome.step;
    }
    return steps;
}

} // namespace

std::vector<Observation> ActionExpert::observations(const Plan &plan, const Outcome &outcome,
                                                    const ActionContexts *contexts) const
{
    const int steps = int(plan.steps.size());
    const QString table = name();
    // The context of action a of step s, empty when there is none.
    auto context = [&](int s, int a) -> QString {
        if (!contexts || s >= int(contexts->size()) || a >= int((*contexts)[std::size_t(s)].size()))
            return {};
        return (*contexts)[std::size_t(s)][std::size_t(a)];
    };
    std::vector<Observation> out;
    auto count = [&](int s, int a, bool success) {
        out.push_back({table, success});
        if (const QString c = context(s, a); !c.isEmpty())
            out.push_back({c, success});
    };
    for (int s = 0; s < std::min(lastSuccessStep(plan, outcome), steps); ++s) {
        const auto &actions = plan.steps[std::size_t(s)].actions;
        for (int a = 0; a < int(actions.size()); ++a)
            if (actionKind(actions[std::size_t(a)]) == mKind)
                count(s, a, true);
    }
    if (outcome.kind == Outcome::Kind::Failed && outcome.step >= 1 && outcome.step <= steps) {
        const auto &actions = plan.steps[outcome.step - 1].actions;
        if (outcome.action >= 1 && outcome.action <= int(actions.size()) &&
            actionKind(actions[outcome.action - 1]) == mKind)
            count(outcome.step - 1, outcome.action - 1, false);
    }
    return out;
}

std::vector<RecordUse> StandardExpert::recordsFor(const Plan &plan, const CompiledPlan &,
                                                  const ActionContexts *) const
{
    return {{plan.name, 1, {}}};
}

std::vector<Observation> StandardExpert::observations(const Plan &plan, const Outcome &outcome,
                                                      const ActionContexts *) const
{
    return {{plan.name, outcome.isSuccess()}};
}

void Expert::learn(const Plan &plan, const Outcome &outcome, CoachMemory &memory,
                   const LearnOptions &options) const
{
    const QString table = name();
    RecordUpdater update(memory, table, options.discount);
    for (const Observation &o : observations(plan, outcome, options.contexts))
        Record::countOne(o.success ? update(o.key).success : update(o.key).failure);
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
                  const Outcome &outcome, CoachMemory &memory, const LearnOptions &options)
{
    for (const auto &e : experts)
        e->learn(plan, outcome, memory, options);
}

} // namespace sc
