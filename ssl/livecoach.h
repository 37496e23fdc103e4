// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/execution/planrun.h"
#include "engine/execution/plantimeline.h"
#include "engine/selection/coach.h"
#include "engine/selection/rng.h"
#include "engine/selection/selectioncycle.h"
#include "ssl/gamestatetracker.h"
#include "ssl/refereestate.h"

#include <cstdint>
#include <map>
#include <memory>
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

/// What the live Coach decided for one frame of a game: the plan under way,
/// its step and actions, and how a plan ended. (An embedding team's
/// TeamCoach answers with sc::Decision, one pick in one situation.)
struct LiveDecision
{
    /// The Coach runs: the ball is in play, or a set piece is prepared or
    /// taken (gameState is set then).
    bool running = false;
    /// The world is not complete yet (a camera or the field still unknown):
    /// the Coach waits before it decides anything.
    bool waiting = false;
    std::optional<GameState> gameState; ///< GameStateTracker's; none while play is stopped
    std::optional<int> command;         ///< the referee command; none before the first message
    std::optional<int> ballCarrier;     ///< own robot id by the 200 mm rule
    std::vector<int> applicable;        ///< plan indices in planbase order; empty while idle
    int plan = -1;                      ///< the plan under way, -1 for none
    int step = 0;                       ///< its current step, 1-based
    int variant = 0;                    ///< the plan's consistent variant, 1-based
    /// A goal opportunity arose during the plan: the ball carrier is to shoot.
    bool shoot = false;
    Binding binding; ///< role -> robot id of the plan under way
    /// The current step's actions, from the engine's PlanTimeline of the
    /// plan as bound, on the field as it is now; a pass aims at where its
    /// receiver stands on this frame.
    std::vector<PlannedAction> actions;
    std::optional<PlayEnd> ended; ///< set on the frame a plan ended: how and whether it was learned

    /// Whether a timeline line is due: the command, the ball carrier, the
    /// applicable set, the plan, the step or the order to shoot differ, or
    /// a plan ended.
    bool differsFrom(const LiveDecision &o) const
    {
        return command != o.command || ballCarrier != o.ballCarrier || applicable != o.applicable ||
               plan != o.plan || step != o.step || shoot != o.shoot || ended.has_value();
    }
};

struct LiveCoachOptions
{
    /// How a plan under way is judged: step timeout, the time steps are
    /// given, the goal opportunity rule.
    PlayOptions play;
    /// Play is running once a free kick is taken (the ball moved 50 mm), as
    /// the league's rules have it, rather than only after NORMAL_START or
    /// FORCE_START (GameStateTracker).
    bool playOnAfterFreeKick = false;
    std::uint64_t seed = 0; ///< of the draws, so that a replay is repeatable
    /// At most this many outcomes are learned per minute of game, at most
    /// kOutcomeBurst of them at once (docs/ssl.md says why); the others
    /// end their plans unlearned (rate-limit).
    double maxOutcomesPerMinute = 12;
    static constexpr double kOutcomeBurst = 3;
};

/// How often a plan was applicable (frames), picked and ended each way.
struct PlanCounts
{
    std::int64_t applicable = 0;
    std::int64_t picked = 0;
    std::int64_t succeeded = 0; ///< learned successes
    std::int64_t failed = 0;    ///< learned failures
    std::int64_t unlearned = 0; ///< ends learned from nothing (stopped, nothing moved, ...)
    std::map<PlayCause, std::int64_t> causes; ///< every end by its cause
};

/// The Coach's cycle in a running game, one call per merged vision frame.
/// While the world is complete (every camera and the field known) and the
/// ball is in play or a set piece is prepared or taken (GameStateTracker;
/// the game state decides which plans apply: set plays in set pieces, the
/// others in running play) it finds the applicable plans, picks one when
/// none runs (the engine's SelectionCycle: the Coach's selection rule)
/// and plays it as a PlanRun: the engine's Executor moves it from step to
/// step, and what is seen to happen ends it (a pass received or
/// intercepted, a shot that scores or is saved, the ball out or lost). A
/// referee stop or a bound robot no longer seen ends it unlearned, and so
/// does a plan in which nothing moved. A goal for us (the referee's score)
/// ends it with success. Learned outcomes go into the Coach's memory, at
/// most LiveCoachOptions::maxOutcomesPerMinute. Otherwise it idles.
class LiveCoach
{
public:
    LiveCoach(Coach &coach, TeamColor ours, LiveCoachOptions options = {});
    ~LiveCoach();

    /// @p t in seconds (any origin, increasing). @p complete: every camera
    /// and the field are known (WorldModel); until then the Coach waits.
    const LiveDecision &update(double t, const Situation &situation,
                               const std::optional<RefereeState> &referee, bool complete = true);

    const LiveDecision &decision() const { return mDecision; }
    const std::vector<PlanCounts> &counts() const { return mCounts; }
    const Coach &coach() const { return mCoach; }
    const World &world() const { return mWorld; }

private:
    void end(PlayEnd end);
    void play(double t, const Situation &situation);
    void pick(double t, const Situation &situation);
    /// The current step's actions and where they go on the field as it is.
    void noteActions(const Situation &situation);
    void aimPasses(const Situation &situation);
    bool bindingIntact() const;
    bool takeOutcomeToken(double t);

    Coach &mCoach;
    TeamColor mOurs;
    LiveCoachOptions mOptions;
    GameStateTracker mGameState;
    Rng mRng;
    World mWorld;
    SelectionCycle mCycle; ///< finds (every frame), assesses and chooses (on a pick)
    std::unique_ptr<PlanRun> mRun;
    std::vector<int> mBoundIds; ///< robot id per role, -1 when unbound
    int mActionsStep = 0;       ///< the step and field noteActions() saw
    Field mActionsField;
    std::optional<std::uint32_t> mOurScore;
    double mTokens = LiveCoachOptions::kOutcomeBurst;
    std::optional<double> mTokensAt;
    double mNow = 0;
    LiveDecision mDecision;
    std::vector<PlanCounts> mCounts;
};

} // namespace sc::ssl
