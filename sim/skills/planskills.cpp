// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/skills/planskills.h"

#include <algorithm>
#include <cmath>

namespace sc::sim {

namespace {

constexpr double kDribbleSpeed = 900; ///< mm/s: what the dribbler holds
constexpr double kHoldingTurn = 4;    ///< rad/s while the ball is at the dribbler
constexpr double kArrived = 60;       ///< mm: a move or dribble is there
constexpr double kPassArrival = 1500; ///< mm/s a pass still has at the receiver
constexpr double kPassAim = 0.03;     ///< rad: the passer kicks once this well aimed
constexpr double kShotAim = 0.01;     ///< rad
constexpr double kSteer = 0.35;       ///< rad: a dribbler turns on the spot beyond this

double angleOf(const Eigen::Vector2d &v)
{
    return std::atan2(v.y(), v.x());
}

} // namespace

PlanSkills::PlanSkills(const Plan &plan, const Field &field, int variant,
                       const PhysicsOptions &options)
    : mPlan(plan), mField(field), mVariant(variant), mOptions(options), mMotion(options),
      mBall(options)
{
}

PlanSkills::~PlanSkills() = default;

void PlanSkills::enterStep(int step, const Binding &binding, const Situation &situation)
{
    // A step may start before the moves of the one before have arrived
    // (its conditions hold on the way): those robots still go where the
    // plan sends them and hold there.
    for (const Task &t : mTasks)
        if (!t.done && t.span.to &&
            (t.span.kind == ActionKind::Move || t.span.kind == ActionKind::Dribble))
            setPlace(t.actor, *t.span.to);
    mStep = step;
    mTasks.clear();
    const PlanTimeline timeline(mPlan, mField, mVariant, &situation, &binding);
    if (step < 1 || step > timeline.stepCount())
        return;
    const auto [first, last] = timeline.actionRange(step);
    for (int i = first; i < last; ++i) {
        const PlanTimeline::ActionSpan &span = timeline.actions()[std::size_t(i)];
        Task t{span, binding.value(span.role, -1), binding.value(span.target, -1)};
        mTasks.push_back(t);
    }
}

std::vector<RobotCommand> PlanSkills::commands(const WorldView &view, int step,
                                               const Binding &binding, bool shooting,
                                               const Situation &situation)
{
    if (mPlaces.empty())
        for (const BodyState &b : view.ours)
            mPlaces.emplace_back(b.id, b.position);
    if (step != mStep)
        enterStep(step, binding, situation);
    std::vector<RobotCommand> out;
    out.reserve(view.ours.size());
    for (const BodyState &self : view.ours)
        out.push_back(commandFor(self, view, shooting));
    return out;
}

void PlanSkills::setPlace(int id, const Eigen::Vector2d &place)
{
    for (auto &[robot, p] : mPlaces)
        if (robot == id)
            p = place;
}

PlanSkills::Task *PlanSkills::taskOf(int id)
{
    for (Task &t : mTasks)
        if (!t.done && (t.actor == id || (t.receiver == id && t.kicked)))
            return &t;
    // A receiver waits for the pass, facing the ball.
    return nullptr;
}

RobotCommand PlanSkills::commandFor(const BodyState &self, const WorldView &view, bool shooting)
{
    const bool holds = mMotion.hasBall(self, view.ball);
    if (shooting && (holds || mShotKicked)) {
        if (mShotKicked)
            return hold(self, view);
        return shoot(self, view, &mShotKicked);
    }
    if (Task *task = taskOf(self.id))
        return play(*task, self, view);
    return hold(self, view);
}

RobotCommand PlanSkills::play(Task &task, const BodyState &self, const WorldView &view)
{
    if (task.receiver == self.id && task.actor != self.id) {
        // The pass is on its way: the receiver takes it; once it holds the
        // ball the pass is done.
        if (mMotion.hasBall(self, view.ball)) {
            task.done = true;
            return hold(self, view);
        }
        return receive(self, view);
    }
    switch (task.span.kind) {
    case ActionKind::Move: {
        const Eigen::Vector2d target = task.span.to.value_or(self.position);
        if ((target - self.position).norm() < kArrived) {
            task.done = true;
            setPlace(self.id, target);
        }
        return goTo(self, target, mOptions.maxSpeed, view, false);
    }
    case ActionKind::Dribble:
        return dribbleTo(task, self, view);
    case ActionKind::Pass:
        return pass(task, self, view);
    case ActionKind::Goalshot:
        return shoot(self, view, &task.kicked);
    }
    return hold(self, view);
}

RobotCommand PlanSkills::goTo(const BodyState &self, const Eigen::Vector2d &target, double speed,
                              const WorldView &view, bool dribble) const
{
    RobotCommand c;
    c.velocity = mMotion.towards(self, target, speed, Motion::othersOf(view, self));
    c.angularVelocity = mMotion.turnTo(self, angleOf(view.ball - self.position),
                                       dribble ? kHoldingTurn : mOptions.maxAngularSpeed);
    c.dribble = dribble;
    return c;
}

RobotCommand PlanSkills::hold(const BodyState &self, const WorldView &view) const
{
    Eigen::Vector2d place = self.position;
    for (const auto &[id, p] : mPlaces)
        if (id == self.id)
            place = p;
    const bool holds = mMotion.hasBall(self, view.ball);
    RobotCommand c = goTo(self, place, mOptions.maxSpeed, view, holds);
    if (holds)
        c.angularVelocity = 0; // keep the ball: no turning on the spot
    // A robot that waits faces the ball and catches what comes to it.
    c.dribble = true;
    return c;
}

RobotCommand PlanSkills::fetch(const BodyState &self, const WorldView &view) const
{
    // Behind the ball as seen from here, dribbler first.
    const Eigen::Vector2d towards = view.ball - self.position;
    const Eigen::Vector2d spot =
        view.ball - towards.normalized() * (mOptions.dribblerDistance + mOptions.ballRadius);
    RobotCommand c = goTo(self, spot, 1500, view, true);
    // A rolling ball is chased: its own velocity on top of the approach,
    // which alone would brake as if the ball stood still.
    c.velocity += view.ballVelocity;
    c.dribble = true;
    return c;
}

RobotCommand PlanSkills::dribbleTo(Task &task, const BodyState &self, const WorldView &view)
{
    if (!mMotion.hasBall(self, view.ball))
        return fetch(self, view);
    const Eigen::Vector2d target = task.span.to.value_or(self.position);
    const Eigen::Vector2d way = target - self.position;
    RobotCommand c;
    c.dribble = true;
    if (way.norm() < kArrived) {
        task.done = true;
        setPlace(self.id, target);
        return c;
    }
    const double heading = angleOf(way);
    c.angularVelocity = mMotion.turnTo(self, heading, kHoldingTurn);
    if (Motion::faces(self, heading, kSteer))
        c.velocity = mMotion.towards(self, target, kDribbleSpeed, Motion::othersOf(view, self));
    return c;
}

RobotCommand PlanSkills::pass(Task &task, const BodyState &self, const WorldView &view)
{
    if (task.kicked)
        return hold(self, view);
    if (!mMotion.hasBall(self, view.ball))
        return fetch(self, view);
    const BodyState *receiver = nullptr;
    for (const BodyState &b : view.ours)
        if (b.id == task.receiver)
            receiver = &b;
    if (!receiver)
        return hold(self, view);
    const Eigen::Vector2d way = receiver->position - view.ball;
    const double heading = angleOf(way);
    RobotCommand c;
    c.dribble = true;
    c.angularVelocity = mMotion.turnTo(self, heading, kHoldingTurn);
    if (Motion::faces(self, heading, kPassAim)) {
        const double distance =
            std::max(0.0, way.norm() - mOptions.dribblerDistance - mOptions.ballRadius);
        c.kickSpeed = mBall.kickSpeedFor(distance, kPassArrival);
        c.angularVelocity = 0;
        task.kicked = true;
    }
    return c;
}

RobotCommand PlanSkills::receive(const BodyState &self, const WorldView &view) const
{
    const double speed = view.ballVelocity.norm();
    if (speed < 200)
        return fetch(self, view); // the pass stopped short: go and get it
    // Onto the ball's line, dribbler towards the ball.
    const Eigen::Vector2d dir = view.ballVelocity / speed;
    // Sideways onto the line, facing the ball: its dribbler is then on it.
    const double ahead = std::max(0.0, (self.position - view.ball).dot(dir));
    const Eigen::Vector2d centre = view.ball + dir * ahead;
    RobotCommand c;
    c.velocity = mMotion.towards(self, centre, mOptions.maxSpeed, {});
    c.angularVelocity = mMotion.turnTo(self, angleOf(-dir), mOptions.maxAngularSpeed);
    c.dribble = true;
    return c;
}

Eigen::Vector2d PlanSkills::shotTarget(const Eigen::Vector2d &from, const WorldView &view) const
{
    // The goal mouth in 21 points, from the centre outwards; each scored by
    // the smallest angle between its line and an opponent's reach (robot
    // radius and ball radius), up to kWideOpen: of the points that free,
    // the most central wins, off the posts.
    constexpr double kWideOpen = 0.15;
    const double half = mField.goalWidth / 2 - mOptions.ballRadius - 80;
    const double x = mField.length / 2;
    Eigen::Vector2d best(x, 0);
    double bestFree = -1e9;
    for (int k = 0; k <= 20; ++k) {
        const int i = k % 2 ? (k + 1) / 2 : -k / 2; // 0, 1, -1, 2, -2, ...
        const Eigen::Vector2d aim(x, half * i / 10.0);
        const Eigen::Vector2d line = aim - from;
        const double length = line.norm();
        double free = kWideOpen;
        for (const BodyState &o : view.theirs) {
            const double along = (o.position - from).dot(line) / length;
            if (along <= 0 || along > length + mOptions.robotRadius)
                continue;
            const double off = std::abs(line.x() * (o.position.y() - from.y()) -
                                        line.y() * (o.position.x() - from.x())) /
                               length;
            free = std::min(free, (off - mOptions.robotRadius - mOptions.ballRadius) / along);
        }
        if (free > bestFree + 1e-9) {
            bestFree = free;
            best = aim;
        }
    }
    return best;
}

RobotCommand PlanSkills::shoot(const BodyState &self, const WorldView &view, bool *kicked) const
{
    if (*kicked)
        return hold(self, view);
    if (!mMotion.hasBall(self, view.ball))
        return fetch(self, view);
    const double heading = angleOf(shotTarget(view.ball, view) - view.ball);
    RobotCommand c;
    c.dribble = true;
    c.angularVelocity = mMotion.turnTo(self, heading, kHoldingTurn);
    if (Motion::faces(self, heading, kShotAim)) {
        c.kickSpeed = mOptions.maxKickSpeed;
        c.angularVelocity = 0;
        *kicked = true;
    }
    return c;
}

} // namespace sc::sim
