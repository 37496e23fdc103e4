// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/execution/planrun.h"

#include "engine/execution/plantimeline.h"

namespace sc {

namespace {

GoalOpportunityRule withoutOpportunity(GoalOpportunityRule rule)
{
    rule.enabled = false; // PlanRun decides when a chance arises
    return rule;
}

} // namespace

QString PlayEnd::notLearnedName(NotLearned why)
{
    switch (why) {
    case NotLearned::No:
        return {};
    case NotLearned::ByCause:
        return QStringLiteral("not-an-outcome");
    case NotLearned::SameFrame:
        return QStringLiteral("same-frame");
    case NotLearned::NothingMoved:
        return QStringLiteral("nothing-moved");
    case NotLearned::RateLimit:
        return QStringLiteral("rate-limit");
    }
    return {};
}

PlanRun::PlanRun(Coach &coach, const ApplicablePlan &selected, double t, const Situation &situation,
                 const World &world, const PlayOptions &options)
    : mCoach(coach), mOptions(options),
      mExecutor(coach, selected, withoutOpportunity(options.goalOpportunity),
                Executor::Learning::ByCaller),
      mBallAtPick(situation.ball), mOwnAtPick(situation.own)
{
    mBall.reset(t, situation, world.field);
    mChanceHeld = options.goalOpportunity.holds(world);
    mBinding = mExecutor.binding(world);
    startStep(t, situation, world);
}

void PlanRun::startStep(double t, const Situation &situation, const World &world)
{
    mStepSince = t;
    mPassReceived = false;
    const PlanTimeline timeline(mCoach.planbase().plans[plan()], world.field, variant(), &situation,
                                &mBinding);
    const auto [first, last] = timeline.actionRange(step());
    double seconds = mOptions.slack;
    for (int i = first; i < last; ++i) {
        const PlanTimeline::ActionSpan &a = timeline.actions()[i];
        const double distance = a.from && a.to ? (*a.to - *a.from).norm() : 0;
        seconds += mOptions.reactionTime;
        switch (a.kind) {
        case ActionKind::Move:
            seconds += distance / mOptions.robotSpeed;
            break;
        case ActionKind::Dribble:
            seconds += distance / mOptions.dribbleSpeed;
            break;
        case ActionKind::Pass:
            seconds += distance / mOptions.passSpeed;
            break;
        case ActionKind::Goalshot:
            seconds += mOptions.shotTime;
            break;
        }
    }
    mBudget = seconds;
}

void PlanRun::noteMovement(const Situation &situation)
{
    if (mMoved)
        return;
    const double limit2 = mOptions.movedDistance * mOptions.movedDistance;
    if (situation.ball && mBallAtPick && (*situation.ball - *mBallAtPick).squaredNorm() > limit2) {
        mMoved = true;
        return;
    }
    for (const Robot &r : situation.own)
        for (const Robot &before : mOwnAtPick)
            if (before.id == r.id && (r.position - before.position).squaredNorm() > limit2) {
                mMoved = true;
                return;
            }
}

bool PlanRun::currentStepHas(ActionKind kind) const
{
    const auto &steps = mCoach.planbase().plans[plan()].steps;
    if (step() < 1 || step() > int(steps.size()))
        return false;
    for (const Action &a : steps[step() - 1].actions)
        if (actionKind(a) == kind)
            return true;
    return false;
}

int PlanRun::ballAction() const
{
    const auto &steps = mCoach.planbase().plans[plan()].steps;
    if (step() < 1 || step() > int(steps.size()))
        return 0;
    const auto &actions = steps[step() - 1].actions;
    for (int i = 0; i < int(actions.size()); ++i)
        if (actionKind(actions[i]) != ActionKind::Move)
            return i + 1;
    return 0;
}

int PlanRun::ballActorId() const
{
    const int action = ballAction();
    if (action == 0)
        return -1;
    const auto &a = mCoach.planbase().plans[plan()].steps[step() - 1].actions[action - 1];
    return mBinding.value(actingRole(a), -1);
}

int PlanRun::receiverId() const
{
    const auto &steps = mCoach.planbase().plans[plan()].steps;
    if (step() < 1 || step() > int(steps.size()))
        return -1;
    for (const Action &a : steps[step() - 1].actions)
        if (const auto *pass = std::get_if<PassAction>(&a))
            return mBinding.value(pass->to, -1);
    return -1;
}

Outcome PlanRun::failure() const
{
    // An ordered shot was no action of the plan: only the steps before count.
    if (mShooting || ballAction() == 0)
        return Outcome::aborted(step() - 1);
    return Outcome::failed(step(), ballAction());
}

std::optional<PlayEnd> PlanRun::update(double t, const Situation &situation, const World &world)
{
    ++mFrames;
    noteMovement(situation);
    const int holder = mBall.lastOwnHolder();
    const int receiver = receiverId(); // of the step under way before this frame
    const Executor::Event event = mExecutor.feed(world, Executor::Violations::Report);
    const bool advanced = event == Executor::Event::Advanced;
    if (advanced) {
        mLastReceiver = receiver; // may take the ball a few frames after the step moved on
        mBinding = mExecutor.binding(world);
        startStep(t, situation, world);
    }
    const BallWatcher::Change change = mBall.update(t, situation, world.field);
    if (change.exit == BallWatcher::Exit::Goal)
        return goalScored();
    if (change.exit != BallWatcher::Exit::None)
        return finish(failure(), shotUnderWay() ? PlayCause::Missed : PlayCause::Out);
    if (change.opponentTouched)
        return finish(failure(), shotUnderWay() ? PlayCause::Saved : PlayCause::Intercepted);
    if (change.holderChanged) {
        const BallWatcher::Holder &now = mBall.holder();
        if (now.team == BallWatcher::Holder::Team::Opponent)
            return finish(failure(), shotUnderWay() ? PlayCause::Saved : PlayCause::Intercepted);
        if (now.team == BallWatcher::Holder::Team::Own && now.id != holder) {
            if (now.id == receiver)
                mPassReceived = !advanced; // a step advanced by it starts afresh
            else if (!advanced && now.id != ballActorId() && now.id != mLastReceiver)
                return finish(failure(), PlayCause::Lost);
        }
    }
    return stepEvents(t, world, event);
}

std::optional<PlayEnd> PlanRun::stepEvents(double t, const World &world, Executor::Event event)
{
    const double inStep = t - mStepSince;
    if (event != Executor::Event::Violated)
        mViolatedSince.reset();
    else if (!mViolatedSince)
        mViolatedSince = t;
    // Violated means something went wrong: the step had the time its
    // actions need (or, when told, the violation lasted that long).
    const bool violated = mViolatedSince && (mOptions.violationTimeout
                                                 ? t - *mViolatedSince >= *mOptions.violationTimeout
                                                 : inStep > mBudget);
    if (violated)
        return finish(Outcome::aborted(step()), PlayCause::Violated);
    if (!mShooting) {
        const bool chance = mOptions.goalOpportunity.holds(world);
        mShooting = chance && !mChanceHeld && !currentStepHas(ActionKind::Goalshot);
        mChanceHeld = chance;
    }
    const bool last = step() == mExecutor.stepCount();
    if (last && !shotUnderWay()) {
        const bool ours = mBall.holder().team == BallWatcher::Holder::Team::Own;
        if (currentStepHas(ActionKind::Pass) ? mPassReceived : ours && inStep >= mBudget)
            return finish(Outcome::success(), PlayCause::Completed);
    }
    if (inStep > mOptions.stepTimeout)
        return finish(Outcome::aborted(step() - 1), PlayCause::Timeout);
    return std::nullopt;
}

PlayEnd PlanRun::goalScored()
{
    // A goal during the last step is the plan's own success; earlier, or
    // from an ordered shot, it credits the steps that were played.
    if (mShooting)
        return finish(Outcome::goalOpportunity(step() - 1), PlayCause::Goal);
    if (step() < mExecutor.stepCount())
        return finish(Outcome::goalOpportunity(step()), PlayCause::Goal);
    return finish(Outcome::success(), PlayCause::Goal);
}

PlayEnd PlanRun::stop(PlayCause cause)
{
    PlayEnd end = finish(Outcome::aborted(step() - 1), cause);
    end.notLearned = PlayEnd::NotLearned::ByCause;
    return end;
}

PlayEnd PlanRun::finish(const Outcome &outcome, PlayCause cause)
{
    mExecutor.end(outcome);
    PlayEnd end{outcome, cause, PlayEnd::NotLearned::No, plan()};
    if (mFrames <= 1)
        end.notLearned = PlayEnd::NotLearned::SameFrame;
    else if (!mMoved)
        end.notLearned = PlayEnd::NotLearned::NothingMoved;
    return end;
}

void PlanRun::learn(const PlayEnd &end)
{
    mCoach.learn(mExecutor.selected(), end.outcome);
}

} // namespace sc
