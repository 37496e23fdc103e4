// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/scene/planscene.h"

#include "engine/execution/plantimeline.h"
#include "ui/render/scene/planwording.h"
#include "ui/render/scene/renderstyle.h"

#include <QStringList>

namespace sc {

namespace {

ArrowKind arrowKind(ActionKind kind)
{
    switch (kind) {
    case ActionKind::Dribble:
        return ArrowKind::Dribble;
    case ActionKind::Pass:
        return ArrowKind::Pass;
    case ActionKind::Goalshot:
        return ArrowKind::Goalshot;
    case ActionKind::Move:
        return ArrowKind::Move;
    }
    return ArrowKind::Pass;
}

class SceneBuilder
{
public:
    SceneBuilder(const PlanTimeline &timeline, const PlanTimeline::State &state, FieldScene &scene)
        : mTimeline(timeline), mState(state), mScene(scene)
    {
    }

    QColor color(const QString &role) const
    {
        const int index = mTimeline.roleIndex(role);
        return index < 0 ? style::kChalk : style::roleColor(index);
    }

    std::optional<Vec2> positionOf(const QString &role) const
    {
        for (const PlanTimeline::RoleState &rs : mState.roles)
            if (rs.role == role)
                return rs.position;
        return std::nullopt;
    }

    void addConditions(const std::vector<Condition> &conditions)
    {
        for (const Condition &c : conditions) {
            if (const auto *b = std::get_if<BallCarrierCondition>(&c))
                addRoleShade(b->role, b->regions);
            else if (const auto *p = std::get_if<PlayerCondition>(&c))
                addRoleShade(p->role, p->regions);
            else if (const auto *o = std::get_if<OpponentsCondition>(&c))
                addCountShade(*o, style::kOpponentZone);
            else if (const auto *t = std::get_if<TeammatesCondition>(&c))
                addCountShade(*t, style::kTeammateZone);
            else if (const auto *l = std::get_if<PassLineFreeCondition>(&c))
                addCorridor(*l);
            else if (const auto *f = std::get_if<FreeCondition>(&c))
                addFreeCircle(*f);
        }
    }

    void addArrows(std::optional<int> step)
    {
        for (const PlanTimeline::ActionSpan &m : mTimeline.actions()) {
            if (!m.from || !m.to)
                continue;
            SceneArrow a;
            a.kind = arrowKind(m.kind);
            a.from = *m.from;
            a.to = *m.to;
            a.label = QString::number(m.step);
            a.step = m.step;
            a.action = m.action;
            a.color = color(m.role);
            a.highlighted = step && m.step == *step;
            a.dimmed = step && m.step != *step;
            mScene.arrows.push_back(a);
        }
    }

    /// Marks where dribbles and moves will take the roles (whole-plan view).
    void addDestinations()
    {
        for (const PlanTimeline::ActionSpan &m : mTimeline.actions()) {
            if ((m.kind != ActionKind::Dribble && m.kind != ActionKind::Move) || !m.to)
                continue;
            SceneRobot ghost;
            ghost.position = *m.to;
            ghost.role = m.role;
            ghost.color = color(m.role);
            ghost.ghost = true;
            mScene.robots.push_back(ghost);
        }
    }

    void addRoleRobots(const Situation *situation)
    {
        for (const PlanTimeline::RoleState &rs : mState.roles) {
            // Bound roles are drawn on their robots by addSituation().
            if (!rs.position ||
                (situation && rs.robotId >= 0 && situation->indexOfOwn(rs.robotId) >= 0))
                continue;
            SceneRobot r;
            r.position = *rs.position;
            r.role = rs.role;
            r.color = color(rs.role);
            r.ballCarrier = rs.role == mState.ballCarrier;
            mScene.robots.push_back(r);
        }
    }

    void addSituation(const Situation &situation)
    {
        const int carrierIndex = situation.ballCarrierIndex();
        for (std::size_t i = 0; i < situation.own.size(); ++i) {
            const Robot &robot = situation.own[i];
            SceneRobot r;
            r.position = robot.position;
            r.id = robot.id;
            r.ballCarrier = int(i) == carrierIndex;
            for (const PlanTimeline::RoleState &rs : mState.roles) {
                if (rs.robotId != robot.id)
                    continue;
                r.role = rs.role;
                r.color = color(rs.role);
                if (rs.position)
                    r.position = *rs.position;
                r.ballCarrier = rs.role == mState.ballCarrier;
            }
            mScene.robots.push_back(r);
        }
        for (const Robot &robot : situation.opponents) {
            SceneRobot r;
            r.team = SceneTeam::Opponent;
            r.position = robot.position;
            r.id = robot.id;
            mScene.robots.push_back(r);
        }
    }

    void addLegend(const std::vector<Condition> &shown, const QString &ballCarrier)
    {
        for (const QString &role : mTimeline.roles()) {
            QString text = role;
            if (role == ballCarrier)
                text += QStringLiteral(" \u00b7 ball carrier");
            for (const PlanTimeline::RoleState &rs : mState.roles)
                if (rs.role == role && rs.robotId >= 0)
                    text += QStringLiteral(" \u00b7 robot %1").arg(rs.robotId);
            mScene.legend.push_back({color(role), text, false});
        }
        for (const Condition &c : shown) {
            if (const auto *o = std::get_if<OpponentsCondition>(&c))
                mScene.legend.push_back(
                    {style::kOpponentZone,
                     QStringLiteral("opponents %1").arg(planwording::countRange(*o)), true});
            else if (const auto *t = std::get_if<TeammatesCondition>(&c))
                mScene.legend.push_back(
                    {style::kTeammateZone,
                     QStringLiteral("teammates %1").arg(planwording::countRange(*t)), true});
            else if (const auto *g = std::get_if<GameStateCondition>(&c))
                mScene.legend.push_back({style::kChalk, planwording::condition(*g), false});
        }
    }

private:
    void addRoleShade(const QString &role, const RegionSet &regions)
    {
        SceneRegionShade s;
        s.regions = regions;
        s.color = color(role);
        s.role = role;
        s.label = role;
        mScene.regions.push_back(s);
    }

    void addCountShade(const CountCondition &c, const QColor &color)
    {
        SceneRegionShade s;
        s.regions = c.regions;
        s.color = color;
        s.label = planwording::countRange(c);
        s.dashedOutline = true;
        mScene.regions.push_back(s);
    }

    void addCorridor(const PassLineFreeCondition &l)
    {
        const std::optional<Vec2> a = positionOf(l.from);
        const std::optional<Vec2> b = positionOf(l.to);
        if (a && b)
            mScene.corridors.push_back({*a, *b, l.clearance, color(l.from)});
    }

    void addFreeCircle(const FreeCondition &f)
    {
        if (const std::optional<Vec2> p = positionOf(f.role))
            mScene.circles.push_back({*p, f.radius, color(f.role), true});
    }

    const PlanTimeline &mTimeline;
    const PlanTimeline::State &mState;
    FieldScene &mScene;
};

} // namespace

QColor planRoleColor(const Plan &plan, const QString &role)
{
    const std::vector<QString> roles = PlanTimeline::rolesOf(plan);
    const auto it = std::find(roles.begin(), roles.end(), role);
    return it == roles.end() ? QColor() : style::roleColor(int(it - roles.begin()));
}

FieldScene buildPlanScene(const Planbase &planbase, int planIndex, std::optional<int> step,
                          const Situation *situation, const Binding *binding, int variantIndex,
                          std::optional<double> time)
{
    FieldScene scene;
    scene.field = planbase.effectiveField();
    if (planIndex < 0 || planIndex >= int(planbase.plans.size())) {
        scene.title = planbase.name;
        return scene;
    }
    const Plan &plan = planbase.plans[std::size_t(planIndex)];
    scene.title = plan.name;
    const int steps = int(plan.steps.size());
    if (step && (*step < 1 || *step > steps))
        return scene;
    if (variantIndex < 0 || variantIndex >= int(plan.variants.size()))
        variantIndex = 0;

    const PlanTimeline timeline(plan, scene.field, variantIndex, situation, binding);
    const PlanTimeline::State state = time ? timeline.at(*time) : timeline.before(step.value_or(1));
    SceneBuilder builder(timeline, state, scene);

    static const std::vector<Condition> none;
    const std::vector<Condition> &variantConditions =
        plan.variants.empty() ? none : plan.variants[std::size_t(variantIndex)].conditions;
    const std::vector<Condition> &shown =
        step && *step > 1 ? plan.steps[std::size_t(*step - 1)].conditions : variantConditions;
    builder.addConditions(shown);
    builder.addArrows(step);
    if (!step)
        builder.addDestinations();
    if (situation)
        builder.addSituation(*situation);
    builder.addRoleRobots(situation);
    scene.ball = state.ball;
    builder.addLegend(shown, state.ballCarrier);

    if (step)
        scene.note = plan.steps[std::size_t(*step - 1)].note;
    QStringList subtitle;
    if (step) {
        // A step without actions yet says so by its number alone.
        const QString actions = planwording::actions(plan.steps[std::size_t(*step - 1)].actions);
        subtitle << (actions.isEmpty()
                         ? QStringLiteral("step %1 of %2").arg(*step).arg(steps)
                         : QStringLiteral("step %1 of %2: %3").arg(*step).arg(steps).arg(actions));
    } else
        subtitle << (steps == 1 ? QStringLiteral("1 step") : QStringLiteral("%1 steps").arg(steps));
    if (plan.variants.size() > 1)
        subtitle
            << QStringLiteral("variant %1 of %2").arg(variantIndex + 1).arg(plan.variants.size());
    if (situation && !binding)
        subtitle << QStringLiteral("no consistent variant in this situation");
    scene.subtitle = subtitle.join(QStringLiteral(" \u00b7 "));
    return scene;
}

} // namespace sc
