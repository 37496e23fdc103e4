// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/execution/plantimeline.h"
#include "engine/model/opponentprofile.h"
#include "engine/selection/coach.h"
#include "engine/selection/selectioncycle.h"

#include <QString>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace sc {

/// How the simulated team chooses its plan (docs/formats.md, "6. Simulated opponents").
enum class SimulationPolicy
{
    Coach,
    Uniform,
    Weights,
    Oracle,
    /// A reference for the adaptation benchmark, not a way to play a game:
    /// the coach policy told the horizon. It plays and learns as Coach
    /// until the last kCommitEpisodes episodes, then always takes the plan
    /// with the best score on what it has learnt (greedy-mode), still
    /// learning. What it gains over Coach in those episodes is what knowing
    /// when the game ends would be worth.
    Commit
};

/// The episodes at the end of a run in which SimulationPolicy::Commit
/// stops exploring: the window `coach simulate --stats` rates.
inline constexpr int kCommitEpisodes = 100;

/// Whether @p policy is the Coach, learning with its options: Coach, and
/// Commit, which is the Coach until its last episodes.
inline bool isCoachPolicy(SimulationPolicy policy)
{
    return policy == SimulationPolicy::Coach || policy == SimulationPolicy::Commit;
}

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
    /// One entry per episode played: 1 success, 0 failure.
    std::vector<std::uint8_t> outcomes;
    /// One entry per episode played: the true success probability of the
    /// plan chosen (against the opponent of that episode). Its mean is the
    /// policy's expected rate, free of the outcomes' coin flips. Empty
    /// unless Simulator::setRecordChosen(true): 8 bytes an episode.
    std::vector<double> chosenProbabilities;
    bool cancelled = false; ///< the run stopped early; episodes counts those played
    /// With a switching opponent: the episode (0-based) from which the second
    /// profile plays, and the best true rate against it; -1 and 0 without.
    int switchAt = -1;
    double oracleRateAfter = 0;
    double successRate() const { return episodes ? double(successes) / episodes : 0; }
    /// The success rate over episodes [@p begin, @p end) (clamped to those played).
    double rateOver(int begin, int end) const;
    /// The mean of chosenProbabilities over [@p begin, @p end).
    double expectedRateOver(int begin, int end) const;
    /// Episodes played from @p from until the success rate over the last
    /// @p window of them (all at or after @p from) first reaches @p target;
    /// -1 if it never does.
    int episodesToReach(double target, int from = 0, int window = 20) const;
    /// Success rates over @p parts consecutive, equal parts of the episodes
    /// played (fewer parts when there are fewer episodes).
    std::vector<double> curve(int parts) const;
};

/// The chance that every action of a plan succeeds against @p opponent
/// (docs/formats.md, "6. Simulated opponents"): the product over the actions, in the order the
/// timeline plays them, of the opponent's success for the action's target region.
double planSuccessProbability(const PlanTimeline &timeline, const OpponentProfile &opponent);
/// The same over a timeline's actions (PlanTimeline::actions()): what the
/// Simulator plays, so that its true probabilities are this one's.
double planSuccessProbability(const std::vector<PlanTimeline::ActionSpan> &actions,
                              const OpponentProfile &opponent);

/// An episode's outcome from elsewhere than the opponent's rules.
struct PlayedOutcome
{
    Outcome outcome;
    bool learned = true; ///< false: the Coach learns nothing from it (nothing moved)
};
/// Plays one episode of applicable plan @p applicable (an index into
/// Simulator::applicable()) with randomness from @p rng: the seam through
/// which `coach play` and `coach simulate --physics` play the episodes in
/// physics while the policies, the learning and the report stay the
/// Simulator's own.
using OutcomeSource = std::function<PlayedOutcome(int applicable, Rng &rng)>;

/// Reports progress during Simulator::run; returns false to stop the run.
/// Called from the thread that runs the simulation.
using SimulationProgress = std::function<bool(int episodesDone)>;

/// Plays episodes of the plans applicable in one situation against a
/// simulated opponent (docs/formats.md, "6. Simulated opponents"): every action succeeds
/// independently with the probability the opponent's first matching rule gives; the coach policy
/// learns from each outcome exactly as `coach learn` does.
class Simulator
{
public:
    /// @p coach holds the planbase and the memory the coach policy starts
    /// from; the simulator learns into it.
    Simulator(Coach &coach, const Situation &situation, OpponentProfile opponent);

    const std::vector<ApplicablePlan> &applicable() const { return mCycle.applicable(); }
    /// The chance that every action of applicable plan @p i succeeds.
    double trueProbability(int i) const { return mBefore.trueProbability[std::size_t(i)]; }

    /// One episode of applicable plan @p i: its outcome (against the
    /// switched-to opponent when @p switched).
    Outcome play(int i, Rng &rng, bool switched = false) const;
    /// From episode @p atEpisode (0-based) on, the opponent is @p profile:
    /// an opponent that changes (`coach simulate --switch-to P --switch-at N`).
    void setSwitch(const OpponentProfile &profile, int atEpisode);
    /// Where run() takes each episode's outcome from; empty (the default):
    /// play(), the opponent's rules.
    void setOutcomeSource(OutcomeSource source) { mSource = std::move(source); }
    /// Every episode plays applicable plan @p i whatever the policy
    /// (`coach play --plan`); the coach policy still learns. -1: the policy chooses.
    void setOnlyPlan(int i) { mOnly = i; }
    /// Whether run() fills SimulationReport::chosenProbabilities.
    void setRecordChosen(bool record) { mRecordChosen = record; }

    /// Plays @p episodes episodes. @p progress, if given, is called every
    /// @p progressEvery episodes and may stop the run.
    SimulationReport run(SimulationPolicy policy, int episodes, std::uint64_t seed,
                         const SimulationProgress &progress = {}, int progressEvery = 1000);

private:
    int choose(SimulationPolicy policy, Rng &rng, const std::vector<double> &weights, bool switched,
               bool committed);

    /// One action of an applicable plan as the simulated opponent sees it.
    struct Play
    {
        int step = 0;   ///< 1-based
        int action = 0; ///< 1-based within the step
        ActionKind kind = ActionKind::Move;
        double probability = 1;
    };
    /// The plays and true probabilities of every applicable plan against one opponent.
    struct Against
    {
        std::vector<std::vector<Play>> plays; ///< per applicable plan, in order of play
        std::vector<double> trueProbability;
        double best() const;
    };
    Against against(const OpponentProfile &opponent) const;

    Coach &mCoach;
    World mWorld;
    OpponentProfile mOpponent;
    SelectionCycle mCycle; ///< found once; assesses and chooses for the Coach's policies
    std::vector<std::vector<PlanTimeline::ActionSpan>> mSpans; ///< per applicable plan
    Against mBefore;
    std::optional<Against> mAfter; ///< the switched-to opponent
    int mSwitchAt = -1;
    bool mRecordChosen = false;
    OutcomeSource mSource;
    int mOnly = -1;
};

} // namespace sc
