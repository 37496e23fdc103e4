// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/thompsonsampler.h"

#include "engine/selection/betasampling.h"
#include "engine/selection/coach.h"

namespace sc {

ThompsonSampler::ThompsonSampler(const Coach &coach, const std::vector<PlanAssessment> &assessments)
    : mFactors(coach.thompsonFactors())
{
    for (const PlanAssessment &a : assessments) {
        const Plan &plan = coach.planbase().plans[std::size_t(a.applicable.plan)];
        std::vector<Term> terms;
        for (const auto &expert : coach.experts()) {
            const QString table = expert->name();
            for (const RecordUse &use : expert->recordsFor(plan, coach.compiled(a.applicable.plan),
                                                           a.applicable.contexts.get())) {
                // A context record use samples the context record alone.
                const QString &key = use.context.isEmpty() ? use.key : use.context;
                terms.push_back({indexOf(table, key, coach), use.uses});
            }
        }
        mPlans.push_back(std::move(terms));
    }
}

int ThompsonSampler::indexOf(const QString &table, const QString &key, const Coach &coach)
{
    for (int i = 0; i < int(mKeys.size()); ++i)
        if (mKeys[std::size_t(i)].first == table && mKeys[std::size_t(i)].second == key)
            return i;
    mKeys.emplace_back(table, key);
    mRecords.emplace_back(coach.memory().record(table, key), mFactors);
    return int(mKeys.size()) - 1;
}

int ThompsonSampler::choose(Rng &rng)
{
    if (mPlans.empty())
        return -1;
    mSamples.resize(mRecords.size());
    for (std::size_t r = 0; r < mRecords.size(); ++r)
        mSamples[r] = sampleBeta(mRecords[r].alpha(), mRecords[r].beta(), rng);
    int best = -1;
    double bestScore = -1;
    for (int p = 0; p < int(mPlans.size()); ++p) {
        double score = 1;
        for (const Term &t : mPlans[std::size_t(p)]) {
            const double theta = mSamples[std::size_t(t.record)];
            for (int u = 0; u < t.uses; ++u)
                score *= theta;
        }
        if (score > bestScore) {
            best = p;
            bestScore = score;
        }
    }
    return best;
}

std::vector<double> ThompsonSampler::estimate(int samples, Rng &rng)
{
    std::vector<double> wins(mPlans.size(), 0);
    for (int i = 0; i < samples; ++i)
        if (const int c = choose(rng); c >= 0)
            wins[std::size_t(c)] += 1;
    for (double &w : wins)
        w /= samples;
    return wins;
}

} // namespace sc
