// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/defence/defence.h"

#include "sim/defence/assignment.h"
#include "sim/defence/keeper.h"
#include "sim/defence/marker.h"
#include "sim/defence/presser.h"
#include "sim/defence/stand.h"
#include "sim/defence/steering.h"
#include "sim/defence/zone.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sc::sim {

namespace {

using Role = OpponentProfile::Role;

/// rad/s per rad of heading error, and the cap: defenders turn to the ball.
constexpr double kTurnGain = 4;
constexpr double kMaxTurn = 6;

std::unique_ptr<Controller> makeController(const Field &field, const Behaviour &behaviour)
{
    const Limits limits = limitsOf(behaviour);
    switch (behaviour.role) {
    case Role::Keeper:
        return std::make_unique<Keeper>(field, limits, distanceOf(behaviour));
    case Role::Mark:
        return std::make_unique<Marker>(field, limits, behaviour.target, distanceOf(behaviour));
    case Role::Zone:
        return std::make_unique<Zone>(field, limits, behaviour.regions.value_or(RegionSet()));
    case Role::Press:
        return std::make_unique<Presser>(field, limits, distanceOf(behaviour));
    case Role::Stand:
        break;
    }
    return std::make_unique<Stand>();
}

/// Every robot's position but @p self's.
std::vector<Eigen::Vector2d> othersOf(const WorldView &view, int self)
{
    std::vector<Eigen::Vector2d> others;
    for (const BodyState &b : view.ours)
        others.push_back(b.position);
    for (const BodyState &b : view.theirs)
        if (b.id != self)
            others.push_back(b.position);
    return others;
}

double turnTowards(const BodyState &self, const Eigen::Vector2d &point)
{
    const Eigen::Vector2d d = point - self.position;
    if (d.norm() < 1e-6)
        return 0;
    double error = std::atan2(d.y(), d.x()) - self.heading;
    error = std::remainder(error, 2 * std::numbers::pi);
    return std::clamp(error * kTurnGain, -kMaxTurn, kMaxTurn);
}

} // namespace

Defence::Defence(const Field &field, const OpponentProfile *profile, const WorldView &start)
    : mField(field), mHistory(start)
{
    const OpponentProfile::Defence defence =
        profile && profile->defence ? *profile->defence : defaultDefence();
    mAssigned = assignBehaviours(field, defence, start);
    mOthers = defence.others.value_or(Behaviour{});
}

Defence::~Defence() = default;

const OpponentProfile::Behaviour &Defence::behaviourOf(int id) const
{
    const auto it = mAssigned.find(id);
    return it == mAssigned.end() ? mOthers : it->second;
}

Controller &Defence::controllerFor(int id)
{
    std::unique_ptr<Controller> &controller = mControllers[id];
    if (!controller)
        controller = makeController(mField, behaviourOf(id));
    return *controller;
}

RobotCommand Defence::commandFor(const BodyState &self, const WorldView &view)
{
    Controller &controller = controllerFor(self.id);
    const Limits &limits = controller.limits();
    const WorldView &seen = mHistory.at(view.time - limits.reaction);
    const std::vector<Eigen::Vector2d> others = othersOf(view, self.id);
    const Eigen::Vector2d aim = keepClear(controller.aim(seen, self), self.position, others);
    RobotCommand command;
    command.velocity =
        separate(steer(self.position, aim, limits.speed), self.position, others, limits.speed);
    if (limits.speed > 0)
        command.angularVelocity = turnTowards(self, seen.ball);
    return command;
}

std::vector<RobotCommand> Defence::commands(const WorldView &view)
{
    mHistory.push(view);
    std::vector<RobotCommand> commands;
    commands.reserve(view.theirs.size());
    for (const BodyState &self : view.theirs)
        commands.push_back(commandFor(self, view));
    return commands;
}

} // namespace sc::sim
