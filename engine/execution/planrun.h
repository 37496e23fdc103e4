// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/execution/ballwatcher.h"
#include "engine/execution/executor.h"
#include "engine/execution/playevent.h"
#include "engine/model/binding.h"

#include <optional>
#include <vector>

namespace sc {

/// How a plan under way is judged while robots play it (docs/ssl.md, "What
/// the live Coach learns from"). The speeds give each step the time its
/// actions need: a step's budget is the sum over its actions of
/// reactionTime plus the action's distance at its speed (a goalshot takes
/// shotTime), plus slack.
struct PlayOptions
{
    double stepTimeout = 10;   ///< s a step may last at most
    double robotSpeed = 1500;  ///< mm/s, a move's average speed from standing
    double dribbleSpeed = 800; ///< mm/s, the ball carrier dribbling
    double passSpeed = 2500;   ///< mm/s, the ball of a pass
    double shotTime = 1.0;     ///< s for a goalshot to be taken
    double reactionTime = 0.5; ///< s before each action starts
    double slack = 1.0;        ///< s over the whole step
    /// A plan whose ball and own robots all stayed within this (mm) of where
    /// they were at the pick has changed nothing: its end is not learned.
    /// Above vision's noise (jitter, cameras that disagree: tens of mm),
    /// below any action of a plan (a region is 900 × 750 mm).
    double movedDistance = 150;
    /// Abort once the next step has been violated this long (s; 0: on the
    /// first such frame) instead of once the current step outlasted its
    /// budget while violated.
    std::optional<double> violationTimeout;
    GoalOpportunityRule goalOpportunity;
};

/// How a plan ended and whether the Coach may learn from it.
struct PlayEnd
{
    enum class NotLearned
    {
        No,           ///< learned
        ByCause,      ///< the referee stopped play, a bound robot vanished
        SameFrame,    ///< the plan ended in the frame it started
        NothingMoved, ///< ball and robots stayed where they were at the pick
        RateLimit     ///< more outcomes than a game can have (LiveCoach)
    };

    Outcome outcome;
    PlayCause cause = PlayCause::Completed;
    NotLearned notLearned = NotLearned::No;
    int plan = -1;

    bool learned() const { return notLearned == NotLearned::No; }
    /// "stopped", "same-frame", "nothing-moved", "rate-limit"; empty when learned.
    static QString notLearnedName(NotLearned why);
};

/// One plan under way in a world seen frame by frame (a game, a log, a
/// simulation): the engine's Executor moves it from step to step, and what
/// is seen to happen ends it (BallWatcher):
///
/// - the ball into the opponents' goal: success (goal);
/// - an opponent takes the ball, or touches it while no own robot holds it
///   (touched(), from a world that knows its contacts): the step's ball
///   action failed (intercepted; saved during a shot);
/// - an own robot the plan did not pass to takes it: failed (lost);
/// - the ball leaves the field: failed (out; missed during a shot);
/// - the last step's pass received, or its moves and dribbles given their
///   time with the ball still ours: success (completed);
/// - the next step's conditions violated after the current step's actions
///   had their time (PlayOptions): aborted (violated);
/// - a step longer than PlayOptions::stepTimeout: aborted (timeout);
/// - a goal opportunity (GoalOpportunityRule) that arises during the plan
///   (it did not hold at the pick, or stopped holding since) while the
///   current step has no goalshot: the Coach orders a shot (isShooting());
///   the shot's own end decides, crediting only the steps completed.
///
/// Nothing is learned from a plan that ends in the frame it started or
/// while nothing moved. The Coach learns nothing itself: the caller calls
/// learn() for an end it keeps.
class PlanRun
{
public:
    PlanRun(Coach &coach, const ApplicablePlan &selected, double t, const Situation &situation,
            const World &world, const PlayOptions &options);

    /// One frame (@p t in s, increasing); the end when the plan ended on it.
    std::optional<PlayEnd> update(double t, const Situation &situation, const World &world);
    /// Robot @p by touched the ball since the last frame, as a world that
    /// knows its contacts says (BallWatcher::touched): an opponent's touch
    /// of a ball no own robot holds ends the plan on the next update() as
    /// if it had taken the ball (intercepted; saved during a shot).
    void touched(const BallWatcher::Holder &by) { mBall.touched(by); }
    /// Ends the plan from outside, learning nothing (Stopped, Vanished).
    PlayEnd stop(PlayCause cause);
    /// The referee gave us a goal while the plan ran: success (goal).
    PlayEnd goalScored();
    /// The current step starts counting again at @p t (a kick-off being
    /// prepared: the kick may not be taken yet).
    void holdStep(double t) { mStepSince = t; }
    /// Teaches the Coach @p end's outcome (context records included).
    void learn(const PlayEnd &end);

    int plan() const { return mExecutor.plan(); }
    int step() const { return mExecutor.currentStep(); }
    int variant() const { return mExecutor.selected().variant; }
    /// A goal opportunity arose: the ball carrier is to shoot now.
    bool isShooting() const { return mShooting; }
    /// Seconds the current step's actions are given (PlayOptions).
    double stepBudget() const { return mBudget; }
    const Executor &executor() const { return mExecutor; }

private:
    PlayEnd finish(const Outcome &outcome, PlayCause cause);
    std::optional<PlayEnd> ballEvents(const BallWatcher::Change &change, bool advanced);
    std::optional<PlayEnd> stepEvents(double t, const World &world, Executor::Event event);
    void startStep(double t, const Situation &situation, const World &world);
    void noteMovement(const Situation &situation);
    /// 1-based index of the current step's pass, dribble or goalshot; 0 if none.
    int ballAction() const;
    bool currentStepHas(ActionKind kind) const;
    /// The robot id the current step passes to, -1 if it has no pass.
    int receiverId() const;
    /// The robot id that plays the current step's ball action, -1 if none.
    int ballActorId() const;
    bool shotUnderWay() const { return mShooting || currentStepHas(ActionKind::Goalshot); }
    Outcome failure() const;

    Coach &mCoach;
    PlayOptions mOptions;
    Executor mExecutor;
    BallWatcher mBall;
    Binding mBinding; ///< role -> robot id, as bound so far
    double mStepSince = 0;
    std::optional<double> mViolatedSince; ///< since when the next step is violated
    double mBudget = 0;
    bool mPassReceived = false; ///< the current step's pass reached its receiver
    int mLastReceiver = -1;     ///< the receiver of the step before's pass
    bool mChanceHeld = false;   ///< the goal opportunity held on the last frame
    bool mShooting = false;
    int mFrames = 0; ///< frames since the pick
    bool mMoved = false;
    std::optional<Vec2> mBallAtPick;
    std::vector<Robot> mOwnAtPick;
};

} // namespace sc
