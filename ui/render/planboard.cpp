// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/planboard.h"

#include <algorithm>

namespace sc {

namespace {

void addRole(std::vector<QString> &roles, const QString &role)
{
    if (!role.isEmpty() && std::find(roles.begin(), roles.end(), role) == roles.end())
        roles.push_back(role);
}

const RegionSet *assignmentRegions(const Condition &c, const QString &role)
{
    if (const auto *b = std::get_if<BallCarrierCondition>(&c); b && b->role == role)
        return &b->regions;
    if (const auto *p = std::get_if<PlayerCondition>(&c); p && p->role == role)
        return &p->regions;
    return nullptr;
}

QString ballCarrierRole(const std::vector<Condition> &conditions)
{
    for (const Condition &c : conditions)
        if (const auto *b = std::get_if<BallCarrierCondition>(&c))
            return b->role;
    return {};
}

// Where the ball sits at a robot's feet when nothing says otherwise:
// just in front of it, towards the opponent goal.
constexpr double kBallOffset = 170;

} // namespace

std::vector<QString> PlanBoard::rolesOf(const Plan &plan)
{
    std::vector<QString> roles;
    for (const Variant &v : plan.variants)
        for (const Condition &c : v.conditions)
            for (const QString &r : conditionRoles(c))
                addRole(roles, r);
    for (const Step &s : plan.steps) {
        for (const Condition &c : s.conditions)
            for (const QString &r : conditionRoles(c))
                addRole(roles, r);
        for (const Action &a : s.actions)
            for (const QString &r : actionRoles(a))
                addRole(roles, r);
    }
    return roles;
}

Vec2 PlanBoard::boundingCellCenter(const Field &field, const RegionSet &regions)
{
    if (regions.isEmpty())
        return Vec2::Zero();
    int minRow = kRows, maxRow = -1, minCol = kColumns, maxCol = -1;
    for (const int r : regions.toList()) {
        minRow = std::min(minRow, regionRow(r));
        maxRow = std::max(maxRow, regionRow(r));
        minCol = std::min(minCol, regionColumn(r));
        maxCol = std::max(maxCol, regionColumn(r));
    }
    const double x = -field.length / 2 + (minCol + maxCol + 1) / 2.0 * field.regionLength();
    const double y = field.width / 2 - (minRow + maxRow + 1) / 2.0 * field.regionWidth();
    return {x, y};
}

Vec2 PlanBoard::goalTarget() const
{
    return {mField.length / 2 + mField.goalDepth * 0.5, 0};
}

PlanBoard::PlanBoard(const Plan &plan, const Field &field, int variantIndex,
                     const Situation *situation, const Binding *binding)
    : mPlan(plan), mField(field), mRoles(rolesOf(plan))
{
    const Variant *variant = variantIndex >= 0 && variantIndex < int(plan.variants.size())
                                 ? &plan.variants[std::size_t(variantIndex)]
                                 : nullptr;
    // Assignment conditions in the order they bind: the variant, then the steps.
    std::vector<const Condition *> assignments;
    if (variant)
        for (const Condition &c : variant->conditions)
            assignments.push_back(&c);
    for (const Step &s : plan.steps)
        for (const Condition &c : s.conditions)
            assignments.push_back(&c);

    for (const QString &role : mRoles) {
        RoleState rs;
        rs.role = role;
        if (situation && binding && binding->contains(role)) {
            rs.robotId = binding->value(role);
            const int index = situation->indexOfOwn(rs.robotId);
            if (index >= 0)
                rs.position = situation->own[std::size_t(index)].position;
        }
        for (auto it = assignments.begin(); !rs.position && it != assignments.end(); ++it)
            if (const RegionSet *regions = assignmentRegions(**it, role))
                rs.position = boundingCellCenter(field, *regions);
        mInitial.roles.push_back(rs);
    }

    if (variant)
        mInitial.ballCarrier = ballCarrierRole(variant->conditions);
    if (situation && binding) {
        const int carrier = situation->ballCarrierIndex();
        if (carrier >= 0) {
            const int id = situation->own[std::size_t(carrier)].id;
            for (auto it = binding->cbegin(); it != binding->cend(); ++it)
                if (it.value() == id)
                    mInitial.ballCarrier = it.key();
        }
    }
    if (situation && situation->ball)
        mInitial.ball = situation->ball;
    else if (auto *p = positionOf(mInitial, mInitial.ballCarrier); p && *p)
        mInitial.ball = **p + Vec2(kBallOffset, 0);

    State state = mInitial;
    for (int step = 1; step <= stepCount(); ++step)
        play(state, step, &mMoves);
}

int PlanBoard::roleIndex(const QString &role) const
{
    const auto it = std::find(mRoles.begin(), mRoles.end(), role);
    return it == mRoles.end() ? -1 : int(it - mRoles.begin());
}

std::optional<Vec2> *PlanBoard::positionOf(State &state, const QString &role) const
{
    for (RoleState &rs : state.roles)
        if (rs.role == role)
            return &rs.position;
    return nullptr;
}

void PlanBoard::play(State &state, int step, std::vector<Move> *moves) const
{
    const Step &s = mPlan.steps[std::size_t(step - 1)];
    for (std::size_t i = 0; i < s.actions.size(); ++i) {
        const Action &action = s.actions[i];
        Move m;
        m.step = step;
        m.action = int(i);
        m.kind = actionKind(action);
        m.role = actingRole(action);
        std::optional<Vec2> *actor = positionOf(state, m.role);
        if (actor)
            m.from = *actor;
        switch (m.kind) {
        case ActionKind::Dribble:
        case ActionKind::Move: {
            const int to = actionTargetRegion(action);
            if (to >= 1 && to <= kRegionCount)
                m.to = mField.regionCenter(to);
            if (actor && m.to)
                *actor = m.to;
            if (m.kind == ActionKind::Dribble && m.to)
                state.ball = *m.to + Vec2(kBallOffset, 0);
            break;
        }
        case ActionKind::Pass: {
            m.target = std::get<PassAction>(action).to;
            if (std::optional<Vec2> *receiver = positionOf(state, m.target);
                receiver && *receiver) {
                m.to = *receiver;
                state.ball = **receiver + Vec2(kBallOffset, 0);
            }
            state.ballCarrier = m.target;
            break;
        }
        case ActionKind::Goalshot:
            m.to = goalTarget();
            state.ball = goalTarget();
            state.ballCarrier.clear();
            break;
        }
        if (moves)
            moves->push_back(m);
    }
}

PlanBoard::State PlanBoard::before(int step) const
{
    State state = mInitial;
    const int last = std::min(step - 1, stepCount());
    for (int s = 1; s <= last; ++s)
        play(state, s, nullptr);
    return state;
}

} // namespace sc
