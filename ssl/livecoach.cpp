// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/livecoach.h"

namespace sc::ssl {

LiveCoach::LiveCoach(Coach &coach, TeamColor ours, LiveCoachOptions options)
    : mCoach(coach), mOurs(ours), mOptions(options), mGameState(ours, options.playOnAfterFreeKick), mRng(options.seed),
      mCounts(coach.planbase().plans.size())
{
}

void LiveCoach::end(Executor::Event event)
{
    if (event == Executor::Event::None || !mExecutor || !mExecutor->isFinished())
        return;
    PlanCounts &c = mCounts[mExecutor->plan()];
    if (mExecutor->outcome()->isSuccess())
        ++c.succeeded;
    else
        ++c.failed;
    mDecision.finished = mExecutor->outcome();
    mExecutor.reset();
}

void LiveCoach::noteBinding(const Situation &situation)
{
    mBoundIds.clear();
    for (int index : mExecutor->robotOfRole())
        mBoundIds.push_back(index >= 0 ? mWorld.ownIds[index] : -1);
    mDecision.binding = mExecutor->binding(mWorld);
    mDecision.variant = mVariant + 1;
    // Where the current step's actions go, as the engine plays the plan.
    const PlanTimeline timeline(mCoach.planbase().plans[mExecutor->plan()], mWorld.field, mVariant,
                                &situation, &mDecision.binding);
    mDecision.actions.clear();
    const auto [first, last] = timeline.actionRange(mExecutor->currentStep());
    for (int i = first; i < last; ++i) {
        const PlanTimeline::ActionSpan &a = timeline.actions()[i];
        mDecision.actions.push_back({a.kind, a.role, mDecision.binding.value(a.role, -1), a.to});
    }
}

bool LiveCoach::bindingIntact() const
{
    const std::vector<int> &robots = mExecutor->robotOfRole();
    for (std::size_t role = 0; role < robots.size(); ++role) {
        const int index = robots[role];
        if (index >= 0 &&
            (index >= int(mWorld.ownIds.size()) || mWorld.ownIds[index] != mBoundIds[role]))
            return false;
    }
    return true;
}

const Decision &LiveCoach::update(double t, const Situation &situation,
                                  const std::optional<RefereeState> &referee)
{
    mDecision.finished.reset();
    mWorld = mCoach.prepare(situation);
    mDecision.ballCarrier.reset();
    if (mWorld.ballCarrier >= 0)
        mDecision.ballCarrier = mWorld.ownIds[mWorld.ballCarrier];
    mDecision.command.reset();
    if (referee)
        mDecision.command = referee->command;
    mDecision.gameState = mGameState.update(referee, situation.ball);
    mDecision.running = mDecision.gameState.has_value();
    mWorld.gameState = mDecision.gameState.value_or(GameState::Running);
    // A kick-off prepared may take up to the game controller's prepare
    // timeout: the plan's first step starts counting when the kick may be taken.
    if (mGameState.isPreparing())
        mStepSince = t;

    // A goal for us ends the plan under way with success; the referee's
    // stop that follows it then finds nothing to abort.
    if (referee) {
        const std::uint32_t score = referee->team(mOurs).score;
        if (mExecutor && mOurScore && score > *mOurScore)
            end(mExecutor->goalScored());
        mOurScore = score;
    }
    if (mExecutor && !mDecision.running)
        end(mExecutor->abort());
    if (mExecutor && (t - mStepSince > mOptions.stepTimeout || !bindingIntact()))
        end(mExecutor->abort());

    mDecision.applicable.clear();
    if (mDecision.running) {
        mCoach.applicable(mWorld, mApplicable);
        for (const ApplicablePlan &a : mApplicable) {
            mDecision.applicable.push_back(a.plan);
            ++mCounts[a.plan].applicable;
        }
        runPlan(t, situation);
    }
    mDecision.plan = mExecutor ? mExecutor->plan() : -1;
    mDecision.step = mExecutor ? mExecutor->currentStep() : 0;
    if (!mExecutor) {
        mDecision.variant = 0;
        mDecision.binding.clear();
        mDecision.actions.clear();
    }
    return mDecision;
}

void LiveCoach::runPlan(double t, const Situation &situation)
{
    if (mExecutor) {
        Executor::Event event = mExecutor->feed(mWorld, Executor::Violations::Report);
        if (event == Executor::Event::Violated) {
            if (!mViolatedSince)
                mViolatedSince = t;
            if (t - *mViolatedSince < mOptions.violationTimeout)
                return;
            event = mExecutor->feed(mWorld); // the same world: aborts as the Executor does
        }
        mViolatedSince.reset();
        if (event == Executor::Event::Advanced) {
            mStepSince = t;
            noteBinding(situation); // the step may have bound a new role
        }
        end(event);
        return; // a new plan is picked on the next frame
    }
    if (mDecision.finished)
        return;
    mCoach.assess(mApplicable, mAssessed);
    const int chosen = mCoach.choose(mAssessed, mRng); // the paper: Coach::draw
    if (chosen < 0)
        return;
    mExecutor.emplace(mCoach, mAssessed[chosen].applicable, mOptions.goalOpportunity);
    mVariant = mAssessed[chosen].applicable.variant;
    ++mCounts[mExecutor->plan()].picked;
    mStepSince = t;
    mViolatedSince.reset();
    noteBinding(situation);
}

} // namespace sc::ssl
