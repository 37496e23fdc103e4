// SPDX-License-Identifier: GPL-3.0-or-later
// What the live Coach learns from a game: generated logs (sc-loggen's
// scenarios) played through ssl::Replay, clean and with vision noise. A
// frozen world teaches nothing; a plan played to a goal is one success, an
// intercepted pass one failure at the pass.
#include "scenario.h"

#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "ssl/replay.h"

#include <QTemporaryDir>

#include <QTest>
#include <set>

using namespace sc;

namespace {

const QString kOffense = QStringLiteral(SC_SOURCE_DIR "/planbases/ssl-offense.planbase.xml");

/// One replay of a scenario: every decision and every end.
struct Played
{
    std::vector<ssl::LiveDecision> lines; ///< the decisions a timeline line is written for
    std::vector<PlayEnd> ends;
    std::vector<ssl::PlanCounts> counts;
    CoachMemory memory;
    int picks = 0;
    std::optional<double> firstPick;
    std::vector<int> steps; ///< of the plan under way, as they change
    Planbase planbase;
};

Played play(const QString &scenario, bool noise, std::uint64_t seed = 1)
{
    Played p;
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    loggen::ScenarioOptions options;
    options.seed = seed;
    if (noise)
        options.noise = loggen::VisionNoise::realistic();
    QString error;
    if (!loggen::writeScenario(scenario, log, options, &error))
        qFatal("%s", qPrintable(error));
    PlanbaseReadResult read = readPlanbaseFile(kOffense);
    if (!read.value)
        qFatal("cannot read the offense planbase");
    p.planbase = *read.value;
    Coach coach(std::move(*read.value));
    ssl::Replay replay(coach, ssl::TeamColor::Blue);
    if (!replay.open(log, &error))
        qFatal("%s", qPrintable(error));
    int lastPlan = -1;
    replay.run({}, [&](const ssl::Frame &f) {
        const ssl::LiveDecision &d = f.decision;
        if (p.lines.empty() || d.differsFrom(p.lines.back()))
            p.lines.push_back(d);
        if (d.ended)
            p.ends.push_back(*d.ended);
        if (d.plan >= 0 && (lastPlan < 0 || (p.steps.empty() || p.steps.back() != d.step)))
            p.steps.push_back(d.step);
        if (d.plan >= 0 && lastPlan < 0) {
            ++p.picks;
            if (!p.firstPick)
                p.firstPick = f.t;
        }
        lastPlan = d.plan;
        return true;
    });
    p.counts = replay.liveCoach().counts();
    p.memory = coach.memory();
    return p;
}

int learned(const Played &p)
{
    return int(
        std::count_if(p.ends.begin(), p.ends.end(), [](const PlayEnd &e) { return e.learned(); }));
}

int planIndex(const Played &p, const QString &name)
{
    for (int i = 0; i < int(p.planbase.plans.size()); ++i)
        if (p.planbase.plans[std::size_t(i)].name == name)
            return i;
    return -1;
}

} // namespace

class TestLiveOutcomes : public QObject
{
    Q_OBJECT
private slots:
    void frozenWorldTeachesNothing_data();
    void frozenWorldTeachesNothing();
    void planPlayedToAGoalIsOneSuccess_data();
    void planPlayedToAGoalIsOneSuccess();
    void interceptedPassIsOneFailureAtThePass_data();
    void interceptedPassIsOneFailureAtThePass();
    void passAimsAtTheReceiverAsItIs();
    void startupWaitsForACompleteWorld();
    void actionsFollowTheGeometry();
};

void TestLiveOutcomes::frozenWorldTeachesNothing_data()
{
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<bool>("noise");
    for (const char *s : {"frozen-chance", "frozen"})
        for (bool noise : {false, true})
            QTest::addRow("%s%s", s, noise ? ", noisy vision" : "")
                << QString::fromLatin1(s) << noise;
}

void TestLiveOutcomes::frozenWorldTeachesNothing()
{
    // 59 s of running play in which nothing moves: a plan is picked, given
    // its step timeout (10 s) and ended unlearned, then the next; a goal
    // chance that held at the pick is no opportunity the plan made.
    QFETCH(QString, scenario);
    QFETCH(bool, noise);
    const Played p = play(scenario, noise);
    QVERIFY(p.picks >= 1);
    QVERIFY2(p.picks <= 1 + 59 / 10, qPrintable(QString::number(p.picks)));
    QCOMPARE(learned(p), 0);
    QVERIFY(p.memory.tables().isEmpty());
    for (const PlayEnd &e : p.ends) {
        QCOMPARE(e.cause, PlayCause::Timeout);
        QCOMPARE(e.notLearned, PlayEnd::NotLearned::NothingMoved);
    }
    for (const ssl::LiveDecision &d : p.lines)
        QVERIFY(!d.shoot);
}

void TestLiveOutcomes::planPlayedToAGoalIsOneSuccess_data()
{
    QTest::addColumn<bool>("noise");
    QTest::addColumn<std::uint64_t>("seed");
    QTest::newRow("clean") << false << std::uint64_t(1);
    for (std::uint64_t seed : {1, 2, 3})
        QTest::addRow("noisy vision, seed %llu", static_cast<unsigned long long>(seed))
            << true << seed;
}

void TestLiveOutcomes::planPlayedToAGoalIsOneSuccess()
{
    // left-underlap: the runner arrives after 1.5 s, the pass is received,
    // the shot scores. One pick, its three steps in order, one success.
    QFETCH(bool, noise);
    QFETCH(std::uint64_t, seed);
    const Played p = play(QStringLiteral("scripted-goal"), noise, seed);
    const int plan = planIndex(p, QStringLiteral("left-underlap"));
    QVERIFY(plan >= 0);
    QCOMPARE(p.picks, 1);
    QCOMPARE(p.steps, (std::vector<int>{1, 2, 3}));
    QCOMPARE(p.ends.size(), std::size_t(1));
    const PlayEnd &e = p.ends.front();
    QCOMPARE(e.plan, plan);
    QCOMPARE(e.cause, PlayCause::Goal);
    QCOMPARE(e.outcome, Outcome::success());
    QVERIFY(e.learned());
    QCOMPARE(p.counts[std::size_t(plan)].succeeded, 1);
    QCOMPARE(p.memory.record(QStringLiteral("standard"), QStringLiteral("left-underlap")),
             (Record{1, 0}));
    QCOMPARE(p.memory.record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{1, 0}));
    QCOMPARE(p.memory.record(QStringLiteral("goalshot"), QStringLiteral("goalshot")),
             (Record{1, 0}));
}

void TestLiveOutcomes::interceptedPassIsOneFailureAtThePass_data()
{
    planPlayedToAGoalIsOneSuccess_data();
}

void TestLiveOutcomes::interceptedPassIsOneFailureAtThePass()
{
    QFETCH(bool, noise);
    QFETCH(std::uint64_t, seed);
    const Played p = play(QStringLiteral("scripted-intercept"), noise, seed);
    const int plan = planIndex(p, QStringLiteral("left-underlap"));
    QCOMPARE(p.picks, 1);
    QCOMPARE(p.ends.size(), std::size_t(1));
    const PlayEnd &e = p.ends.front();
    QCOMPARE(e.plan, plan);
    QCOMPARE(e.cause, PlayCause::Intercepted);
    // Step 2's action 1 is the pass.
    QCOMPARE(e.outcome, Outcome::failed(2, 1));
    QVERIFY(e.learned());
    QCOMPARE(p.memory.record(QStringLiteral("standard"), QStringLiteral("left-underlap")),
             (Record{0, 1}));
    QCOMPARE(p.memory.record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{0, 1}));
}

void TestLiveOutcomes::passAimsAtTheReceiverAsItIs()
{
    // While the runner moves, the pass of the step under way aims at where
    // the runner stands on each frame, not at the region the plan drew.
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    QString error;
    QVERIFY(loggen::writeScenario(QStringLiteral("scripted-goal"), log, {}, &error));
    PlanbaseReadResult read = readPlanbaseFile(kOffense);
    QVERIFY(read.value);
    Coach coach(std::move(*read.value));
    ssl::Replay replay(coach, ssl::TeamColor::Blue);
    QVERIFY(replay.open(log, &error));
    const int runner = loggen::passScript().runner;
    int aimed = 0;
    int missed = 0;
    std::set<std::pair<long, long>> targets;
    replay.run({}, [&](const ssl::Frame &f) {
        const ssl::LiveDecision &d = f.decision;
        for (const ssl::PlannedAction &a : d.actions) {
            if (a.kind != ActionKind::Pass || !a.target)
                continue;
            const int i = f.situation.indexOfOwn(runner);
            if (i < 0)
                continue;
            const Vec2 at = f.situation.own[std::size_t(i)].position;
            if ((*a.target - at).norm() > 1e-9)
                ++missed;
            ++aimed;
            targets.insert({std::lround(a.target->x()), std::lround(a.target->y())});
        }
        return true;
    });
    QCOMPARE(missed, 0);
    QVERIFY2(aimed > 30, qPrintable(QString::number(aimed))); // the 1.3 s before the pass
    QVERIFY(targets.size() > 1); // the runner moved and the aim with it
}

void TestLiveOutcomes::startupWaitsForACompleteWorld()
{
    // Cameras 2 and 3 report from 0.5 s on, the Division A geometry comes at
    // 1.0 s: before then the Coach decides nothing (it would have picked a
    // plan on half the robots, read on the planbase's Division B grid).
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    QString error;
    QVERIFY(loggen::writeScenario(QStringLiteral("startup"), log, {}, &error));
    PlanbaseReadResult read = readPlanbaseFile(kOffense);
    QVERIFY(read.value);
    Coach coach(std::move(*read.value));
    ssl::Replay replay(coach, ssl::TeamColor::Blue);
    QVERIFY(replay.open(log, &error));
    std::optional<double> firstApplicable, firstPick, complete;
    QString picked;
    replay.run({}, [&](const ssl::Frame &f) {
        const ssl::LiveDecision &d = f.decision;
        if (!complete && !d.waiting)
            complete = f.t;
        if (!firstApplicable && !d.applicable.empty())
            firstApplicable = f.t;
        if (!firstPick && d.plan >= 0) {
            firstPick = f.t;
            picked = coach.planbase().plans[std::size_t(d.plan)].name;
        }
        return true;
    });
    QVERIFY(complete && firstApplicable && firstPick);
    QVERIFY2(*complete >= 1.0 - 1e-9, qPrintable(QString::number(*complete)));
    QVERIFY(*firstApplicable >= *complete);
    QCOMPARE(picked, QStringLiteral("dribble-and-shoot-left-centre"));
    QCOMPARE(replay.world().field()->length, loggen::divisionA().length);
}

void TestLiveOutcomes::actionsFollowTheGeometry()
{
    // A plan picked on Division B; then the geometry says Division A: the
    // dribble's target is region 39's centre on the new field.
    auto situation =
        readSituationFile(QStringLiteral(SC_TEST_DATA_DIR "/ssl/frozen-chance.situation.xml"));
    QVERIFY(situation.value);
    PlanbaseReadResult read = readPlanbaseFile(kOffense);
    QVERIFY(read.value);
    Coach coach(std::move(*read.value));
    ssl::LiveCoach live(coach, ssl::TeamColor::Blue);
    ssl::RefereeState forceStart;
    forceStart.command = 3;
    Situation s = *situation.value;
    s.field = Field{};
    const ssl::LiveDecision &first = live.update(0, s, forceStart);
    QCOMPARE(coach.planbase().plans[std::size_t(first.plan)].name,
             QStringLiteral("dribble-and-shoot-left-centre"));
    QCOMPARE(first.actions.size(), std::size_t(1));
    QCOMPARE(*first.actions[0].target, Field{}.regionCenter(39));
    s.field = loggen::divisionA();
    const ssl::LiveDecision &after = live.update(0.1, s, forceStart);
    QCOMPARE(after.plan, first.plan);
    QCOMPARE(*after.actions[0].target, loggen::divisionA().regionCenter(39));
}

QTEST_GUILESS_MAIN(TestLiveOutcomes)
#include "tst_liveoutcomes.moc"
