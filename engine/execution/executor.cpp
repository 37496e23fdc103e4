// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/execution/executor.h"

namespace sc {

bool GoalOpportunityRule::holds(const World &world) const
{
    // A set piece not yet taken is no chance the plan made: the kicker
    // stands where the referee put the ball.
    if (!enabled || world.ballCarrier < 0 || world.gameState != GameState::Running)
        return false;
    const Vec2 &shooter = world.ownPositions[world.ballCarrier];
    const Vec2 goal = world.field.opponentGoal();
    if ((shooter - goal).squaredNorm() > range * range)
        return false;
    const double half = world.field.goalWidth / 2 * 0.9; // aim inside the posts
    const double clearance2 = clearance * clearance;
    for (int i = 0; i < lanes; ++i) {
        const double t = lanes > 1 ? double(i) / (lanes - 1) : 0.5;
        const Vec2 target(goal.x(), -half + 2 * half * t);
        bool free = true;
        for (const Vec2 &o : world.opponentPositions) {
            if (squaredDistanceToSegment(o, shooter, target) <= clearance2) {
                free = false;
                break;
            }
        }
        if (free)
            return true;
    }
    return false;
}

Executor::Executor(Coach &coach, ApplicablePlan selected, GoalOpportunityRule rule,
                   Learning learning)
    : mCoach(coach), mSelected(std::move(selected)), mRule(rule), mLearning(learning)
{
    mSelected.robotOfRole.resize(mCoach.compiled(mSelected.plan).roles.size(), -1);
}

int Executor::stepCount() const
{
    return int(mCoach.planbase().plans[mSelected.plan].steps.size());
}

bool Executor::currentStepShoots() const
{
    const auto &steps = mCoach.planbase().plans[mSelected.plan].steps;
    if (mStep < 1 || mStep > int(steps.size()))
        return false; // only an invalid plan has no steps
    for (const Action &a : steps[mStep - 1].actions)
        if (actionKind(a) == ActionKind::Goalshot)
            return true;
    return false;
}

Executor::Event Executor::feed(const Situation &situation)
{
    return feed(mCoach.prepare(situation));
}

Executor::Event Executor::feed(const World &world, Violations violations)
{
    if (isFinished())
        return Event::None;
    // Moving on comes first: the step the ball carrier has reached decides
    // whether a chance to score is the plan's own goalshot or an opportunity.
    if (mStep < stepCount()) {
        const CompiledPlan &cp = mCoach.compiled(mSelected.plan);
        const ConditionSet &ballPart = cp.stepBallCarrierParts[mStep];
        mScratch = mSelected.robotOfRole;
        const bool ballThere = ballPart.isEmpty() || mChecker.check(ballPart, world, mScratch);
        if (ballThere) {
            mScratch = mSelected.robotOfRole;
            if (mChecker.check(cp.steps[mStep], world, mScratch)) {
                mSelected.robotOfRole = mScratch;
                ++mStep;
                return Event::Advanced;
            }
            if (!ballPart.isEmpty())
                return violations == Violations::Report
                           ? Event::Violated
                           : finish(Outcome::aborted(mStep), Event::Aborted);
        }
    }
    if (!currentStepShoots() && mRule.holds(world))
        return finish(Outcome::goalOpportunity(mStep), Event::GoalOpportunity);
    return Event::None;
}

Executor::Event Executor::actionFailed(int action)
{
    if (isFinished())
        return Event::None;
    return finish(Outcome::failed(mStep, action), Event::Failed);
}

Executor::Event Executor::completed()
{
    if (isFinished() || mStep < stepCount())
        return Event::None;
    return finish(Outcome::success(), Event::Succeeded);
}

Executor::Event Executor::goalScored()
{
    if (isFinished())
        return Event::None;
    return finish(Outcome::success(), Event::Succeeded);
}

Executor::Event Executor::abort()
{
    if (isFinished())
        return Event::None;
    // The current step was under way but not complete.
    return finish(Outcome::aborted(mStep - 1), Event::Aborted);
}

Executor::Event Executor::end(const Outcome &outcome)
{
    if (isFinished())
        return Event::None;
    return finish(outcome, outcome.isSuccess() ? Event::Succeeded : Event::Failed);
}

Executor::Event Executor::finish(Outcome outcome, Event event)
{
    mOutcome = outcome;
    if (mLearning == Learning::OnFinish)
        mCoach.learn(mSelected, outcome); // with its context records, if any
    return event;
}

} // namespace sc
