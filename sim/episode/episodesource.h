// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/execution/simulator.h"
#include "engine/model/opponentprofile.h"
#include "sim/episode/episode.h"

#include <functional>
#include <optional>
#include <vector>

namespace sc::sim {

/// One episode as it was played.
struct PlayedEpisode
{
    int plan = -1;   ///< planbase index
    int variant = 0; ///< 0-based
    EpisodeResult result;
};

/// Episodes in physics as the Simulator's outcome source (`coach play`,
/// `coach simulate --physics`): the Simulator's policy chooses, an Episode
/// plays the plan, PlanRun's end is the outcome the policy learns from
/// (nothing when PlanRun says it is not learned).
class EpisodeSource
{
public:
    /// @p coach must outlive the source; @p opponent: its defence (nullopt: the default one).
    EpisodeSource(Coach &coach, const Situation &start, std::optional<OpponentProfile> opponent,
                  const EpisodeOptions &options);

    /// The outcome source of @p simulator (whose applicable plans it plays);
    /// both must outlive the source returned.
    OutcomeSource sourceFor(const Simulator &simulator);

    std::function<void()> onStart;                    ///< before each episode
    FrameSink onFrame;                                ///< each frame of an episode
    std::function<void(const PlayedEpisode &)> onEnd; ///< after each episode

    const std::vector<PlayedEpisode> &played() const { return mPlayed; }
    /// The field the episodes play on.
    Field field() const { return mStart.field.value_or(mCoach.planbase().effectiveField()); }

private:
    PlayedOutcome play(const ApplicablePlan &plan, std::uint64_t seed);

    Coach &mCoach;
    Situation mStart;
    std::optional<OpponentProfile> mOpponent;
    EpisodeOptions mOptions;
    std::vector<PlayedEpisode> mPlayed;
};

} // namespace sc::sim
