// SPDX-License-Identifier: GPL-3.0-or-later
// PlanRun: a plan under way ends by what is seen to happen, each cause on
// frames scripted here, and nothing is learned from a world that did not
// change.
#include "engine/execution/planrun.h"
#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "testplans.h"

#include <QDir>
#include <QTest>

using namespace sc;
using namespace sc::test;

namespace {

const Field kField;
constexpr double kFrame = 1.0 / 60;

/// The world of one frame: own robots 1 (A), 2 (B) and 3, the ball, opponents.
struct Scene
{
    Vec2 a = kField.regionCenter(35);
    Vec2 b = kField.regionCenter(38);
    Vec2 third = kField.regionCenter(71);
    std::optional<Vec2> ball = a + Vec2(100, 0);
    std::vector<Vec2> opponents{{4400, 2900}};

    Situation situation() const
    {
        Situation s;
        s.own = {robotAt(1, a.x(), a.y()), robotAt(2, b.x(), b.y()),
                 robotAt(3, third.x(), third.y())};
        for (int i = 0; i < int(opponents.size()); ++i)
            s.opponents.push_back({i, opponents[std::size_t(i)], 0});
        s.ball = ball;
        return s;
    }
};

/// Plays @p plan from @p start; @p script moves the scene frame by frame
/// (it gets the time) until the plan ends or @p seconds pass.
struct Run
{
    Coach &coach;
    std::unique_ptr<PlanRun> run;
    double t = 0;

    Run(Coach &c, int plan, const Scene &start, PlayOptions options = {}) : coach(c)
    {
        const Situation s = start.situation();
        const World w = coach.prepare(s);
        for (const ApplicablePlan &a : coach.applicable(w))
            if (a.plan == plan)
                run = std::make_unique<PlanRun>(coach, a, 0, s, w, options);
        if (!run)
            qFatal("plan %d is not applicable", plan);
    }

    std::optional<PlayEnd> until(double seconds, const std::function<void(double, Scene &)> &script,
                                 Scene scene)
    {
        while (t < seconds) {
            t += kFrame;
            script(t, scene);
            const Situation s = scene.situation();
            if (auto end = run->update(t, s, coach.prepare(s)))
                return end;
        }
        return std::nullopt;
    }
};

/// The ball from @p from to @p to at @p speed (mm/s) from @p at on, then still.
Vec2 rolled(const Vec2 &from, const Vec2 &to, double speed, double at, double t)
{
    const double length = (to - from).norm();
    const double s = std::clamp((t - at) * speed, 0.0, length);
    return from + (to - from) * (s / length);
}

/// Fig. 5's plan B (pass A -> B, then B shoots) and plan A's variant.
Planbase passAndShoot()
{
    return paperFig5();
}

/// A's ball stays in 35 while B runs from 38 to 28, then A passes to B in
/// 28: step 2's ball-carrier condition holds from the first frame.
Planbase underlap()
{
    const Variant v{{ballcarrier("A", "35"), player("B", "38")}};
    Plan p{QStringLiteral("underlap"), {}, {v}, {}};
    p.steps.push_back({{}, {move("B", 28)}});
    p.steps.push_back({{ballcarrier("A", "35"), player("B", "28")}, {pass("A", "B")}});
    p.steps.push_back({{ballcarrier("B", "28")}, {goalshot("B")}});
    Plan run{QStringLiteral("run"), {}, {v}, {}};
    run.steps.push_back({{}, {move("B", 28)}});
    return {QStringLiteral("underlap"), {}, std::nullopt, {p, run}};
}

/// A near the goal with the ball, dribbling to 39: no goalshot of its own.
Planbase nearGoal()
{
    const Variant v{{ballcarrier("A", "38"), player("B", "18")}};
    Plan p{QStringLiteral("near-goal"), {}, {v}, {}};
    p.steps.push_back({{}, {dribble("A", 39)}});
    p.steps.push_back({{ballcarrier("A", "39")}, {pass("A", "B")}});
    return {QStringLiteral("near"), {}, std::nullopt, {p}};
}

} // namespace

class TestPlanRun : public QObject
{
    Q_OBJECT
private slots:
    void passReceivedThenGoal();
    void passIntercepted();
    void passDeflectedByATouch();
    void shotSavedAndMissed();
    void ballOutAndLostToATeammate();
    void ballFlyingPastARobotIsNobodys();
    void frozenWorldLearnsNothing();
    void endOnTheFirstFrameLearnsNothing();
    void violationWaitsForTheStepsTime();
    void fixedViolationTimeout();
    void lastStepOfMovesCompletes();
    void opportunityThatArisesOrdersAShot();
    void opportunityThatHeldAtThePickIsNone();
    void bundledPlansDoNotEndOnAStillWorld();
};

void TestPlanRun::passReceivedThenGoal()
{
    Coach coach(passAndShoot());
    const Scene start;
    Run r(coach, 1, start);
    const Vec2 atB = start.b + Vec2(100, 0);
    const auto end = r.until(
        6,
        [&](double t, Scene &s) {
            s.ball = t < 2 ? rolled(start.a + Vec2(100, 0), atB, 2500, 0.2, t)
                           : rolled(atB, Vec2(4600, 0), 5000, 2.0, t);
        },
        start);
    QVERIFY(end);
    QCOMPARE(end->cause, PlayCause::Goal);
    QCOMPARE(end->outcome, Outcome::success());
    QVERIFY(end->learned());
    QCOMPARE(r.run->step(), 2); // the pass reached B, who shot
    r.run->learn(*end);
    QCOMPARE(coach.memory().record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{1, 0}));
}

void TestPlanRun::passIntercepted()
{
    // A defender steps into the lane as the pass is played and stops it.
    Coach coach(passAndShoot());
    Scene start;
    const Vec2 midway = (start.a + start.b) / 2 + Vec2(0, 150);
    start.opponents.push_back(midway + Vec2(0, 1000));
    Run r(coach, 1, start);
    const auto end = r.until(
        6,
        [&](double t, Scene &s) {
            s.opponents.back() = rolled(midway + Vec2(0, 1000), midway, 3000, 0, t);
            s.ball = rolled(start.a + Vec2(100, 0), midway - Vec2(100, 0), 2500, 0.2, t);
        },
        start);
    QVERIFY(end);
    QCOMPARE(end->cause, PlayCause::Intercepted);
    QCOMPARE(end->outcome, Outcome::failed(1, 1));
    QVERIFY(end->learned());
}

void TestPlanRun::passDeflectedByATouch()
{
    // The ball flies past a defender, which vision takes for nobody's; a
    // world that saw the defender's contact reports it, and the pass is lost.
    Coach coach(passAndShoot());
    for (const bool reported : {false, true}) {
        Scene start;
        const Vec2 midway = (start.a + start.b) / 2;
        start.opponents.push_back(midway + Vec2(0, 1150)); // off the pass line at the pick
        Run r(coach, 1, start);
        const auto end = r.until(
            1.5,
            [&](double t, Scene &s) {
                s.opponents.back() = midway + Vec2(0, 130); // steps in, the ball brushes it
                s.ball = rolled(start.a + Vec2(100, 0), start.b - Vec2(300, 0), 4000, 0.2, t);
                if (reported && (*s.ball - midway).norm() < 50)
                    r.run->touched({BallWatcher::Holder::Team::Opponent, 0});
            },
            start);
        QCOMPARE(end.has_value(), reported);
        if (reported) {
            QCOMPARE(end->cause, PlayCause::Intercepted);
            QCOMPARE(end->outcome, Outcome::failed(1, 1));
        }
    }
}

void TestPlanRun::shotSavedAndMissed()
{
    Coach coach(passAndShoot());
    for (const bool saved : {true, false}) {
        Scene start;
        start.opponents.push_back({4300, 0}); // the keeper
        Run r(coach, 1, start);
        const Vec2 atB = start.b + Vec2(100, 0);
        const Vec2 aim = saved ? Vec2(4200, 0) : Vec2(4700, 900);
        const auto end = r.until(
            6,
            [&](double t, Scene &s) {
                s.ball = t < 2 ? rolled(start.a + Vec2(100, 0), atB, 2500, 0.2, t)
                               : rolled(atB, aim, 5000, 2.0, t);
            },
            start);
        QVERIFY(end);
        QCOMPARE(end->cause, saved ? PlayCause::Saved : PlayCause::Missed);
        QCOMPARE(end->outcome, Outcome::failed(2, 1));
    }
}

void TestPlanRun::ballOutAndLostToATeammate()
{
    Coach coach(passAndShoot());
    const Scene start;
    for (const bool out : {true, false}) {
        Run r(coach, 1, start);
        const Vec2 to = out ? Vec2(start.a.x(), 3200) : start.third + Vec2(100, 0);
        const auto end = r.until(
            8,
            [&](double t, Scene &s) { s.ball = rolled(start.a + Vec2(100, 0), to, 2500, 0.2, t); },
            start);
        QVERIFY(end);
        QCOMPARE(end->cause, out ? PlayCause::Out : PlayCause::Lost);
        QCOMPARE(end->outcome, Outcome::failed(1, 1));
    }
}

void TestPlanRun::ballFlyingPastARobotIsNobodys()
{
    // A pass that passes 150 mm from an opponent at 4 m/s is not intercepted.
    Coach coach(passAndShoot());
    Scene start;
    const Vec2 midway = (start.a + start.b) / 2 + Vec2(0, 150);
    start.opponents.push_back(midway + Vec2(0, 1000));
    Run r(coach, 1, start);
    const Vec2 atB = start.b + Vec2(100, 0);
    const auto end = r.until(
        1.5,
        [&](double t, Scene &s) {
            s.opponents.back() = rolled(midway + Vec2(0, 1000), midway, 3000, 0, t);
            s.ball = rolled(start.a + Vec2(100, 0), atB, 4000, 0.5, t);
        },
        start);
    QVERIFY2(!end, end ? qPrintable(playCauseName(end->cause)) : "");
    QCOMPARE(r.run->step(), 2);
}

void TestPlanRun::frozenWorldLearnsNothing()
{
    Coach coach(passAndShoot());
    const Scene start;
    Run r(coach, 0, start);
    const auto end = r.until(
        12, [](double, Scene &) {}, start);
    QVERIFY(end);
    QCOMPARE(end->cause, PlayCause::Timeout);
    QCOMPARE(end->notLearned, PlayEnd::NotLearned::NothingMoved);
    QVERIFY(r.t > 10 && r.t < 10.1);
}

void TestPlanRun::endOnTheFirstFrameLearnsNothing()
{
    Coach coach(passAndShoot());
    const Scene start;
    Run r(coach, 1, start);
    const auto end = r.until(
        1, [](double, Scene &s) { s.ball = Vec2(0, 3500); }, start);
    QVERIFY(end);
    QCOMPARE(end->cause, PlayCause::Out);
    QCOMPARE(end->notLearned, PlayEnd::NotLearned::SameFrame);
    // And a referee stop is never an outcome.
    Run stopped(coach, 1, start);
    QCOMPARE(stopped.run->stop(PlayCause::Stopped).notLearned, PlayEnd::NotLearned::ByCause);
}

void TestPlanRun::violationWaitsForTheStepsTime()
{
    // The paper's Executor aborts on the first frame: A is already where
    // step 2 wants the ball, B is not yet in 28. The run gives B's move
    // its time (reaction + 750 mm at 1.5 m/s + slack = 2 s).
    Coach coach(underlap());
    const Scene start;
    Run arrives(coach, 0, start);
    const Vec2 to = kField.regionCenter(28);
    const auto none = arrives.until(
        1.9, [&](double t, Scene &s) { s.b = rolled(start.b, to, 600, 0.2, t); }, start);
    QVERIFY(!none);
    QCOMPARE(arrives.run->step(), 2);
    QCOMPARE(arrives.run->stepBudget() > 1, true); // the pass's time now

    Run never(coach, 0, start);
    QVERIFY(std::abs(never.run->stepBudget() - (1 + 0.5 + 750 / 1500.0)) < 1e-9);
    const auto end = never.until(
        5, [&](double t, Scene &s) { s.third = start.third + Vec2(std::min(t, 1.0) * 300, 0); },
        start);
    QVERIFY(end);
    QCOMPARE(end->cause, PlayCause::Violated);
    QCOMPARE(end->outcome, Outcome::aborted(1));
    QVERIFY(end->learned());
    QVERIFY2(never.t > 2.0 && never.t < 2.05, qPrintable(QString::number(never.t)));
}

void TestPlanRun::fixedViolationTimeout()
{
    Coach coach(underlap());
    PlayOptions options;
    options.violationTimeout = 0;
    Run r(coach, 0, Scene{}, options);
    const auto end = r.until(
        1, [](double, Scene &) {}, Scene{});
    QVERIFY(end);
    QCOMPARE(end->cause, PlayCause::Violated);
    QVERIFY(r.t < 1.5 * kFrame);
}

void TestPlanRun::lastStepOfMovesCompletes()
{
    Coach coach(underlap());
    const Scene start;
    Run r(coach, 1, start);
    const Vec2 to = kField.regionCenter(28);
    const auto end = r.until(
        5, [&](double t, Scene &s) { s.b = rolled(start.b, to, 1000, 0.2, t); }, start);
    QVERIFY(end);
    QCOMPARE(end->cause, PlayCause::Completed);
    QCOMPARE(end->outcome, Outcome::success());
    QVERIFY(r.t >= r.run->stepBudget());
}

void TestPlanRun::opportunityThatArisesOrdersAShot()
{
    // A defender stands in every shooting lane at the pick and steps away:
    // the chance arises during step 1, the Coach orders the shot, the goal
    // is a success that credits no step (step 1 never completed).
    Coach coach(nearGoal());
    Scene start;
    start.a = kField.regionCenter(38);
    start.b = kField.regionCenter(18);
    start.ball = start.a + Vec2(100, 0);
    start.opponents = {{start.a.x() + 400, start.a.y()}};
    Run r(coach, 0, start);
    QVERIFY(!r.run->isShooting());
    bool ordered = false;
    const auto end = r.until(
        4,
        [&](double t, Scene &s) {
            if (t > 0.3)
                s.opponents = {{start.a.x() + 400, start.a.y() + 1500}};
            ordered = ordered || r.run->isShooting();
            if (t > 1.0)
                s.ball = rolled(start.a + Vec2(100, 0), Vec2(4700, 0), 5000, 1.0, t);
        },
        start);
    QVERIFY(ordered);
    QVERIFY(end);
    QCOMPARE(end->cause, PlayCause::Goal);
    QCOMPARE(end->outcome, Outcome::goalOpportunity(0));
}

void TestPlanRun::opportunityThatHeldAtThePickIsNone()
{
    Coach coach(nearGoal());
    Scene start;
    start.a = kField.regionCenter(38);
    start.b = kField.regionCenter(18);
    start.ball = start.a + Vec2(100, 0);
    Run r(coach, 0, start);
    QVERIFY(!r.run->isShooting());
    QVERIFY(!r.until(
        2, [](double, Scene &) {}, start));
    QVERIFY(!r.run->isShooting());
}

void TestPlanRun::bundledPlansDoNotEndOnAStillWorld()
{
    // Every plan applicable in a bundled situation, the world held still
    // for a second: none ends (7 of them aborted on their first frame).
    const QString dir = QStringLiteral(SC_SOURCE_DIR "/planbases/");
    PlanbaseReadResult read = readPlanbaseFile(dir + QStringLiteral("ssl-offense.planbase.xml"));
    QVERIFY(read.value);
    Coach coach(std::move(*read.value));
    int played = 0;
    for (const QString &file :
         QDir(dir + QStringLiteral("situations")).entryList({QStringLiteral("*.situation.xml")})) {
        const auto situation = readSituationFile(dir + QStringLiteral("situations/") + file);
        QVERIFY(situation.value);
        const Situation &s = *situation.value;
        const World w = coach.prepare(s);
        for (const ApplicablePlan &a : coach.applicable(w)) {
            PlanRun run(coach, a, 0, s, w, {});
            for (double t = kFrame; t < 1; t += kFrame) {
                const auto end = run.update(t, s, w);
                QVERIFY2(!end, qPrintable(QStringLiteral("%1: %2 ended: %3")
                                              .arg(file, coach.planbase().plans[a.plan].name,
                                                   playCauseName(end->cause))));
            }
            ++played;
        }
    }
    QVERIFY(played >= 7);
}

QTEST_GUILESS_MAIN(TestPlanRun)
#include "tst_planrun.moc"
