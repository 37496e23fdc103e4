// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/execution/ballwatcher.h"

#include <cmath>

namespace sc {

BallWatcher::Holder BallWatcher::holderOf(const Situation &situation)
{
    Holder h;
    if (!situation.ball)
        return h;
    double best = Situation::kBallCarrierDistance * Situation::kBallCarrierDistance;
    const auto consider = [&](const std::vector<Robot> &robots, Holder::Team team) {
        for (const Robot &r : robots) {
            const double d = (r.position - *situation.ball).squaredNorm();
            // Own robots first and strictly nearer opponents only: a tie is ours.
            if (team == Holder::Team::Own ? d <= best : d < best) {
                best = d;
                h = {team, r.id};
            }
        }
    };
    consider(situation.own, Holder::Team::Own);
    consider(situation.opponents, Holder::Team::Opponent);
    return h;
}

BallWatcher::Exit BallWatcher::exitOf(const Vec2 &ball, const Field &field)
{
    const double halfLength = field.length / 2 + kBallRadius;
    const double halfWidth = field.width / 2 + kBallRadius;
    if (ball.x() > halfLength)
        return std::abs(ball.y()) < field.goalWidth / 2 ? Exit::Goal : Exit::WideGoal;
    if (ball.x() < -halfLength || std::abs(ball.y()) > halfWidth)
        return Exit::Out;
    return Exit::None;
}

namespace {

const Robot *robotOf(const Situation &s, const BallWatcher::Holder &h)
{
    const auto &robots = h.team == BallWatcher::Holder::Team::Own ? s.own : s.opponents;
    for (const Robot &r : robots)
        if (r.id == h.id)
            return &r;
    return nullptr;
}

} // namespace

bool BallWatcher::movesWith(const Holder &holder, const Seen &now) const
{
    const Seen &then = mHistory.front();
    const double dt = now.t - then.t;
    if (dt <= 0 || !then.situation.ball)
        return true; // nothing to tell speeds by yet: the 200 mm rule alone
    const Robot *before = robotOf(then.situation, holder);
    const Robot *after = robotOf(now.situation, holder);
    if (!before || !after)
        return true;
    const Vec2 ballMoved = *now.situation.ball - *then.situation.ball;
    const Vec2 robotMoved = after->position - before->position;
    return (ballMoved - robotMoved).norm() < kControlSpeed * dt;
}

BallWatcher::Holder BallWatcher::controlledHolder(const Seen &now) const
{
    const Holder nearest = holderOf(now.situation);
    if (nearest.team == Holder::Team::Nobody || movesWith(nearest, now))
        return nearest;
    // Flying past: whoever held it keeps it until it is clear of them, then nobody.
    return nearest == mHolder ? mHolder : Holder{};
}

void BallWatcher::reset(double t, const Situation &situation, const Field &field)
{
    mHistory.assign(1, Seen{t, situation});
    mHolder = holderOf(situation);
    mLastOwn = mHolder.team == Holder::Team::Own ? mHolder.id : -1;
    mOut = situation.ball && exitOf(*situation.ball, field) != Exit::None;
    mOpponentTouched = false;
}

void BallWatcher::touched(const Holder &by)
{
    if (by.team == Holder::Team::Opponent && mHolder.team != Holder::Team::Own)
        mOpponentTouched = true;
}

BallWatcher::Change BallWatcher::update(double t, const Situation &situation, const Field &field)
{
    Change change;
    if (!situation.ball)
        return change; // nothing seen: the holder stays
    // The oldest frame kept is the last one at least kVelocityWindow old.
    while (mHistory.size() > 1 && t - mHistory[1].t >= kVelocityWindow)
        mHistory.erase(mHistory.begin());
    const Exit exit = exitOf(*situation.ball, field);
    if (exit != Exit::None && !mOut)
        change.exit = exit;
    mOut = exit != Exit::None;
    const Seen seen{t, situation};
    const Holder now = mOut ? Holder{} : controlledHolder(seen);
    mHistory.push_back(seen);
    change.holderChanged = now != mHolder;
    change.opponentTouched = mOpponentTouched && now.team != Holder::Team::Own;
    mOpponentTouched = false;
    mHolder = now;
    if (now.team == Holder::Team::Own)
        mLastOwn = now.id;
    return change;
}

} // namespace sc
