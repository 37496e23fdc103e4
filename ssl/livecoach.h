// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/coach.h"
#include "engine/executor.h"
#include "engine/plantimeline.h"
#include "engine/rng.h"
#include "ssl/gamestatetracker.h"
#include "ssl/refereestate.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace sc::ssl {

/// One action of the current step, for the team's software.
struct PlannedAction
{
    ActionKind kind = ActionKind::Move;
    QString role;
    int robot = -1;             ///< the robot id bound to the role, -1 if none
    std::optional<Vec2> target; ///< where it goes, planbase coordinates (mm)
};

/// What the Coach decided for one frame.
struct Decision
{
    /// The Coach runs: the ball is in play, or a set piece is prepared or
    /// taken (gameState is set then).
    bool running = false;
    std::optional<GameState> gameState; ///< GameStateTracker's; none while play is stopped
    std::optional<int> command;         ///< the referee command; none before the first message
    std::optional<int> ballCarrier;     ///< own robot id by the 200 mm rule
    std::vector<int> applicable;        ///< plan indices in planbase order; empty while idle
    int plan = -1;                      ///< the plan under way, -1 for none
    int step = 0;                       ///< its current step, 1-based
    int variant = 0;                    ///< the plan's consistent variant, 1-based
    Binding binding;                    ///< role -> robot id of the plan under way
    /// The current step's actions, from the engine's PlanTimeline of the
    /// plan as bound (set when the plan starts or its step advances).
    std::vector<PlannedAction> actions;
    std::optional<Outcome> finished; ///< set on the frame a plan ended

    /// Whether a timeline line is due: the command, the ball carrier, the
    /// applicable set, the plan or the step differ.
    bool differsFrom(const Decision &o) const
    {
        return command != o.command || ballCarrier != o.ballCarrier || applicable != o.applicable ||
               plan != o.plan || step != o.step;
    }
};

struct LiveCoachOptions
{
    /// A plan whose current step has lasted this long (s) is aborted: its
    /// next step's conditions did not come about in time.
    double stepTimeout = 10;
    /// A plan whose next step's ball-carrier conditions hold while its other
    /// conditions do not is aborted once that has lasted this long (s); 0
    /// aborts on the first such frame, as the Executor does everywhere else.
    double violationTimeout = 0;
    /// Play is running once a free kick is taken (the ball moved 50 mm), as
    /// the league's rules have it, rather than only after NORMAL_START or
    /// FORCE_START as contract §10 does (GameStateTracker).
    bool playOnAfterFreeKick = false;
    std::uint64_t seed = 0; ///< of the draws, so that a replay is repeatable
    GoalOpportunityRule goalOpportunity;
};

/// How often a plan was applicable (frames), picked and ended each way.
struct PlanCounts
{
    std::int64_t applicable = 0;
    std::int64_t picked = 0;
    std::int64_t succeeded = 0; ///< success or goal opportunity
    std::int64_t failed = 0;    ///< aborted or failed
};

/// The Coach's cycle in a running game, one call per merged vision frame:
/// while the ball is in play or a set piece is prepared or taken
/// (GameStateTracker; the world's game state decides which plans apply:
/// set plays in set pieces, the others in running play) it finds the
/// applicable plans, picks one when none runs (Coach::assess and
/// Coach::draw) and executes it with the engine's Executor: a step
/// advances when the next step's conditions hold; the plan aborts when the
/// Executor says so (after LiveCoachOptions::violationTimeout of violation),
/// when a step outlasts LiveCoachOptions::stepTimeout (a kick-off or
/// penalty being prepared does not count) or
/// when the referee stops play or when a robot bound to a role is no longer
/// seen (the Executor binds roles to robot indices, which shift then); it
/// succeeds when our score goes up or a
/// goal opportunity arises. Every outcome is learnt into the Coach's memory.
/// Otherwise it idles.
class LiveCoach
{
public:
    LiveCoach(Coach &coach, TeamColor ours, LiveCoachOptions options = {});

    /// @p t in seconds (any origin, increasing).
    const Decision &update(double t, const Situation &situation,
                           const std::optional<RefereeState> &referee);

    const Decision &decision() const { return mDecision; }
    const std::vector<PlanCounts> &counts() const { return mCounts; }
    const Coach &coach() const { return mCoach; }
    const World &world() const { return mWorld; }

private:
    void end(Executor::Event event);
    void runPlan(double t, const Situation &situation);
    /// Remembers which robot ids the roles are bound to.
    void noteBinding(const Situation &situation);
    bool bindingIntact() const;

    Coach &mCoach;
    TeamColor mOurs;
    LiveCoachOptions mOptions;
    GameStateTracker mGameState;
    Rng mRng;
    World mWorld;
    std::vector<ApplicablePlan> mApplicable;
    std::vector<PlanAssessment> mAssessed;
    std::optional<Executor> mExecutor;
    int mVariant = 0;           ///< 0-based, of the plan under way
    std::vector<int> mBoundIds; ///< robot id per role, -1 when unbound
    double mStepSince = 0;
    std::optional<double> mViolatedSince; ///< since when the next step is violated
    std::optional<std::uint32_t> mOurScore;
    Decision mDecision;
    std::vector<PlanCounts> mCounts;
};

} // namespace sc::ssl
