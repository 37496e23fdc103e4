// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/episode/episodesource.h"

namespace sc::sim {

EpisodeSource::EpisodeSource(Coach &coach, const Situation &start,
                             std::optional<OpponentProfile> opponent, const EpisodeOptions &options)
    : mCoach(coach), mStart(start), mOpponent(std::move(opponent)), mOptions(options)
{
}

OutcomeSource EpisodeSource::sourceFor(const Simulator &simulator)
{
    return [this, &simulator](int i, Rng &rng) {
        // One number of the run's generator seeds the whole episode.
        return play(simulator.applicable()[std::size_t(i)], rng.next());
    };
}

PlayedOutcome EpisodeSource::play(const ApplicablePlan &plan, std::uint64_t seed)
{
    if (onStart)
        onStart();
    const Episode episode(mCoach, mStart, mOpponent ? &*mOpponent : nullptr, mOptions);
    const EpisodeResult result = episode.play(plan, seed, onFrame);
    mPlayed.push_back({plan.plan, plan.variant, result});
    if (onEnd)
        onEnd(mPlayed.back());
    return {result.end.outcome, result.end.learned()};
}

} // namespace sc::sim
