// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/applicability/compiledplan.h"

#include <algorithm>

namespace sc {

namespace {

int internRole(std::vector<QString> &roles, const QString &role)
{
    const auto it = std::find(roles.begin(), roles.end(), role);
    if (it != roles.end())
        return int(it - roles.begin());
    roles.push_back(role);
    return int(roles.size()) - 1;
}

CompiledCondition compileCondition(const Condition &c, std::vector<QString> &roles)
{
    using K = CompiledCondition::Kind;
    CompiledCondition out;
    if (const auto *b = std::get_if<BallCarrierCondition>(&c)) {
        out.kind = K::BallCarrier;
        out.roleA = internRole(roles, b->role);
        out.regions = b->regions;
    } else if (const auto *p = std::get_if<PlayerCondition>(&c)) {
        out.kind = K::Player;
        out.roleA = internRole(roles, p->role);
        out.regions = p->regions;
    } else if (const auto *l = std::get_if<PassLineFreeCondition>(&c)) {
        out.kind = K::PassLineFree;
        out.roleA = internRole(roles, l->from);
        out.roleB = internRole(roles, l->to);
        out.distance2 = l->clearance * l->clearance;
    } else if (const auto *f = std::get_if<FreeCondition>(&c)) {
        out.kind = K::Free;
        out.roleA = internRole(roles, f->role);
        out.distance2 = f->radius * f->radius;
    } else if (const auto *g = std::get_if<GameStateCondition>(&c)) {
        out.kind = K::GameState;
        out.gameStates = g->states;
    } else {
        const bool opponents = std::holds_alternative<OpponentsCondition>(c);
        const CountCondition &n =
            opponents ? static_cast<const CountCondition &>(std::get<OpponentsCondition>(c))
                      : static_cast<const CountCondition &>(std::get<TeammatesCondition>(c));
        out.kind = opponents ? K::Opponents : K::Teammates;
        out.regions = n.regions;
        out.min = n.min;
        out.max = n.max;
    }
    return out;
}

ConditionSet compileSet(const std::vector<Condition> &conditions, std::vector<QString> &roles,
                        bool ballCarrierOnly = false)
{
    ConditionSet set;
    // Intern Assignment roles first so that a role's index follows the
    // order in which the plan binds it.
    for (int i = 0; i < int(conditions.size()); ++i) {
        if (conditionClass(conditions[i]) != ConditionClass::Assignment)
            continue;
        if (ballCarrierOnly && !std::holds_alternative<BallCarrierCondition>(conditions[i]))
            continue;
        CompiledCondition cc = compileCondition(conditions[i], roles);
        cc.source = i;
        set.conditions.push_back(cc);
    }
    set.assignmentEnd = int(set.conditions.size());
    if (!ballCarrierOnly) {
        for (ConditionClass cls : {ConditionClass::Dependent, ConditionClass::Independent}) {
            for (int i = 0; i < int(conditions.size()); ++i) {
                if (conditionClass(conditions[i]) != cls)
                    continue;
                CompiledCondition cc = compileCondition(conditions[i], roles);
                cc.source = i;
                set.conditions.push_back(cc);
            }
            if (cls == ConditionClass::Dependent)
                set.dependentEnd = int(set.conditions.size());
        }
    } else {
        set.dependentEnd = set.assignmentEnd;
    }
    return set;
}

bool bindsRole(const ConditionSet &set, int role)
{
    for (int i = 0; i < set.assignmentEnd; ++i)
        if (set.conditions[i].roleA == role)
            return true;
    return false;
}

} // namespace

void selectConditions(const ConditionSet &set, int begin, int end, ConditionSet &out)
{
    auto inRange = [begin, end](const CompiledCondition &c) {
        return c.source >= begin && c.source < end;
    };
    out.conditions.clear();
    out.runningOnly = false;
    for (int i = 0; i < set.assignmentEnd; ++i)
        if (inRange(set.conditions[i]))
            out.conditions.push_back(set.conditions[i]);
    out.assignmentEnd = int(out.conditions.size());
    for (int i = set.assignmentEnd; i < set.dependentEnd; ++i) {
        const CompiledCondition &c = set.conditions[i];
        if (!inRange(c))
            continue;
        for (int role : {c.roleA, c.roleB}) {
            if (role < 0 || bindsRole(out, role))
                continue;
            CompiledCondition any;
            any.kind = CompiledCondition::Kind::Player;
            any.roleA = role;
            any.regions = RegionSet::all();
            out.conditions.insert(out.conditions.begin() + out.assignmentEnd++, any);
        }
    }
    for (int i = set.assignmentEnd; i < int(set.conditions.size()); ++i) {
        if (i == set.dependentEnd)
            out.dependentEnd = int(out.conditions.size());
        if (inRange(set.conditions[i]))
            out.conditions.push_back(set.conditions[i]);
    }
    if (set.dependentEnd == int(set.conditions.size()))
        out.dependentEnd = int(out.conditions.size());
}

int CompiledPlan::roleIndex(QStringView role) const
{
    for (int i = 0; i < int(roles.size()); ++i)
        if (roles[i] == role)
            return i;
    return -1;
}

CompiledPlan CompiledPlan::compile(const Plan &plan)
{
    CompiledPlan out;
    for (const Variant &v : plan.variants) {
        ConditionSet &set = out.variants.emplace_back(compileSet(v.conditions, out.roles));
        set.runningOnly = true;
        for (const Condition &c : v.conditions) {
            if (const auto *b = std::get_if<BallCarrierCondition>(&c))
                out.ballCarrierRegions |= b->regions;
            if (const auto *g = std::get_if<GameStateCondition>(&c)) {
                out.gameStates |= g->states;
                set.runningOnly = false;
            }
        }
        if (set.runningOnly)
            out.gameStates |= GameStates::running();
    }
    for (const Step &s : plan.steps) {
        out.steps.push_back(compileSet(s.conditions, out.roles));
        out.stepBallCarrierParts.push_back(compileSet(s.conditions, out.roles, true));
        for (const Action &a : s.actions)
            for (const QString &role : actionRoles(a))
                internRole(out.roles, role);
    }
    out.actionCounts = countActions(plan);
    return out;
}

std::array<int, 3> CompiledPlan::countActions(const Plan &plan)
{
    std::array<int, 3> counts{};
    for (const Step &s : plan.steps)
        for (const Action &a : s.actions)
            if (const ActionKind k = actionKind(a); k != ActionKind::Move)
                ++counts[std::size_t(k)];
    return counts;
}

} // namespace sc
