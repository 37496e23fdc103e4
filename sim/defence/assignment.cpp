// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/defence/assignment.h"

#include "sim/defence/controller.h"

#include <cmath>
#include <limits>
#include <set>

namespace sc::sim {

namespace {

using Role = OpponentProfile::Role;

/// The robots without a behaviour yet, in view order.
std::vector<const BodyState *> freeRobots(const WorldView &start,
                                          const std::map<int, Behaviour> &assigned)
{
    std::vector<const BodyState *> free;
    for (const BodyState &body : start.theirs)
        if (!assigned.contains(body.id))
            free.push_back(&body);
    return free;
}

/// The free robot nearest @p point (the first in view order on a tie) that
/// @p eligible accepts, or nullptr.
template <class Eligible>
const BodyState *nearestTo(const std::vector<const BodyState *> &free, const Eigen::Vector2d &point,
                           Eligible eligible)
{
    const BodyState *best = nullptr;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (const BodyState *body : free) {
        const double d = (body->position - point).norm();
        if (eligible(*body) && d < bestDistance) {
            best = body;
            bestDistance = d;
        }
    }
    return best;
}

/// The centre of a zone: the mean of its regions' centres.
Eigen::Vector2d zoneCentre(const Field &field, const RegionSet &regions)
{
    Eigen::Vector2d sum(0, 0);
    const std::vector<int> list = regions.toList();
    for (int region : list)
        sum += field.regionCenter(region);
    return list.empty() ? sum : Eigen::Vector2d(sum / double(list.size()));
}

/// The attacker nearest the defended goal that no marker has yet, or nullopt.
std::optional<int> unmarkedAttacker(const Field &field, const WorldView &start,
                                    const std::set<int> &marked)
{
    std::optional<int> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (const BodyState &attacker : start.ours) {
        const double d = (attacker.position - field.opponentGoal()).norm();
        if (!marked.contains(attacker.id) && d < bestDistance) {
            best = attacker.id;
            bestDistance = d;
        }
    }
    return best;
}

/// One pick of @p rule among @p free; nullptr when its role's rule finds none.
const BodyState *pick(const Field &field, Behaviour &behaviour, const WorldView &start,
                      const std::vector<const BodyState *> &free, std::set<int> &marked)
{
    const auto any = [](const BodyState &) { return true; };
    switch (behaviour.role) {
    case Role::Keeper:
        return nearestTo(free, field.opponentGoal(), [&](const BodyState &b) {
            return inDefendedPenaltyArea(field, b.position);
        });
    case Role::Press:
        return nearestTo(free, start.ball, any);
    case Role::Zone:
        return nearestTo(free, zoneCentre(field, behaviour.regions.value_or(RegionSet())), any);
    case Role::Mark: {
        if (!behaviour.target)
            behaviour.target = unmarkedAttacker(field, start, marked);
        const BodyState *attacker =
            behaviour.target ? findBody(start.ours, *behaviour.target) : nullptr;
        if (behaviour.target)
            marked.insert(*behaviour.target);
        return nearestTo(free, attacker ? attacker->position : field.opponentGoal(), any);
    }
    case Role::Stand:
        break;
    }
    return free.empty() ? nullptr : free.front();
}

} // namespace

bool inDefendedPenaltyArea(const Field &field, const Eigen::Vector2d &p)
{
    return p.x() >= field.length / 2 - field.defenseDepth && p.x() <= field.length / 2 &&
           std::abs(p.y()) <= field.defenseWidth / 2;
}

OpponentProfile::Defence defaultDefence()
{
    OpponentProfile::Defence defence;
    OpponentProfile::AssignRule keeper;
    keeper.behaviour.role = Role::Keeper;
    defence.rules.push_back(keeper);
    return defence;
}

std::map<int, Behaviour> assignBehaviours(const Field &field,
                                          const OpponentProfile::Defence &defence,
                                          const WorldView &start)
{
    std::map<int, Behaviour> assigned;
    std::set<int> marked;
    for (const OpponentProfile::RobotBehaviour &robot : defence.robots) {
        assigned.emplace(robot.id, robot.behaviour);
        if (robot.behaviour.role == Role::Mark && robot.behaviour.target)
            marked.insert(*robot.behaviour.target);
    }
    for (const OpponentProfile::AssignRule &rule : defence.rules) {
        for (int i = 0; i < rule.count; ++i) {
            Behaviour behaviour = rule.behaviour;
            const BodyState *body =
                pick(field, behaviour, start, freeRobots(start, assigned), marked);
            if (!body)
                break;
            assigned.emplace(body->id, behaviour);
        }
    }
    return assigned;
}

} // namespace sc::sim
