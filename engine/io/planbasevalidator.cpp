// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/planbasevalidator.h"

#include "engine/io/messagetext.h"

#include <QHash>
#include <QVarLengthArray>

#include <algorithm>
#include <cmath>

namespace sc {

namespace {

/// A few role names; plans have a handful, so a linear search wins.
class RoleList
{
public:
    bool contains(QStringView role) const
    {
        return std::find(mRoles.begin(), mRoles.end(), role) != mRoles.end();
    }
    void add(QStringView role)
    {
        if (!role.isEmpty() && !contains(role))
            mRoles.push_back(role);
    }

private:
    QVarLengthArray<QStringView, 8> mRoles;
};

QString planLabel(const Plan &plan, int index)
{
    return plan.name.isEmpty() ? QStringLiteral("plan %1").arg(index + 1)
                               : QStringLiteral("plan %1").arg(quoted(plan.name));
}

/// The checks of one plan; `where` strings are "plan 'x', variant 2" and the like.
class PlanChecker
{
public:
    PlanChecker(const Plan &plan, int index, std::vector<ValidationIssue> &out)
        : mPlan(plan), mIndex(index), mOut(out)
    {
    }

    void run();

private:
    /// Where a role must be bound: in variant `variant`, or (variant < 0)
    /// in step `step`, whose own Assignment conditions are in `here`.
    struct Scope
    {
        int variant = -1;
        int step = -1;
        const RoleList *here = nullptr;
    };

    // Messages are made only when there is something to say: the editor
    // validates on every change.
    QString label() const { return planLabel(mPlan, mIndex); }
    QString where(const Scope &scope) const
    {
        return scope.variant >= 0
                   ? QStringLiteral("%1, variant %2")
                         .arg(label(), QString::number(scope.variant + 1))
                   : QStringLiteral("%1, step %2").arg(label(), QString::number(scope.step + 1));
    }

    void issue(const ElementPath &path, const QString &message) { mOut.push_back({path, message}); }
    void checkTags();
    void checkVariant(int v);
    void checkStep(int s);
    void checkNote(int s);
    void checkCondition(const Condition &c, const ElementPath &path, const Scope &scope);
    void checkAction(const Action &a, const ElementPath &path, const Scope &scope);
    /// Checks that @p role (the @p attribute of @p element) is named and bound.
    bool checkRole(QStringView role, QStringView element, QStringView attribute,
                   const ElementPath &path, const Scope &scope);
    void checkRegion(int region, QStringView element, const ElementPath &path, const Scope &scope);
    void checkDistance(double value, QStringView element, QStringView attribute,
                       const ElementPath &path, const Scope &scope);
    void checkCount(const CountCondition &c, QStringView element, const ElementPath &path,
                    const Scope &scope);

    const Plan &mPlan;
    const int mIndex;
    std::vector<ValidationIssue> &mOut;
    std::vector<RoleList> mVariantRoles; ///< bound by each variant
    RoleList mStepRoles;                 ///< bound by the conditions of the steps so far
};

RoleList assignedRoles(const std::vector<Condition> &conditions)
{
    RoleList roles;
    for (const Condition &c : conditions)
        roles.add(assignedRole(c));
    return roles;
}

void PlanChecker::run()
{
    if (mPlan.variants.empty())
        issue(ElementPath::ofPlan(mIndex),
              QStringLiteral("%1 has no variant (a plan needs at least one)").arg(label()));
    if (mPlan.steps.empty())
        issue(ElementPath::ofPlan(mIndex),
              QStringLiteral("%1 has no step (a plan needs at least one)").arg(label()));
    for (const Variant &variant : mPlan.variants)
        mVariantRoles.push_back(assignedRoles(variant.conditions));
    checkTags();
    for (int v = 0; v < int(mPlan.variants.size()); ++v)
        checkVariant(v);
    for (int s = 0; s < int(mPlan.steps.size()); ++s) {
        checkStep(s);
        checkNote(s);
    }
}

void PlanChecker::checkTags()
{
    const QString problem = tagsProblem(mPlan.tags);
    if (!problem.isEmpty())
        issue(ElementPath::ofPlan(mIndex), QStringLiteral("%1: %2").arg(label(), problem));
}

void PlanChecker::checkNote(int s)
{
    const QString &note = mPlan.steps[s].note;
    if (note.size() > Step::kMaxNoteLength)
        issue(ElementPath::ofStep(mIndex, s),
              QStringLiteral("%1, step %2: the note has %3 characters, more than the %4 a board "
                             "shows")
                  .arg(label(), QString::number(s + 1), QString::number(note.size()),
                       QString::number(Step::kMaxNoteLength)));
}

void PlanChecker::checkVariant(int v)
{
    const Scope scope{v};
    const std::vector<Condition> &conditions = mPlan.variants[v].conditions;
    int ballCarriers = 0;
    int gameStates = 0;
    for (int c = 0; c < int(conditions.size()); ++c) {
        const ElementPath path = ElementPath::ofVariantCondition(mIndex, v, c);
        // Two would only say the intersection of their states: one says it plainly.
        if (std::holds_alternative<GameStateCondition>(conditions[c]) && ++gameStates == 2)
            issue(path, QStringLiteral("%1: a second gamestate condition; a variant has at most "
                                       "one (list the states in one: is=\"a b\")")
                            .arg(where(scope)));
        if (const auto *b = std::get_if<BallCarrierCondition>(&conditions[c]);
            b && ++ballCarriers == 2)
            issue(path,
                  QStringLiteral("%1: a second ballcarrier condition (role %2); a variant has "
                                 "exactly one")
                      .arg(where(scope), quoted(b->role)));
        checkCondition(conditions[c], path, scope);
    }
    if (ballCarriers == 0)
        issue(ElementPath::ofVariant(mIndex, v),
              QStringLiteral("%1 has no ballcarrier condition (a variant needs exactly one)")
                  .arg(where(scope)));
}

void PlanChecker::checkStep(int s)
{
    const Step &step = mPlan.steps[s];
    const RoleList here = assignedRoles(step.conditions);
    const Scope scope{-1, s, &here};
    if (s == 0 && !step.conditions.empty())
        issue(ElementPath::ofStepCondition(mIndex, 0, 0),
              QStringLiteral("%1 has conditions; the first step has none (the variants are its "
                             "entry conditions)")
                  .arg(where(scope)));
    if (s > 0 && step.conditions.empty())
        issue(ElementPath::ofStep(mIndex, s),
              QStringLiteral("%1 has no conditions (every step after the first needs at least one)")
                  .arg(where(scope)));
    if (step.actions.empty())
        issue(
            ElementPath::ofStep(mIndex, s),
            QStringLiteral("%1 has no actions (every step needs at least one)").arg(where(scope)));
    for (int c = 0; c < int(step.conditions.size()); ++c) {
        const ElementPath path = ElementPath::ofStepCondition(mIndex, s, c);
        // The referee's set piece ends as the ball moves, that is as the
        // plan's first step plays: a later step could never see it.
        if (std::holds_alternative<GameStateCondition>(step.conditions[c]))
            issue(path, QStringLiteral("%1: a gamestate condition belongs in a variant (the steps "
                                       "play once the ball is in play)")
                            .arg(where(scope)));
        checkCondition(step.conditions[c], path, scope);
    }
    for (int a = 0; a < int(step.actions.size()); ++a)
        checkAction(step.actions[a], ElementPath::ofAction(mIndex, s, a), scope);
    for (const Condition &c : step.conditions)
        mStepRoles.add(assignedRole(c));
}

void PlanChecker::checkCondition(const Condition &c, const ElementPath &path, const Scope &scope)
{
    const QString element = conditionElementName(c);
    if (conditionClass(c) == ConditionClass::Assignment) {
        const QString role = assignedRole(c);
        if (role.isEmpty())
            issue(path, QStringLiteral("%1: %2 has an empty role name").arg(where(scope), element));
        const RegionSet &regions = std::holds_alternative<BallCarrierCondition>(c)
                                       ? std::get<BallCarrierCondition>(c).regions
                                       : std::get<PlayerCondition>(c).regions;
        if (regions.isEmpty())
            issue(path, QStringLiteral("%1: %2 %3 has no regions")
                            .arg(where(scope), element, quoted(role)));
    } else if (const auto *p = std::get_if<PassLineFreeCondition>(&c)) {
        const bool from = checkRole(p->from, element, u"from", path, scope);
        const bool to = checkRole(p->to, element, u"to", path, scope);
        if (from && to && p->from == p->to)
            issue(path, QStringLiteral("%1: passlinefree from role %2 to itself")
                            .arg(where(scope), quoted(p->from)));
        checkDistance(p->clearance, element, u"clearance", path, scope);
    } else if (const auto *f = std::get_if<FreeCondition>(&c)) {
        checkRole(f->role, element, u"role", path, scope);
        checkDistance(f->radius, element, u"radius", path, scope);
    } else if (const auto *o = std::get_if<OpponentsCondition>(&c)) {
        checkCount(*o, element, path, scope);
    } else if (const auto *t = std::get_if<TeammatesCondition>(&c)) {
        checkCount(*t, element, path, scope);
    } else if (const auto *g = std::get_if<GameStateCondition>(&c); g && g->states.isEmpty()) {
        issue(path, QStringLiteral("%1: gamestate names no game state").arg(where(scope)));
    }
}

void PlanChecker::checkAction(const Action &a, const ElementPath &path, const Scope &scope)
{
    const QString element = actionElementName(a);
    if (const auto *p = std::get_if<PassAction>(&a)) {
        const bool from = checkRole(p->from, element, u"from", path, scope);
        const bool to = checkRole(p->to, element, u"to", path, scope);
        if (from && to && p->from == p->to)
            issue(path, QStringLiteral("%1: pass from role %2 to itself")
                            .arg(where(scope), quoted(p->from)));
        return;
    }
    checkRole(actingRole(a), element, u"role", path, scope);
    if (actionKind(a) == ActionKind::Dribble || actionKind(a) == ActionKind::Move)
        checkRegion(actionTargetRegion(a), element, path, scope);
}

bool PlanChecker::checkRole(QStringView role, QStringView element, QStringView attribute,
                            const ElementPath &path, const Scope &scope)
{
    const auto what = [&] {
        return attribute == u"role" ? QStringLiteral("%1 role").arg(element)
                                    : QStringLiteral("%1 %2 role").arg(element, attribute);
    };
    if (role.isEmpty()) {
        issue(path, QStringLiteral("%1: %2 has an empty name").arg(where(scope), what()));
        return false;
    }
    QString unbound;
    if (scope.variant >= 0) {
        if (!mVariantRoles[scope.variant].contains(role))
            unbound = QStringLiteral("which no ballcarrier or player condition of variant %1 binds")
                          .arg(scope.variant + 1);
    } else if (!scope.here->contains(role) && !mStepRoles.contains(role)) {
        const auto missing = std::find_if(mVariantRoles.begin(), mVariantRoles.end(),
                                          [&](const RoleList &r) { return !r.contains(role); });
        const bool anyBinds = std::any_of(mVariantRoles.begin(), mVariantRoles.end(),
                                          [&](const RoleList &r) { return r.contains(role); });
        if (missing != mVariantRoles.end()) {
            unbound = anyBinds
                          ? QStringLiteral("which variant %1 does not bind (nor does an earlier "
                                           "step)")
                                .arg(missing - mVariantRoles.begin() + 1)
                          : QStringLiteral("which no variant or earlier step binds");
        }
    }
    if (unbound.isEmpty())
        return true;
    issue(path, QStringLiteral("%1: %2 %3, %4").arg(where(scope), what(), quoted(role), unbound));
    return false;
}

void PlanChecker::checkRegion(int region, QStringView element, const ElementPath &path,
                              const Scope &scope)
{
    if (region < 1 || region > kRegionCount)
        issue(path, QStringLiteral("%1: %2 to region %3, which is outside 1-%4")
                        .arg(where(scope), element, QString::number(region),
                             QString::number(kRegionCount)));
}

void PlanChecker::checkDistance(double value, QStringView element, QStringView attribute,
                                const ElementPath &path, const Scope &scope)
{
    QString problem;
    if (!std::isfinite(value))
        problem = QStringLiteral("is not a finite number");
    else if (value < 0)
        problem = QStringLiteral("is negative");
    if (!problem.isEmpty())
        issue(path, QStringLiteral("%1: %2 %3 %4 %5")
                        .arg(where(scope), element, attribute, QString::number(value), problem));
}

void PlanChecker::checkCount(const CountCondition &c, QStringView element, const ElementPath &path,
                             const Scope &scope)
{
    if (c.regions.isEmpty())
        issue(path, QStringLiteral("%1: %2 has no regions").arg(where(scope), element));
    if (c.min < 0)
        issue(path, QStringLiteral("%1: %2 min %3 is negative")
                        .arg(where(scope), element, QString::number(c.min)));
    if (c.max < CountCondition::kUnbounded)
        issue(path, QStringLiteral("%1: %2 max %3 is negative")
                        .arg(where(scope), element, QString::number(c.max)));
    else if (c.max != CountCondition::kUnbounded && c.min > c.max)
        issue(path,
              QStringLiteral("%1: %2 min %3 is greater than max %4")
                  .arg(where(scope), element, QString::number(c.min), QString::number(c.max)));
}

} // namespace

std::vector<ValidationIssue> validatePlanNames(const Planbase &planbase)
{
    std::vector<ValidationIssue> out;
    QHash<QStringView, int> first;
    first.reserve(qsizetype(planbase.plans.size()));
    for (int p = 0; p < int(planbase.plans.size()); ++p) {
        const QString &name = planbase.plans[p].name;
        if (name.isEmpty()) {
            out.push_back(
                {ElementPath::ofPlan(p), QStringLiteral("plan %1 has no name").arg(p + 1)});
            continue;
        }
        const auto it = first.constFind(name);
        if (it == first.constEnd()) {
            first.insert(name, p);
            continue;
        }
        out.push_back({ElementPath::ofPlan(p),
                       QStringLiteral("plan %1 is defined twice (plans %2 and %3); plan names must "
                                      "be unique")
                           .arg(quoted(name), QString::number(*it + 1), QString::number(p + 1))});
    }
    return out;
}

std::vector<ValidationIssue> validatePlan(const Planbase &planbase, int planIndex)
{
    std::vector<ValidationIssue> out;
    if (planIndex >= 0 && planIndex < int(planbase.plans.size()))
        PlanChecker(planbase.plans[planIndex], planIndex, out).run();
    return out;
}

std::vector<ValidationIssue> validatePlanbase(const Planbase &planbase)
{
    const std::vector<ValidationIssue> names = validatePlanNames(planbase);
    std::vector<ValidationIssue> out;
    auto name = names.begin();
    for (int p = 0; p < int(planbase.plans.size()); ++p) {
        for (; name != names.end() && name->path.plan == p; ++name)
            out.push_back(*name);
        std::vector<ValidationIssue> plan = validatePlan(planbase, p);
        std::move(plan.begin(), plan.end(), std::back_inserter(out));
    }
    return out;
}

} // namespace sc
