// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/plan/planedit.h"

#include "engine/execution/plantimeline.h"

#include <algorithm>

namespace sc {

ElementPath BoardPage::conditionPath(int index) const
{
    return step == 0 ? ElementPath::ofVariantCondition(plan, variant, index)
                     : ElementPath::ofStepCondition(plan, step, index);
}

BoardPage BoardPage::of(const ElementPath &path)
{
    BoardPage page;
    page.plan = path.plan;
    page.variant = std::max(0, path.variant);
    page.step = std::max(0, path.step);
    return page;
}

namespace planedit {

const std::vector<Condition> *pageConditions(const Plan &plan, const BoardPage &page)
{
    if (page.step == 0)
        return page.variant < int(plan.variants.size()) ? &plan.variants[page.variant].conditions
                                                        : nullptr;
    return page.step < int(plan.steps.size()) ? &plan.steps[page.step].conditions : nullptr;
}

std::vector<Condition> *pageConditions(Plan &plan, const BoardPage &page)
{
    return const_cast<std::vector<Condition> *>(pageConditions(std::as_const(plan), page));
}

std::vector<QString> planRoles(const Plan &plan)
{
    std::vector<QString> roles;
    auto note = [&roles](const std::vector<Condition> &conditions) {
        for (const Condition &c : conditions) {
            const QString role = assignedRole(c);
            if (!role.isEmpty() && std::find(roles.begin(), roles.end(), role) == roles.end())
                roles.push_back(role);
        }
    };
    for (const Variant &v : plan.variants)
        note(v.conditions);
    for (const Step &s : plan.steps)
        note(s.conditions);
    return roles;
}

QString nextRoleName(const Plan &plan)
{
    const std::vector<QString> used = planRoles(plan);
    for (int round = 1;; ++round)
        for (char c = 'A'; c <= 'Z'; ++c) {
            QString name = QString(QChar::fromLatin1(c));
            if (round > 1)
                name += QString::number(round);
            if (std::find(used.begin(), used.end(), name) == used.end())
                return name;
        }
}

int assignmentIndex(const std::vector<Condition> &conditions, const QString &role)
{
    for (int i = 0; i < int(conditions.size()); ++i)
        if (assignedRole(conditions[i]) == role)
            return i;
    return -1;
}

QString ballHolder(const Plan &plan, const BoardPage &page)
{
    if (const auto *conditions = pageConditions(plan, page))
        for (const Condition &c : *conditions)
            if (const auto *b = std::get_if<BallCarrierCondition>(&c))
                return b->role;
    // Follow the ball from the variant through the passes of earlier steps.
    const PlanTimeline timeline(plan, Field{}, page.variant);
    return timeline.before(page.step + 1).ballCarrier;
}

int shiftedRegion(int region, int rows, int columns)
{
    const int row = regionRow(region) + rows;
    const int column = regionColumn(region) + columns;
    if (row < 0 || row >= kRows || column < 0 || column >= kColumns)
        return 0;
    return row * kColumns + column + 1;
}

std::optional<RegionSet> shiftedRegions(const RegionSet &regions, int rows, int columns)
{
    RegionSet out;
    for (int r : regions.toList()) {
        const int moved = shiftedRegion(r, rows, columns);
        if (!moved)
            return std::nullopt;
        out.insert(moved);
    }
    return out;
}

RegionSet rectangle(int cornerA, int cornerB)
{
    RegionSet out;
    // Not std::minmax: it would hand back references to these temporaries.
    const int r0 = std::min(regionRow(cornerA), regionRow(cornerB));
    const int r1 = std::max(regionRow(cornerA), regionRow(cornerB));
    const int c0 = std::min(regionColumn(cornerA), regionColumn(cornerB));
    const int c1 = std::max(regionColumn(cornerA), regionColumn(cornerB));
    for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c)
            out.insert(r * kColumns + c + 1);
    return out;
}

Step followingStep(const Plan &plan, int after)
{
    // Where each role may stand once step `after` (0-based) has played.
    const PlanTimeline timeline(plan, Field{});
    const PlanTimeline::State &state = timeline.after(after + 1);
    Step step;
    for (const PlanTimeline::RoleState &rs : state.roles) {
        if (!rs.inPlay || rs.regions.isEmpty())
            continue;
        if (rs.role == state.ballCarrier)
            step.conditions.insert(step.conditions.begin(),
                                   BallCarrierCondition{rs.role, rs.regions});
        else
            step.conditions.push_back(PlayerCondition{rs.role, rs.regions});
    }
    return step;
}

Plan emptyPlan(const QString &name)
{
    Plan plan;
    plan.name = name;
    plan.variants.emplace_back();
    plan.steps.emplace_back();
    return plan;
}

QString uniquePlanName(const Planbase &planbase, const QString &base)
{
    if (planbase.indexOfPlan(base) < 0)
        return base;
    for (int n = 2;; ++n) {
        QString name = QStringLiteral("%1 %2").arg(base).arg(n);
        if (planbase.indexOfPlan(name) < 0)
            return name;
    }
}

const Condition &conditionAt(const Planbase &planbase, const ElementPath &path)
{
    const Plan &plan = planbase.plans.at(path.plan);
    const auto &list = path.variant >= 0 ? plan.variants.at(path.variant).conditions
                                         : plan.steps.at(path.step).conditions;
    return list.at(path.condition);
}

const Action &actionAt(const Planbase &planbase, const ElementPath &path)
{
    return planbase.plans.at(path.plan).steps.at(path.step).actions.at(path.action);
}

RegionSet *regionsOf(Condition &condition)
{
    return const_cast<RegionSet *>(regionsOf(std::as_const(condition)));
}

const RegionSet *regionsOf(const Condition &condition)
{
    return conditionRegions(condition);
}

void renameRole(Plan &plan, const QString &from, const QString &to)
{
    auto rename = [&](QString &role) {
        if (role == from)
            role = to;
    };
    // Conditions and actions alike: whatever names a role, by any attribute.
    auto renameIn = [&](auto &element) {
        std::visit(
            [&](auto &x) {
                if constexpr (requires { x.role; })
                    rename(x.role);
                if constexpr (requires { x.from; })
                    rename(x.from), rename(x.to);
            },
            element);
    };
    for (Variant &v : plan.variants)
        std::for_each(v.conditions.begin(), v.conditions.end(), renameIn);
    for (Step &s : plan.steps) {
        std::for_each(s.conditions.begin(), s.conditions.end(), renameIn);
        std::for_each(s.actions.begin(), s.actions.end(), renameIn);
    }
}

bool pageNamesRole(const Plan &plan, const BoardPage &page, const QString &role)
{
    Plan copy = plan;
    removeRoleFromPage(copy, page, role);
    return !(copy == plan);
}

void removeRoleFromPage(Plan &plan, const BoardPage &page, const QString &role)
{
    auto names = [&role](const std::vector<QString> &roles) {
        return std::find(roles.begin(), roles.end(), role) != roles.end();
    };
    if (auto *conditions = pageConditions(plan, page))
        std::erase_if(*conditions, [&](const Condition &c) { return names(conditionRoles(c)); });
    if (page.step < int(plan.steps.size()))
        std::erase_if(plan.steps[page.step].actions,
                      [&](const Action &a) { return names(actionRoles(a)); });
}

} // namespace planedit
} // namespace sc
