// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/execution/plantimeline.h"

#include <algorithm>
#include <cmath>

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

Vec2 lerp(const Vec2 &a, const Vec2 &b, double f)
{
    return a + (b - a) * f;
}

/// Where @p role stands before step 1: on its bound robot when the
/// situation has one, else in the regions of the first assignment
/// condition that names it (@p assignments: the variant's, then the
/// steps'; the first @p variantConditions are the variant's).
PlanTimeline::RoleState initialRole(const QString &role,
                                    const std::vector<const Condition *> &assignments,
                                    std::size_t variantConditions, const Field &field,
                                    const Situation *situation, const Binding *binding)
{
    PlanTimeline::RoleState rs;
    rs.role = role;
    if (situation && binding && binding->contains(role)) {
        rs.robotId = binding->value(role);
        const int index = situation->indexOfOwn(rs.robotId);
        if (index >= 0) {
            const Robot &robot = situation->own[std::size_t(index)];
            rs.position = robot.position;
            rs.region = Situation::regionOf(robot, field);
        }
    }
    for (std::size_t i = 0; i < assignments.size(); ++i) {
        const RegionSet *regions = assignmentRegions(*assignments[i], role);
        if (!regions)
            continue;
        rs.regions = *regions;
        rs.inPlay = i < variantConditions; // bound on entry, not by a later step
        if (!rs.position) {
            rs.position = PlanTimeline::boundingCellCenter(field, *regions);
            rs.region = PlanTimeline::nearestRegion(field, *regions, *rs.position);
        }
        break;
    }
    if (rs.regions.isEmpty() && rs.region)
        rs.regions = RegionSet::single(rs.region);
    return rs;
}

/// The ball carrier's role before step 1: the role bound to the robot that
/// holds the ball in the situation, else the variant's.
QString initialBallCarrier(const Variant *variant, const Situation *situation,
                           const Binding *binding)
{
    QString carrierRole = variant ? ballCarrierRole(variant->conditions) : QString();
    if (situation && binding) {
        const int carrier = situation->ballCarrierIndex();
        if (carrier >= 0) {
            const int id = situation->own[std::size_t(carrier)].id;
            for (auto it = binding->cbegin(); it != binding->cend(); ++it)
                if (it.value() == id)
                    carrierRole = it.key();
        }
    }
    return carrierRole;
}

} // namespace

std::vector<QString> PlanTimeline::rolesOf(const Plan &plan)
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

Vec2 PlanTimeline::boundingCellCenter(const Field &field, const RegionSet &regions)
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

int PlanTimeline::nearestRegion(const Field &field, const RegionSet &regions, const Vec2 &p)
{
    int best = 0;
    double bestDistance = 0;
    for (const int r : regions.toList()) {
        const double d = (field.regionCenter(r) - p).squaredNorm();
        if (!best || d < bestDistance - 1e-9) {
            best = r;
            bestDistance = d;
        }
    }
    return best;
}

Vec2 PlanTimeline::goalTarget(const Field &field)
{
    return {field.length / 2 + field.goalDepth * 0.5, 0};
}

PlanTimeline::PlanTimeline(const Plan &plan, const Field &field, int variantIndex,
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

    const std::size_t variantConditions = variant ? variant->conditions.size() : 0;
    State initial;
    for (const QString &role : mRoles)
        initial.roles.push_back(
            initialRole(role, assignments, variantConditions, field, situation, binding));
    initial.ballCarrier = initialBallCarrier(variant, situation, binding);
    if (situation && situation->ball)
        initial.ball = situation->ball;
    else if (RoleState *holder = roleState(initial, initial.ballCarrier);
             holder && holder->position)
        initial.ball = *holder->position + Vec2(kBallOffset, 0);

    mBefore.reserve(std::size_t(stepCount()) + 1);
    State state = std::move(initial);
    for (int step = 1; step <= stepCount(); ++step) {
        enterStep(state, step);
        mBefore.push_back(state);
        mFirstAction.push_back(int(mActions.size()));
        play(state, step, &mActions);
    }
    mFirstAction.push_back(int(mActions.size()));
    mBefore.push_back(std::move(state));
}

int PlanTimeline::roleIndex(const QString &role) const
{
    const auto it = std::find(mRoles.begin(), mRoles.end(), role);
    return it == mRoles.end() ? -1 : int(it - mRoles.begin());
}

const PlanTimeline::State &PlanTimeline::before(int step) const
{
    return mBefore[std::size_t(std::clamp(step, 1, stepCount() + 1) - 1)];
}

std::pair<int, int> PlanTimeline::actionRange(int step) const
{
    if (step < 1 || step > stepCount())
        return {0, 0};
    return {mFirstAction[std::size_t(step - 1)], mFirstAction[std::size_t(step)]};
}

PlanTimeline::RoleState *PlanTimeline::roleState(State &state, const QString &role) const
{
    for (RoleState &rs : state.roles)
        if (rs.role == role)
            return &rs;
    return nullptr;
}

void PlanTimeline::enterStep(State &state, int step) const
{
    if (step < 2)
        return; // step 1 is entered by the variant
    for (const Condition &c : mPlan.steps[std::size_t(step - 1)].conditions) {
        const QString role = assignedRole(c);
        RoleState *rs = role.isEmpty() ? nullptr : roleState(state, role);
        if (!rs)
            continue;
        rs->regions = *assignmentRegions(c, role);
        rs->inPlay = true;
        if (std::holds_alternative<BallCarrierCondition>(c))
            state.ballCarrier = role;
    }
}

void PlanTimeline::play(State &state, int step, std::vector<ActionSpan> *spans)
{
    const Step &s = mPlan.steps[std::size_t(step - 1)];
    for (std::size_t i = 0; i < s.actions.size(); ++i) {
        const Action &action = s.actions[i];
        ActionSpan m;
        m.step = step;
        m.action = int(i);
        m.index = spans ? int(spans->size()) : 0;
        m.kind = actionKind(action);
        m.role = actingRole(action);
        RoleState *actor = roleState(state, m.role);
        if (actor) {
            m.from = actor->position;
            m.fromRegion = actor->region;
        }
        switch (m.kind) {
        case ActionKind::Dribble:
        case ActionKind::Move: {
            const int to = actionTargetRegion(action);
            m.targetRegion = to;
            if (to >= 1 && to <= kRegionCount)
                m.to = mField.regionCenter(to);
            if (actor && m.to) {
                actor->inPlay = true;
                actor->position = m.to;
                actor->region = to;
                actor->regions = RegionSet::single(to);
            }
            if (m.kind == ActionKind::Dribble && m.to)
                state.ball = *m.to + Vec2(kBallOffset, 0);
            break;
        }
        case ActionKind::Pass: {
            m.target = std::get<PassAction>(action).to;
            if (RoleState *receiver = roleState(state, m.target)) {
                m.targetRegion = receiver->region;
                if (receiver->position) {
                    m.to = receiver->position;
                    state.ball = *receiver->position + Vec2(kBallOffset, 0);
                }
            }
            state.ballCarrier = m.target;
            break;
        }
        case ActionKind::Goalshot:
            m.targetRegion = m.fromRegion;
            m.to = goalTarget(mField);
            state.ball = m.to;
            state.ballCarrier.clear();
            break;
        }
        if (spans) {
            spans->push_back(m);
            mAfterAction.push_back(state);
        }
    }
}

PlanTimeline::State PlanTimeline::at(double t) const
{
    const int steps = stepCount();
    if (!(t > 0) || steps == 0)
        return before(1);
    if (t >= steps)
        return before(steps + 1);
    const int step = int(std::floor(t)) + 1;
    const auto [first, last] = actionRange(step);
    const int count = last - first;
    if (count == 0)
        return before(step);
    const double u = (t - (step - 1)) * count;
    const int local = std::min(count - 1, int(std::floor(u)));
    const double f = u - local;

    // The board after the step's earlier actions, then the one under way blended in.
    const State &from =
        local == 0 ? before(step) : mAfterAction[std::size_t(first) + std::size_t(local) - 1];
    const ActionSpan &a = mActions[std::size_t(first) + std::size_t(local)];
    State mid = from;
    if (!a.from || !a.to)
        return mid;
    const Vec2 target = a.kind == ActionKind::Goalshot ? *a.to : *a.to + Vec2(kBallOffset, 0);
    switch (a.kind) {
    case ActionKind::Dribble:
    case ActionKind::Move:
        if (RoleState *actor = roleState(mid, a.role))
            actor->position = lerp(*a.from, *a.to, f);
        if (a.kind == ActionKind::Dribble)
            mid.ball = lerp(*a.from, *a.to, f) + Vec2(kBallOffset, 0);
        break;
    case ActionKind::Pass:
    case ActionKind::Goalshot:
        mid.ball = lerp(from.ball.value_or(*a.from), target, f);
        mid.ballCarrier.clear(); // the ball is on its way
        break;
    }
    return mid;
}

} // namespace sc
