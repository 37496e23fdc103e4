// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/execution/planrun.h"
#include "engine/model/opponentprofile.h"
#include "engine/selection/coach.h"
#include "sim/physics/physicsoptions.h"
#include "sim/robotcommand.h"

#include <cstdint>
#include <functional>

namespace sc::sim {

struct EpisodeOptions
{
    PhysicsOptions physics;
    PlayOptions play;      ///< how PlanRun judges the plan (stepTimeout: --step-timeout)
    double frameRate = 60; ///< Hz: vision frames, PlanRun updates and control periods
    /// mm: the standard deviation of each robot's start position around the
    /// situation's, so that episodes from one seed differ.
    double startNoise = 10;
};

/// How one episode ended.
struct EpisodeResult
{
    PlayEnd end;
    int step = 1;       ///< 1-based step the episode ended in
    int action = 1;     ///< 1-based action of that step (the one that failed, else its last)
    double seconds = 0; ///< game time
};

/// Sees every vision frame of an episode (the recorder).
using FrameSink = std::function<void(const WorldView &view)>;

/// Plays one plan in physics from a situation (docs/simulation.md,
/// "Episodes"): the situation's robots and ball in a PhysicsWorld, our
/// ball carrier holding the ball at its dribbler; every vision frame the
/// simulated world becomes a Situation that the engine's PlanRun judges as
/// it judges a game, PlanSkills drives our robots and Defence theirs. The
/// episode ends when PlanRun says so; nothing here decides an outcome.
class Episode
{
public:
    /// @p coach and @p opponent (nullptr: the default defence) must outlive the episode.
    Episode(Coach &coach, const Situation &start, const OpponentProfile *opponent,
            const EpisodeOptions &options);

    /// Plays @p selected (found in @p start) with every random choice from
    /// @p seed; @p sink, if given, sees each frame.
    EpisodeResult play(const ApplicablePlan &selected, std::uint64_t seed,
                       const FrameSink &sink = {}) const;

    /// The Situation the engine sees in @p view.
    Situation situationOf(const WorldView &view) const;
    const Field &field() const { return mField; }

private:
    Coach &mCoach;
    Situation mStart;
    Field mField;
    const OpponentProfile *mOpponent;
    EpisodeOptions mOptions;
};

} // namespace sc::sim
