// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/outcome.h"
#include "engine/selection/coach.h"

#include <optional>

namespace sc {

/// When a chance to score has arisen: the ball carrier is within `range`
/// of the opponent goal centre and at least one of `lanes` shooting lanes,
/// from the ball carrier to points spread across the goal mouth, has no
/// opponent centre within `clearance` of it.
struct GoalOpportunityRule
{
    bool enabled = true;
    double range = 3000;    ///< mm
    double clearance = 150; ///< mm: robot radius (90) plus ball radius (21) plus margin
    int lanes = 7;

    /// In running play only (World::gameState).
    bool holds(const World &world) const;
};

/// Executes a selected plan step by step (paper §4.3), fed with successive
/// situations by the agent software, and reports how it ended to the
/// experts exactly as `coach learn` does.
///
/// - It moves to step k+1 when step k+1's ball-carrier conditions hold and
///   so do its other conditions (binding any roles the step introduces).
/// - It aborts when step k+1's ball-carrier conditions hold but its other
///   conditions do not: the ball carrier does not wait for the others.
///   A step with no `ballcarrier` condition is entered once all its
///   conditions hold and never aborts the plan.
/// - It stops with a goal opportunity when GoalOpportunityRule holds while
///   the current step has no goalshot of its own.
/// - The agent reports a failed action (actionFailed), the completion of
///   the last step (completed()) and a goal scored for us (goalScored()).
class Executor
{
public:
    enum class Event
    {
        None,
        Advanced,
        /// feed(world, Violations::Report) only: the next step's ball-carrier
        /// conditions hold, its others do not; the plan goes on.
        Violated,
        Aborted,
        GoalOpportunity,
        Failed,
        Succeeded
    };

    /// Whether the executor teaches the Coach the outcome itself when the
    /// plan ends (the paper), or leaves it to the caller, who decides from
    /// what it saw whether the outcome is worth learning (PlanRun).
    enum class Learning
    {
        OnFinish,
        ByCaller
    };

    /// Starts at step 1. @p coach learns the outcome when the plan ends (with
    /// Learning::OnFinish) and must outlive the executor.
    Executor(Coach &coach, ApplicablePlan selected, GoalOpportunityRule rule = {},
             Learning learning = Learning::OnFinish);

    /// What a violated step does: abort the plan (the paper, and every
    /// simulated world), or only say so, for a live world, where a condition
    /// may fail for a frame or two of vision noise and the caller decides how
    /// long a violation is tolerated.
    enum class Violations
    {
        Abort,
        Report
    };

    Event feed(const Situation &situation);
    Event feed(const World &world, Violations violations = Violations::Abort);
    /// Action @p action (1-based) of the current step failed.
    Event actionFailed(int action);
    /// The actions of the current step are done; ends the plan with success
    /// when it is the last step, otherwise changes nothing.
    Event completed();
    /// A goal was scored for us while the plan ran: ends it with success,
    /// whichever step it had reached (the live Coach sees the score change).
    Event goalScored();
    /// Ends the plan now as aborted after the last completed step (for
    /// time-outs and interruptions decided by the agent).
    Event abort();
    /// Ends the plan now with @p outcome, as its caller saw it end (a pass
    /// intercepted, a shot saved); Failed or Succeeded by its kind.
    Event end(const Outcome &outcome);

    int plan() const { return mSelected.plan; }
    int currentStep() const { return mStep; } ///< 1-based
    int stepCount() const;
    bool isFinished() const { return mOutcome.has_value(); }
    const std::optional<Outcome> &outcome() const { return mOutcome; }
    const std::vector<int> &robotOfRole() const { return mSelected.robotOfRole; }
    Binding binding(const World &world) const { return mCoach.bindingOf(mSelected, world); }
    /// The plan, its variant and the robots bound so far (for Coach::learn).
    const ApplicablePlan &selected() const { return mSelected; }

private:
    Event finish(Outcome outcome, Event event);
    bool currentStepShoots() const;

    Coach &mCoach;
    ApplicablePlan mSelected;
    GoalOpportunityRule mRule;
    Learning mLearning = Learning::OnFinish;
    ConsistencyChecker mChecker;
    int mStep = 1;
    std::optional<Outcome> mOutcome;
    std::vector<int> mScratch;
};

} // namespace sc
