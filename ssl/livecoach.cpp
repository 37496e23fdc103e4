// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/livecoach.h"

#include <algorithm>

namespace sc::ssl {

LiveCoach::LiveCoach(Coach &coach, TeamColor ours, LiveCoachOptions options)
    : mCoach(coach), mOurs(ours), mOptions(options), mGameState(ours, options.playOnAfterFreeKick),
      mRng(options.seed), mCycle(coach), mCounts(coach.planbase().plans.size())
{
}

LiveCoach::~LiveCoach() = default;

bool LiveCoach::takeOutcomeToken(double t)
{
    // A token bucket over game time: kOutcomeBurst at once, refilled at
    // maxOutcomesPerMinute.
    if (mTokensAt)
        mTokens = std::min(LiveCoachOptions::kOutcomeBurst,
                           mTokens + (t - *mTokensAt) * mOptions.maxOutcomesPerMinute / 60);
    mTokensAt = t;
    if (mTokens < 1)
        return false;
    mTokens -= 1;
    return true;
}

void LiveCoach::end(PlayEnd end)
{
    PlanCounts &c = mCounts[end.plan];
    if (end.learned() && !takeOutcomeToken(mNow))
        end.notLearned = PlayEnd::NotLearned::RateLimit;
    if (end.learned()) {
        mRun->learn(end);
        ++(end.outcome.isSuccess() ? c.succeeded : c.failed);
    } else {
        ++c.unlearned;
    }
    ++c.causes[end.cause];
    mDecision.ended = end;
    mRun.reset();
}

void LiveCoach::noteActions(const Situation &situation)
{
    mBoundIds.clear();
    for (int index : mRun->executor().robotOfRole())
        mBoundIds.push_back(index >= 0 ? mWorld.ownIds[index] : -1);
    mDecision.binding = mRun->executor().binding(mWorld);
    mDecision.variant = mRun->variant() + 1;
    mActionsStep = mRun->step();
    mActionsField = mWorld.field;
    // Where the current step's actions go, as the engine plays the plan.
    const PlanTimeline timeline(mCoach.planbase().plans[mRun->plan()], mWorld.field,
                                mRun->variant(), &situation, &mDecision.binding);
    mDecision.actions.clear();
    const auto [first, last] = timeline.actionRange(mRun->step());
    for (int i = first; i < last; ++i) {
        const PlanTimeline::ActionSpan &a = timeline.actions()[i];
        mDecision.actions.push_back({a.kind, a.role, mDecision.binding.value(a.role, -1), a.to});
    }
    aimPasses(situation);
}

void LiveCoach::aimPasses(const Situation &situation)
{
    // A pass goes where its receiver is now, not where the plan expected it.
    const auto &actions = mCoach.planbase().plans[mRun->plan()].steps[mRun->step() - 1].actions;
    for (std::size_t i = 0; i < actions.size() && i < mDecision.actions.size(); ++i) {
        const auto *pass = std::get_if<PassAction>(&actions[i]);
        if (!pass)
            continue;
        const int index = situation.indexOfOwn(mDecision.binding.value(pass->to, -1));
        if (index >= 0)
            mDecision.actions[i].target = situation.own[std::size_t(index)].position;
    }
}

bool LiveCoach::bindingIntact() const
{
    const std::vector<int> &robots = mRun->executor().robotOfRole();
    for (std::size_t role = 0; role < robots.size(); ++role) {
        const int index = robots[role];
        if (index >= 0 &&
            (index >= int(mWorld.ownIds.size()) || mWorld.ownIds[index] != mBoundIds[role]))
            return false;
    }
    return true;
}

const LiveDecision &LiveCoach::update(double t, const Situation &situation,
                                      const std::optional<RefereeState> &referee, bool complete)
{
    mDecision.ended.reset();
    mNow = t;
    World world = mCoach.prepare(situation);
    mDecision.ballCarrier.reset();
    if (world.ballCarrier >= 0)
        mDecision.ballCarrier = world.ownIds[world.ballCarrier];
    mDecision.command.reset();
    if (referee)
        mDecision.command = referee->command;
    mDecision.gameState = mGameState.update(referee, situation.ball);
    mDecision.running = mDecision.gameState.has_value();
    mDecision.waiting = !complete;
    world.gameState = mDecision.gameState.value_or(GameState::Running);
    mWorld = std::move(world);
    // A kick-off prepared may take up to the game controller's prepare
    // timeout: the plan's first step starts counting when the kick may be taken.
    if (mRun && mGameState.isPreparing())
        mRun->holdStep(t);

    // A goal for us ends the plan under way with success; the referee's
    // stop that follows it then finds nothing to abort.
    if (referee) {
        const std::uint32_t score = referee->team(mOurs).score;
        if (mRun && mOurScore && score > *mOurScore)
            end(mRun->goalScored());
        mOurScore = score;
    }
    if (mRun && !mDecision.running)
        end(mRun->stop(PlayCause::Stopped));
    if (mRun && !bindingIntact())
        end(mRun->stop(PlayCause::Vanished));

    mDecision.applicable.clear();
    if (mDecision.running && complete) {
        for (const ApplicablePlan &a : mCycle.find(mWorld)) {
            mDecision.applicable.push_back(a.plan);
            ++mCounts[a.plan].applicable;
        }
        play(t, situation);
    }
    mDecision.plan = mRun ? mRun->plan() : -1;
    mDecision.step = mRun ? mRun->step() : 0;
    mDecision.shoot = mRun && mRun->isShooting();
    if (!mRun) {
        mDecision.variant = 0;
        mDecision.binding.clear();
        mDecision.actions.clear();
    }
    return mDecision;
}

void LiveCoach::play(double t, const Situation &situation)
{
    if (!mRun) {
        if (!mDecision.ended) // a new plan is picked on the frame after one ended
            pick(t, situation);
        return;
    }
    if (std::optional<PlayEnd> e = mRun->update(t, situation, mWorld)) {
        end(*e);
        return;
    }
    if (mRun->step() != mActionsStep || !(mWorld.field == mActionsField))
        noteActions(situation); // a new step (it may bind a new role), or new geometry
    else
        aimPasses(situation);
}

void LiveCoach::pick(double t, const Situation &situation)
{
    mCycle.assess();
    const int chosen = mCycle.choose(mRng);
    if (chosen < 0)
        return;
    mRun = std::make_unique<PlanRun>(mCoach, mCycle.assessed()[std::size_t(chosen)].applicable, t,
                                     situation, mWorld, mOptions.play);
    ++mCounts[mRun->plan()].picked;
    noteActions(situation);
}

} // namespace sc::ssl
