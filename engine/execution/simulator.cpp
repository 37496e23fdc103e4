// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/execution/simulator.h"

#include "engine/execution/plantimeline.h"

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
    case SimulationPolicy::Commit:
        return QStringLiteral("commit");
    }
    return {};
}

std::optional<SimulationPolicy> parsePolicy(QStringView text)
{
    for (auto p : {SimulationPolicy::Coach, SimulationPolicy::Uniform, SimulationPolicy::Weights,
                   SimulationPolicy::Oracle, SimulationPolicy::Commit})
        if (text == policyName(p))
            return p;
    return std::nullopt;
}

Simulator::Simulator(Coach &coach, const Situation &situation, OpponentProfile opponent)
    : mCoach(coach), mWorld(coach.prepare(situation)), mOpponent(std::move(opponent)), mCycle(coach)
{
    mCycle.find(mWorld);
    for (const ApplicablePlan &a : mCycle.applicable()) {
        // Where every action plays, from the one model of the plan over time.
        const Binding binding = mCoach.bindingOf(a, mWorld);
        const PlanTimeline timeline(mCoach.planbase().plans[a.plan], mWorld.field, a.variant,
                                    &situation, &binding);
        mSpans.push_back(timeline.actions());
    }
    mBefore = against(mOpponent);
}

Simulator::Against Simulator::against(const OpponentProfile &opponent) const
{
    Against out;
    for (const auto &spans : mSpans) {
        std::vector<Play> plays;
        plays.reserve(spans.size());
        for (const PlanTimeline::ActionSpan &span : spans)
            plays.push_back({span.step, span.action + 1, span.kind,
                             opponent.successFor(span.kind, span.targetRegion, span.fromRegion)});
        out.plays.push_back(std::move(plays));
        out.trueProbability.push_back(planSuccessProbability(spans, opponent));
    }
    return out;
}

double Simulator::Against::best() const
{
    return trueProbability.empty()
               ? 0
               : *std::max_element(trueProbability.begin(), trueProbability.end());
}

void Simulator::setSwitch(const OpponentProfile &profile, int atEpisode)
{
    mAfter = against(profile);
    mSwitchAt = atEpisode;
}

double planSuccessProbability(const std::vector<PlanTimeline::ActionSpan> &actions,
                              const OpponentProfile &opponent)
{
    double p = 1;
    for (const PlanTimeline::ActionSpan &span : actions)
        p *= opponent.successFor(span.kind, span.targetRegion, span.fromRegion);
    return p;
}

double planSuccessProbability(const PlanTimeline &timeline, const OpponentProfile &opponent)
{
    return planSuccessProbability(timeline.actions(), opponent);
}

std::vector<double> SimulationReport::curve(int parts) const
{
    const qint64 n = qint64(outcomes.size());
    parts = int(std::min<qint64>(parts, n));
    std::vector<double> rates;
    rates.reserve(std::size_t(parts));
    for (int w = 0; w < parts; ++w)
        rates.push_back(rateOver(int(n * w / parts), int(n * (w + 1) / parts)));
    return rates;
}

double SimulationReport::rateOver(int begin, int end) const
{
    begin = std::max(begin, 0);
    end = std::min(end, int(outcomes.size()));
    int successes = 0;
    for (int e = begin; e < end; ++e)
        successes += outcomes[std::size_t(e)];
    return end > begin ? double(successes) / (end - begin) : 0;
}

double SimulationReport::expectedRateOver(int begin, int end) const
{
    begin = std::max(begin, 0);
    end = std::min(end, int(chosenProbabilities.size()));
    double sum = 0;
    for (int e = begin; e < end; ++e)
        sum += chosenProbabilities[std::size_t(e)];
    return end > begin ? sum / (end - begin) : 0;
}

int SimulationReport::episodesToReach(double target, int from, int window) const
{
    int successes = 0;
    for (int e = std::max(from, 0); e < int(outcomes.size()); ++e) {
        successes += outcomes[std::size_t(e)];
        if (e - window >= from)
            successes -= outcomes[std::size_t(e - window)];
        if (e - from + 1 >= window && successes >= target * window - 1e-9)
            return e - from + 1;
    }
    return -1;
}

Outcome Simulator::play(int i, Rng &rng, bool switched) const
{
    const Against &opponent = switched && mAfter ? *mAfter : mBefore;
    for (const Play &play : opponent.plays[std::size_t(i)])
        if (play.kind != ActionKind::Move && !(rng.uniform() < play.probability))
            return Outcome::failed(play.step, play.action);
    return Outcome::success();
}

namespace {

/// The multiplicative-weights baseline (docs/formats.md, "6. Simulated opponents"): draw in
/// proportion to the weights.
int drawByWeight(const std::vector<double> &weights, Rng &rng)
{
    double total = 0;
    for (double w : weights)
        total += w;
    double u = rng.uniform() * total;
    for (int i = 0; i < int(weights.size()); ++i) {
        if (u < weights[std::size_t(i)])
            return i;
        u -= weights[std::size_t(i)];
    }
    return int(weights.size()) - 1;
}

/// SimulationReport::windows: the success rates over five equal parts of
/// the @p asked episodes, episode e in part e * 5 / asked (so part w begins
/// at the first e with e * 5 >= w * asked), each rated over those of its
/// episodes that were played (0 when none was). The parts are those of the
/// episodes asked for, not of those played as curve()'s are: a cancelled
/// run leaves its last windows empty.
std::vector<double> windowRates(const SimulationReport &report, int asked)
{
    constexpr int kWindows = 5;
    const auto begin = [asked](int w) {
        return int((qint64(w) * asked + kWindows - 1) / kWindows);
    };
    std::vector<double> rates;
    rates.reserve(kWindows);
    for (int w = 0; w < kWindows; ++w)
        rates.push_back(report.rateOver(begin(w), begin(w + 1)));
    return rates;
}

void updateWeight(std::vector<double> &weights, int chosen, bool success)
{
    constexpr double kEta = 0.3;
    weights[std::size_t(chosen)] *= success ? 1 + kEta : 1 - kEta;
    // Only ratios matter: rescale before the weights under- or overflow.
    const double top = *std::max_element(weights.begin(), weights.end());
    if (top < 1e-100 || top > 1e100)
        for (double &w : weights)
            w /= top;
}

} // namespace

int Simulator::choose(SimulationPolicy policy, Rng &rng, const std::vector<double> &weights,
                      bool switched, bool committed)
{
    const int n = int(mCycle.applicable().size());
    switch (policy) {
    case SimulationPolicy::Coach:
    case SimulationPolicy::Commit:
        mCycle.assess();
        return committed ? Coach::bestScore(mCycle.assessed()) : mCycle.choose(rng);
    case SimulationPolicy::Uniform:
        return std::min(n - 1, int(rng.uniform() * n));
    case SimulationPolicy::Weights:
        return drawByWeight(weights, rng);
    case SimulationPolicy::Oracle:
        break;
    }
    // The oracle knows the opponent, and when it changes.
    const std::vector<double> &truth = (switched && mAfter ? *mAfter : mBefore).trueProbability;
    return int(std::max_element(truth.begin(), truth.end()) - truth.begin());
}

SimulationReport Simulator::run(SimulationPolicy policy, int episodes, std::uint64_t seed,
                                const SimulationProgress &progress, int progressEvery)
{
    SimulationReport report;
    report.policy = policy;
    // Found again: context records need where the actions play, and the
    // options may have changed since the simulator was made.
    const std::vector<ApplicablePlan> &applicable = mCycle.find(mWorld);
    const int n = int(applicable.size());
    for (int i = 0; i < n; ++i)
        report.plans.push_back(
            {applicable[std::size_t(i)].plan, mBefore.trueProbability[std::size_t(i)], 0, 0});
    report.oracleRate = mBefore.best();
    if (mAfter) {
        report.switchAt = mSwitchAt;
        report.oracleRateAfter = mAfter->best();
    }
    if (n == 0 || episodes <= 0) {
        report.episodes = std::max(episodes, 0);
        report.windows = windowRates(report, 0);
        return report;
    }

    Rng rng(seed);
    std::vector<double> weights(std::size_t(n), 1.0);
    report.outcomes.reserve(std::size_t(episodes));
    if (mRecordChosen)
        report.chosenProbabilities.reserve(std::size_t(episodes));
    for (int e = 0; e < episodes; ++e) {
        if (progress && progressEvery > 0 && e % progressEvery == 0 && e > 0 && !progress(e)) {
            report.cancelled = true;
            break;
        }
        const bool switched = mAfter && e >= mSwitchAt;
        const bool committed =
            policy == SimulationPolicy::Commit && e >= episodes - kCommitEpisodes;
        const int chosen = mOnly >= 0 ? mOnly : choose(policy, rng, weights, switched, committed);
        const PlayedOutcome played =
            mSource ? mSource(chosen, rng) : PlayedOutcome{play(chosen, rng, switched)};
        const Outcome &outcome = played.outcome;
        const bool success = outcome.isSuccess();
        if (isCoachPolicy(policy) && played.learned)
            SelectionCycle::learn(mCoach, applicable[std::size_t(chosen)], outcome);
        if (policy == SimulationPolicy::Weights)
            updateWeight(weights, chosen, success);
        report.successes += success;
        ++report.plans[std::size_t(chosen)].chosen;
        report.plans[std::size_t(chosen)].successes += success;
        report.outcomes.push_back(success);
        if (mRecordChosen)
            report.chosenProbabilities.push_back(
                (switched ? *mAfter : mBefore).trueProbability[std::size_t(chosen)]);
    }
    report.episodes = int(report.outcomes.size());
    report.windows = windowRates(report, episodes);
    if (progress && !report.cancelled)
        progress(report.episodes);
    return report;
}

} // namespace sc
