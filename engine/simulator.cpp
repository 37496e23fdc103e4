// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/simulator.h"

#include <algorithm>

namespace sc {

QString policyName(SimulationPolicy policy)
{
    switch (policy) {
    case SimulationPolicy::Coach:
        return QStringLiteral("coach");
    case SimulationPolicy::Uniform:
        return QStringLiteral("uniform");
    case SimulationPolicy::Weights:
        return QStringLiteral("weights");
    case SimulationPolicy::Oracle:
        return QStringLiteral("oracle");
    }
    return {};
}

std::optional<SimulationPolicy> parsePolicy(QStringView text)
{
    for (auto p : {SimulationPolicy::Coach, SimulationPolicy::Uniform, SimulationPolicy::Weights,
                   SimulationPolicy::Oracle})
        if (text == policyName(p))
            return p;
    return std::nullopt;
}

Simulator::Simulator(Coach &coach, const Situation &situation, OpponentProfile opponent)
    : mCoach(coach), mWorld(coach.prepare(situation)), mOpponent(std::move(opponent))
{
    mApplicable = mCoach.applicable(mWorld);
    for (int i = 0; i < int(mApplicable.size()); ++i) {
        double p = 1;
        walk(i, nullptr, &p);
        mTrueProbability.push_back(p);
    }
}

Outcome Simulator::walk(int i, Rng *rng, double *probability) const
{
    const ApplicablePlan &a = mApplicable[i];
    const Plan &plan = mCoach.planbase().plans[a.plan];
    const CompiledPlan &cp = mCoach.compiled(a.plan);
    // Every role's position region: its robot's, or for a role that only a
    // later step binds, the first region the coach drew for it.
    std::vector<int> where(cp.roles.size(), 0);
    for (int r = 0; r < int(cp.roles.size()); ++r)
        if (a.robotOfRole[r] >= 0)
            where[r] = mWorld.ownRegions[a.robotOfRole[r]];
    for (const Step &s : plan.steps)
        for (const Condition &c : s.conditions)
            if (const auto *p = std::get_if<PlayerCondition>(&c);
                p && !where[cp.roleIndex(p->role)])
                where[cp.roleIndex(p->role)] = p->regions.first();
    for (int r = 0; r < int(where.size()); ++r)
        if (!where[r])
            where[r] = mWorld.ballCarrierRegion();

    for (int s = 0; s < int(plan.steps.size()); ++s) {
        const auto &actions = plan.steps[s].actions;
        for (int j = 0; j < int(actions.size()); ++j) {
            const Action &act = actions[j];
            const ActionKind kind = actionKind(act);
            const int actor = cp.roleIndex(actingRole(act));
            int target = 0;
            int moves = -1; // the role whose position changes on success
            switch (kind) {
            case ActionKind::Dribble:
            case ActionKind::Move:
                target = actionTargetRegion(act);
                moves = actor;
                break;
            case ActionKind::Pass:
                target = where[cp.roleIndex(std::get<PassAction>(act).to)];
                break;
            case ActionKind::Goalshot:
                target = where[actor];
                break;
            }
            const double p = kind == ActionKind::Move ? 1.0 : mOpponent.successFor(kind, target);
            if (probability)
                *probability *= p;
            if (rng && kind != ActionKind::Move && !(rng->uniform() < p))
                return Outcome::failed(s + 1, j + 1);
            if (moves >= 0)
                where[moves] = target;
        }
    }
    return Outcome::success();
}

Outcome Simulator::play(int i, Rng &rng) const
{
    return walk(i, &rng, nullptr);
}

SimulationReport Simulator::run(SimulationPolicy policy, int episodes, std::uint64_t seed)
{
    SimulationReport report;
    report.policy = policy;
    report.episodes = episodes;
    const int n = int(mApplicable.size());
    for (int i = 0; i < n; ++i)
        report.plans.push_back({mApplicable[i].plan, mTrueProbability[i], 0, 0});
    if (n > 0)
        report.oracleRate = *std::max_element(mTrueProbability.begin(), mTrueProbability.end());
    constexpr int kWindows = 5;
    std::vector<int> windowSuccesses(kWindows, 0), windowEpisodes(kWindows, 0);
    if (n == 0 || episodes <= 0) {
        report.windows.assign(kWindows, 0);
        return report;
    }

    Rng rng(seed);
    std::vector<double> weights(n, 1.0);
    constexpr double kEta = 0.3;
    const int best = int(std::max_element(mTrueProbability.begin(), mTrueProbability.end()) -
                         mTrueProbability.begin());
    std::vector<PlanAssessment> assessed;
    for (int e = 0; e < episodes; ++e) {
        int chosen = 0;
        switch (policy) {
        case SimulationPolicy::Coach:
            mCoach.assess(mApplicable, assessed);
            chosen = Coach::draw(assessed, rng);
            break;
        case SimulationPolicy::Uniform:
            chosen = std::min(n - 1, int(rng.uniform() * n));
            break;
        case SimulationPolicy::Weights: {
            double total = 0;
            for (double w : weights)
                total += w;
            double u = rng.uniform() * total;
            chosen = n - 1;
            for (int i = 0; i < n; ++i) {
                if (u < weights[i]) {
                    chosen = i;
                    break;
                }
                u -= weights[i];
            }
            break;
        }
        case SimulationPolicy::Oracle:
            chosen = best;
            break;
        }
        const Outcome outcome = play(chosen, rng);
        const bool success = outcome.isSuccess();
        if (policy == SimulationPolicy::Coach)
            mCoach.learn(mApplicable[chosen].plan, outcome);
        if (policy == SimulationPolicy::Weights) {
            weights[chosen] *= success ? 1 + kEta : 1 - kEta;
            // Only ratios matter: rescale before the weights under- or overflow.
            const double top = *std::max_element(weights.begin(), weights.end());
            if (top < 1e-100 || top > 1e100)
                for (double &w : weights)
                    w /= top;
        }
        report.successes += success;
        ++report.plans[chosen].chosen;
        report.plans[chosen].successes += success;
        const int w = int(qint64(e) * kWindows / episodes);
        ++windowEpisodes[w];
        windowSuccesses[w] += success;
    }
    for (int w = 0; w < kWindows; ++w)
        report.windows.push_back(windowEpisodes[w] ? double(windowSuccesses[w]) / windowEpisodes[w]
                                                   : 0);
    return report;
}

} // namespace sc
