// SPDX-License-Identifier: GPL-3.0-or-later
// The one model of a plan over time that the renderer, the editor, the
// simulator and the Coach panel share.
#include "engine/execution/plantimeline.h"
#include "tst_render_fixtures.h"

#include <QTest>

using namespace sc;

class TestPlanTimeline : public QObject
{
    Q_OBJECT
private slots:
    void boardAtStep();
    void regionsFollowConditionsAndActions();
    void boundRobotsAndTargetRegions();
    void interpolation();
    void laterRoleIsNotInPlayUntilBound();
};

namespace {

bool near(const std::optional<Vec2> &a, const Vec2 &b)
{
    return a && (*a - b).norm() < 1e-9;
}

} // namespace

void TestPlanTimeline::boardAtStep()
{
    const Plan plan = renderfixtures::wingPass();
    const Field f;
    const PlanTimeline timeline(plan, f);
    QCOMPARE(timeline.roles(), (std::vector<QString>{QStringLiteral("A"), QStringLiteral("B")}));
    // Step 1: A at the centre of the bounding cell of 23 24 33 (columns 2-3,
    // rows 2-3), B of 36 37 46 47.
    const PlanTimeline::State &s1 = timeline.before(1);
    QCOMPARE(s1.ballCarrier, QStringLiteral("A"));
    QVERIFY(near(s1.roles[0].position, Vec2(-1800, 750)));
    QVERIFY(near(s1.roles[1].position, Vec2(900, 0)));
    // After step 1 A dribbled to 34 and B moved to 47.
    const PlanTimeline::State &s2 = timeline.before(2);
    QVERIFY(near(s2.roles[0].position, f.regionCenter(34)));
    QVERIFY(near(s2.roles[1].position, f.regionCenter(47)));
    QCOMPARE(s2.ballCarrier, QStringLiteral("A"));
    // After step 2 the pass gave B the ball; after the shot nobody has it.
    QCOMPARE(timeline.before(3).ballCarrier, QStringLiteral("B"));
    QCOMPARE(timeline.after(3).ballCarrier, QString());
    QVERIFY(near(timeline.after(3).ball, PlanTimeline::goalTarget(f)));
    // The actions: four; the pass goes from 34 to 47; indices run over the plan.
    const auto &actions = timeline.actions();
    QCOMPARE(actions.size(), std::size_t(4));
    const PlanTimeline::ActionSpan &pass = actions[2];
    QCOMPARE(pass.kind, ActionKind::Pass);
    QCOMPARE(pass.step, 2);
    QCOMPARE(pass.action, 0);
    QCOMPARE(pass.index, 2);
    QVERIFY(near(pass.from, f.regionCenter(34)));
    QVERIFY(near(pass.to, f.regionCenter(47)));
    QVERIFY(near(actions[3].to, PlanTimeline::goalTarget(f)));
    QCOMPARE(timeline.actionRange(1), std::make_pair(0, 2));
    QCOMPARE(timeline.actionRange(3), std::make_pair(3, 4));
}

void TestPlanTimeline::regionsFollowConditionsAndActions()
{
    const Plan plan = renderfixtures::wingPass();
    const PlanTimeline timeline(plan, Field{});
    // Before step 1: the variant's regions; the nearest of them to where A is drawn.
    const PlanTimeline::State &s1 = timeline.before(1);
    QCOMPARE(s1.roles[0].regions, renderfixtures::regions("23 24 33"));
    QVERIFY(s1.roles[0].inPlay && s1.roles[1].inPlay);
    QVERIFY(renderfixtures::regions("23 24 33").contains(s1.roles[0].region));
    // After step 1's actions: {34} and {47}.
    QCOMPARE(timeline.after(1).roles[0].regions, RegionSet::single(34));
    QCOMPARE(timeline.after(1).roles[1].region, 47);
    // Step 3 starts with B's condition regions 47 48.
    QCOMPARE(timeline.before(3).roles[1].regions, renderfixtures::regions("47 48"));
}

void TestPlanTimeline::boundRobotsAndTargetRegions()
{
    const Plan plan = renderfixtures::wingPass();
    const Field f;
    Situation s;
    s.own = {{7, f.regionCenter(24), 0}, {9, f.regionCenter(46), 0}};
    s.ballCarrierId = 7;
    const Binding binding{{QStringLiteral("A"), 7}, {QStringLiteral("B"), 9}};
    const PlanTimeline timeline(plan, f, 0, &s, &binding);
    const PlanTimeline::State &s1 = timeline.before(1);
    QCOMPARE(s1.roles[0].robotId, 7);
    QCOMPARE(s1.roles[0].region, 24);
    QVERIFY(near(s1.roles[1].position, f.regionCenter(46)));
    // The target regions of docs/formats.md, "6. Simulated opponents": dribble to 34, move to 47,
    // the pass to where B stands then (47), the shot from B's region (47).
    const auto &a = timeline.actions();
    QCOMPARE(a[0].targetRegion, 34);
    QCOMPARE(a[1].targetRegion, 47);
    QCOMPARE(a[2].targetRegion, 47);
    QCOMPARE(a[3].targetRegion, 47);
    QCOMPARE(a[3].fromRegion, 47);
}

void TestPlanTimeline::interpolation()
{
    const Plan plan = renderfixtures::wingPass();
    const Field f;
    const PlanTimeline timeline(plan, f);
    const Vec2 a0 = *timeline.before(1).roles[0].position;
    // Step 1 has two actions: the dribble plays in [0, 0.5), the move in [0.5, 1).
    const PlanTimeline::State quarter = timeline.at(0.25);
    QVERIFY(near(quarter.roles[0].position, (a0 + f.regionCenter(34)) / 2));
    QVERIFY(near(quarter.roles[1].position, *timeline.before(1).roles[1].position));
    const PlanTimeline::State threeQuarters = timeline.at(0.75);
    QVERIFY(near(threeQuarters.roles[0].position, f.regionCenter(34)));
    // The pass in step 2: halfway the ball is between the two and nobody holds it.
    const PlanTimeline::State pass = timeline.at(1.5);
    QCOMPARE(pass.ballCarrier, QString());
    QVERIFY(pass.ball);
    QVERIFY(pass.ball->x() > f.regionCenter(34).x() && pass.ball->x() < f.regionCenter(47).x());
    // Whole steps and the ends are the boards themselves.
    QVERIFY(near(timeline.at(1.0).roles[0].position, f.regionCenter(34)));
    QCOMPARE(timeline.at(-1).ballCarrier, QStringLiteral("A"));
    QVERIFY(near(timeline.at(99).ball, PlanTimeline::goalTarget(f)));
}

void TestPlanTimeline::laterRoleIsNotInPlayUntilBound()
{
    Plan plan = renderfixtures::wingPass();
    // C joins in step 2.
    plan.steps[1].conditions.push_back(PlayerCondition{QStringLiteral("C"), RegionSet::single(58)});
    const PlanTimeline timeline(plan, Field{});
    const int c = timeline.roleIndex(QStringLiteral("C"));
    QCOMPARE(c, 2);
    QVERIFY(!timeline.before(1).roles[c].inPlay);
    // It is drawn where it will be needed, before it is bound.
    QCOMPARE(timeline.before(1).roles[c].region, 58);
    QVERIFY(timeline.before(2).roles[c].inPlay);
}

QTEST_GUILESS_MAIN(TestPlanTimeline)
#include "tst_plantimeline.moc"
