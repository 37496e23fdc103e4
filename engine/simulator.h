// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/coach.h"
#include "engine/opponentprofile.h"

#include <QString>

#include <optional>
#include <vector>

namespace sc {

/// How the simulated team chooses its plan (contract §7).
enum class SimulationPolicy
{
    Coach,
    Uniform,
    Weights,
    Oracle
};

QString policyName(SimulationPolicy policy);
std::optional<SimulationPolicy> parsePolicy(QStringView text);

struct SimulationReport
{
    SimulationPolicy policy = SimulationPolicy::Coach;
    int episodes = 0;
    int successes = 0;
    double oracleRate = 0;       ///< the highest true success probability
    std::vector<double> windows; ///< success rates over five equal parts
    struct PlanStats
    {
        int plan = -1;
        double trueProbability = 0;
        int chosen = 0;
        int successes = 0;
    };
    std::vector<PlanStats> plans; ///< the applicable plans, in planbase order
    double successRate() const { return episodes ? double(successes) / episodes : 0; }
};

/// Plays episodes of the plans applicable in one situation against a
/// simulated opponent (contract §7): every action succeeds independently
/// with the probability the opponent's first matching rule gives; the coach
/// policy learns from each outcome exactly as `coach learn` does.
class Simulator
{
public:
    /// @p coach holds the planbase and the memory the coach policy starts
    /// from; the simulator learns into it.
    Simulator(Coach &coach, const Situation &situation, OpponentProfile opponent);

    const std::vector<ApplicablePlan> &applicable() const { return mApplicable; }
    /// The chance that every action of applicable plan @p i succeeds.
    double trueProbability(int i) const { return mTrueProbability[i]; }

    /// One episode of applicable plan @p i: its outcome.
    Outcome play(int i, Rng &rng) const;
    SimulationReport run(SimulationPolicy policy, int episodes, std::uint64_t seed);

private:
    /// Walks the plan's actions; with @p rng draws each one, without it
    /// multiplies the probabilities (assuming every action succeeds).
    Outcome walk(int i, Rng *rng, double *probability) const;

    Coach &mCoach;
    World mWorld;
    OpponentProfile mOpponent;
    std::vector<ApplicablePlan> mApplicable;
    std::vector<double> mTrueProbability;
};

} // namespace sc
