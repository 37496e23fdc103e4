// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/execution/executor.h"
#include "testplans.h"

#include <QTest>

using namespace sc;
using namespace sc::test;

class TestExecutor : public QObject
{
    Q_OBJECT
private slots:
    void advancesThroughEverySteps();
    void waitsForTheBallCarrier();
    void abortsWhenOthersAreNotReady();
    void violationsReportedWhenAsked();
    void failedAction();
    void goalScoredIsSuccess();
    void goalOpportunity();
    void noOpportunityWhenTheLaneIsBlocked();
    void noOpportunityBeforeASetPieceIsTaken();
    void stepBindsNewRole();
    void learnsLikeCoachLearn();
};

namespace {

const Field kField;

/// Own robots 1 (role A) and 2 (role B) at the given regions, the ball with
/// @p carrier, and opponents where asked.
Situation at(int regionA, int regionB, int carrier, std::vector<Vec2> opponents = {{4400, 2900}})
{
    Situation s;
    s.own = {robotIn(1, regionA), robotIn(2, regionB), robotIn(3, 71)};
    for (int i = 0; i < int(opponents.size()); ++i)
        s.opponents.push_back({i, opponents[i], 0});
    s.ballCarrierId = carrier;
    return s;
}

Executor start(Coach &coach, int plan, const Situation &s, GoalOpportunityRule rule = {})
{
    const auto plans = coach.applicable(coach.prepare(s));
    for (const ApplicablePlan &a : plans)
        if (a.plan == plan)
            return Executor(coach, a, rule);
    qFatal("plan %d is not applicable", plan);
}

/// Fig. 5's plan A with a pass line required before the pass.
Planbase careful()
{
    Planbase pb = paperFig5();
    pb.plans[0].steps[1].conditions.push_back(passLineFree("A", "B"));
    return pb;
}

} // namespace

void TestExecutor::advancesThroughEverySteps()
{
    Coach coach(paperFig5());
    Executor x = start(coach, 0, at(35, 38, 1));
    QCOMPARE(x.currentStep(), 1);
    QCOMPARE(x.feed(at(35, 38, 1)), Executor::Event::None);
    QCOMPARE(x.feed(at(45, 38, 1)), Executor::Event::Advanced); // A dribbled to 45
    QCOMPARE(x.currentStep(), 2);
    QCOMPARE(x.feed(at(45, 38, 2)), Executor::Event::Advanced); // B received the pass
    QCOMPARE(x.currentStep(), 3);
    QCOMPARE(x.feed(at(45, 38, 2)), Executor::Event::None); // the last step runs until completed()
    QCOMPARE(x.completed(), Executor::Event::Succeeded);
    QVERIFY(x.isFinished());
    QCOMPARE(*x.outcome(), Outcome::success());
    QCOMPARE(x.feed(at(45, 38, 2)), Executor::Event::None);
}

void TestExecutor::waitsForTheBallCarrier()
{
    Coach coach(careful());
    Executor x = start(coach, 0, at(35, 38, 1));
    // A is still on its way, and the pass line is blocked: nothing happens yet.
    const Vec2 mid = (kField.regionCenter(45) + kField.regionCenter(38)) / 2;
    QCOMPARE(x.feed(at(36, 38, 1, {mid})), Executor::Event::None);
    QCOMPARE(x.completed(), Executor::Event::None); // not the last step
    QVERIFY(!x.isFinished());
}

void TestExecutor::abortsWhenOthersAreNotReady()
{
    Coach coach(careful());
    Executor x = start(coach, 0, at(35, 38, 1));
    const Vec2 mid = (kField.regionCenter(45) + kField.regionCenter(38)) / 2;
    // A reached 45 with the ball, but the pass line to B is blocked: the ball
    // carrier does not wait.
    QCOMPARE(x.feed(at(45, 38, 1, {mid})), Executor::Event::Aborted);
    QCOMPARE(*x.outcome(), Outcome::aborted(1));
    QCOMPARE(coach.memory().record(QStringLiteral("dribble"), QStringLiteral("dribble")),
             (Record{1, 0}));
    QCOMPARE(coach.memory().record(QStringLiteral("standard"), QStringLiteral("A")),
             (Record{0, 1}));
}

void TestExecutor::violationsReportedWhenAsked()
{
    Coach coach(careful());
    Executor x = start(coach, 0, at(35, 38, 1));
    const Vec2 mid = (kField.regionCenter(45) + kField.regionCenter(38)) / 2;
    // The same violation as above, reported: the plan goes on, nothing is learnt.
    QCOMPARE(x.feed(coach.prepare(at(45, 38, 1, {mid})), Executor::Violations::Report),
             Executor::Event::Violated);
    QVERIFY(!x.isFinished());
    QCOMPARE(x.currentStep(), 1);
    QCOMPARE(coach.memory().record(QStringLiteral("standard"), QStringLiteral("A")),
             (Record{0, 0}));
    // The pass line clears: the step is entered as if nothing had happened.
    QCOMPARE(x.feed(coach.prepare(at(45, 38, 1)), Executor::Violations::Report),
             Executor::Event::Advanced);
    QCOMPARE(x.currentStep(), 2);
}

void TestExecutor::failedAction()
{
    Coach coach(paperFig5());
    Executor x = start(coach, 0, at(35, 38, 1));
    QCOMPARE(x.feed(at(45, 38, 1)), Executor::Event::Advanced);
    QCOMPARE(x.actionFailed(1), Executor::Event::Failed); // the pass was intercepted
    QCOMPARE(*x.outcome(), Outcome::failed(2, 1));
    QCOMPARE(coach.memory().record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{0, 1}));
    QCOMPARE(coach.memory().record(QStringLiteral("dribble"), QStringLiteral("dribble")),
             (Record{1, 0}));
}

void TestExecutor::goalScoredIsSuccess()
{
    Coach coach(paperFig5());
    Executor x = start(coach, 0, at(35, 38, 1));
    QCOMPARE(x.feed(at(45, 38, 1)), Executor::Event::Advanced);
    // A goal for us at step 2 of 3: a success, counted for every step.
    QCOMPARE(x.goalScored(), Executor::Event::Succeeded);
    QCOMPARE(*x.outcome(), Outcome::success());
    QCOMPARE(coach.memory().record(QStringLiteral("standard"), QStringLiteral("A")),
             (Record{1, 0}));
    QCOMPARE(coach.memory().record(QStringLiteral("goalshot"), QStringLiteral("goalshot")),
             (Record{1, 0}));
    QCOMPARE(x.goalScored(), Executor::Event::None); // once finished, nothing more
}

void TestExecutor::goalOpportunity()
{
    Coach coach(paperFig5());
    Executor x = start(coach, 0, at(35, 38, 1));
    // A dribbled on past 45 to region 39, 1.8 m from goal, and nobody is in
    // the way: take the chance instead of passing.
    const Vec2 keeper(4450, 0);
    QCOMPARE(x.feed(at(39, 28, 1, {keeper})), Executor::Event::GoalOpportunity);
    QCOMPARE(*x.outcome(), Outcome::goalOpportunity(1));
    QCOMPARE(coach.memory().record(QStringLiteral("dribble"), QStringLiteral("dribble")),
             (Record{1, 0}));
    QCOMPARE(coach.memory().record(QStringLiteral("pass"), QStringLiteral("pass")), Record{});
    QCOMPARE(coach.memory().record(QStringLiteral("standard"), QStringLiteral("A")),
             (Record{1, 0}));
}

void TestExecutor::noOpportunityWhenTheLaneIsBlocked()
{
    const Situation s = at(39, 28, 1);
    World w = Coach(paperFig5()).prepare(s);
    const GoalOpportunityRule rule;
    QVERIFY(rule.holds(w));
    // A wall of defenders across the goal mouth closes every lane.
    const Vec2 shooter = w.ownPositions[0];
    for (int i = -3; i <= 3; ++i)
        w.opponentPositions.push_back(shooter + Vec2(400, 120.0 * i));
    QVERIFY(!rule.holds(w));
    // Too far away: no chance either.
    World far = Coach(paperFig5()).prepare(at(35, 28, 1));
    QVERIFY(!rule.holds(far));
    GoalOpportunityRule off;
    off.enabled = false;
    QVERIFY(!off.holds(Coach(paperFig5()).prepare(s)));
}

void TestExecutor::noOpportunityBeforeASetPieceIsTaken()
{
    // The kicker of a free kick stands where the referee put the ball: only
    // in running play is a free lane a chance the plan made.
    Situation s = at(39, 28, 1);
    const GoalOpportunityRule rule;
    QVERIFY(rule.holds(Coach(paperFig5()).prepare(s)));
    for (GameState state :
         {GameState::DirectFreeOurs, GameState::KickoffOurs, GameState::PenaltyOurs}) {
        s.gameState = state;
        QVERIFY(!rule.holds(Coach(paperFig5()).prepare(s)));
    }
}

void TestExecutor::stepBindsNewRole()
{
    Planbase pb;
    pb.plans.push_back({QStringLiteral("late"),
                        {},
                        {Variant{{ballcarrier("A", "35")}}},
                        {Step{{}, {dribble("A", 45)}},
                         Step{{ballcarrier("A", "45"), player("C", "71")}, {pass("A", "C")}},
                         Step{{ballcarrier("C", "71")}, {goalshot("C")}}}});
    Coach coach(pb);
    Executor x = start(coach, 0, at(35, 38, 1));
    QCOMPARE(x.feed(at(45, 38, 1)), Executor::Event::Advanced);
    const Binding b = x.binding(coach.prepare(at(45, 38, 1)));
    QCOMPARE(b.value(QStringLiteral("C")), 3);
    QCOMPARE(x.feed(at(45, 38, 3)), Executor::Event::Advanced);
    QCOMPARE(x.currentStep(), 3);
}

void TestExecutor::learnsLikeCoachLearn()
{
    Coach viaExecutor(careful());
    Executor x = start(viaExecutor, 0, at(35, 38, 1));
    QCOMPARE(x.feed(at(45, 38, 1)), Executor::Event::Advanced);
    QCOMPARE(x.abort(), Executor::Event::Aborted);
    Coach direct(careful());
    direct.learn(0, *x.outcome());
    QCOMPARE(viaExecutor.memory(), direct.memory());
    QCOMPARE(*x.outcome(), Outcome::aborted(1));
}

QTEST_GUILESS_MAIN(TestExecutor)
#include "tst_executor.moc"
