// SPDX-License-Identifier: GPL-3.0-or-later
// The scenario logs of sc-loggen read back through the log reader and the
// world model: lengths, what moves when, the plan's step conditions at the
// scripted moments, the referee, the startup's partial world and the noise.
#include "scenario.h"
#include "scenariowriter.h"

#include "engine/applicability/consistency.h"
#include "engine/io/planbasereader.h"
#include "engine/selection/coach.h"
#include "ssl/logreader.h"
#include "ssl/worldmodel.h"

#include "ssl_vision_wrapper.pb.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <map>

using namespace sc;
using namespace sc::ssl;
using namespace sc::loggen;

namespace {

/// One merged frame as the Coach would see it.
struct Sample
{
    double t = 0; ///< capture time since the first frame, s
    Situation situation;
    int command = -1;
    std::uint32_t blueScore = 0;
    std::uint32_t yellowScore = 0;
    bool geometry = false; ///< a geometry packet has come
};

struct Log
{
    std::vector<Sample> samples;
    std::vector<LogRecord> vision; ///< the raw detection records
};

Log readBack(const QString &path)
{
    Log log;
    LogReader reader;
    QString error;
    if (!reader.open(path, &error))
        return log;
    WorldModel world(TeamColor::Blue);
    LogRecord r;
    std::optional<double> first;
    while (reader.next(r)) {
        WorldModel::Input in = WorldModel::Input::Nothing;
        if (r.type == std::int32_t(LogMessageType::Vision2014)) {
            log.vision.push_back(r);
            in = world.feedVision(r.payload);
        } else if (r.type == std::int32_t(LogMessageType::Referee2013)) {
            in = world.feedReferee(r.payload);
        }
        if (in != WorldModel::Input::NewFrame)
            continue;
        const double capture = world.vision().frame().tCapture;
        if (!first)
            first = capture;
        Sample s{capture - *first, world.situation()};
        if (const auto &ref = world.referee()) {
            s.command = ref->command;
            s.blueScore = ref->blue.score;
            s.yellowScore = ref->yellow.score;
        }
        s.geometry = world.vision().field().has_value();
        // While the merger learns the cameras it closes a capture early (one
        // camera's alone), then again complete: keep the complete one.
        if (!log.samples.empty() && log.samples.back().t == s.t)
            log.samples.back() = std::move(s);
        else
            log.samples.push_back(std::move(s));
    }
    return log;
}

const Robot *robot(const std::vector<Robot> &robots, int id)
{
    for (const Robot &r : robots)
        if (r.id == id)
            return &r;
    return nullptr;
}

/// The first sample at or after @p t.
const Sample &at(const Log &log, double t)
{
    for (const Sample &s : log.samples)
        if (s.t >= t - 1e-6)
            return s;
    return log.samples.back();
}

/// Robots (both teams) within @p mm of the ball.
int robotsNearBall(const Situation &s, double mm)
{
    int n = 0;
    for (const auto *team : {&s.own, &s.opponents})
        for (const Robot &r : *team)
            n += (r.position - *s.ball).norm() <= mm;
    return n;
}

Coach offense()
{
    PlanbaseReadResult read =
        readPlanbaseFile(QStringLiteral(SC_SOURCE_DIR "/planbases/ssl-offense.planbase.xml"));
    return Coach(std::move(*read.value));
}

int planIndex(const Coach &coach, const QString &name)
{
    for (std::size_t i = 0; i < coach.planbase().plans.size(); ++i)
        if (coach.planbase().plans[i].name == name)
            return int(i);
    return -1;
}

QStringList applicableNames(const Coach &coach, const Situation &s)
{
    QStringList names;
    for (const ApplicablePlan &a : coach.applicable(coach.prepare(s)))
        names << coach.planbase().plans[std::size_t(a.plan)].name;
    return names;
}

/// Whether step @p step (0-based) of @p plan holds in @p s with the roles
/// bound as @p roles says (robot ids per role).
bool stepHolds(const Coach &coach, int plan, int step, const Situation &s,
               const std::map<QString, int> &roles)
{
    const CompiledPlan &compiled = coach.compiled(plan);
    std::vector<int> robotOfRole(compiled.roles.size(), -1);
    for (const auto &[role, id] : roles)
        robotOfRole[std::size_t(compiled.roleIndex(role))] = s.indexOfOwn(id);
    return ConsistencyChecker().check(compiled.steps[std::size_t(step)], coach.prepare(s),
                                      robotOfRole);
}

} // namespace

class TestLoggen : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(mDir.isValid()); }
    void lengths_data();
    void lengths();
    void frozenWorldsStandStill_data();
    void frozenWorldsStandStill();
    void frozenChanceHasAFreeShot();
    void scriptedGoalPlaysTheUnderlap();
    void scriptedGoalScores();
    void scriptedInterceptLosesTheBall();
    void startupSeesHalfThenAll();
    void noiseStatistics();
    void sameSeedSameBytes();

private:
    QString write(const QString &name, const ScenarioOptions &options = {})
    {
        const QString path =
            mDir.filePath(name + QString::number(mCount++) + QStringLiteral(".log"));
        QString error;
        if (!writeScenario(name, path, options, &error))
            qWarning("%s", qPrintable(error));
        return path;
    }

    QTemporaryDir mDir;
    int mCount = 0;
};

void TestLoggen::lengths_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("cameras");
    for (const QString &name : scenarioNames())
        for (int cameras : {1, 2, 4})
            QTest::addRow("%s %d", qPrintable(name), cameras) << name << cameras;
}

void TestLoggen::lengths()
{
    QFETCH(QString, name);
    QFETCH(int, cameras);
    ScenarioOptions o;
    o.cameras = cameras;
    const Log log = readBack(write(name, o));
    const double seconds = scenarioSeconds(name);
    QVERIFY(seconds > 0);
    const auto frames = double(std::llround(seconds * 60));
    QCOMPARE(double(log.samples.size()), frames);
    QVERIFY(std::abs(log.samples.back().t - (frames - 1) / 60) < 1e-3);
    o.seconds = 2.5;
    QVERIFY(std::abs(readBack(write(name, o)).samples.back().t - 149.0 / 60) < 1e-3);
}

void TestLoggen::frozenWorldsStandStill_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QStringList>("plans");
    QTest::newRow("frozen-chance") << QStringLiteral("frozen-chance")
                                   << QStringList{QStringLiteral("dribble-and-shoot-left-centre")};
    QTest::newRow("frozen") << QStringLiteral("frozen")
                            << QStringList{QStringLiteral("third-man-run-left")};
}

void TestLoggen::frozenWorldsStandStill()
{
    QFETCH(QString, name);
    QFETCH(QStringList, plans);
    const Log log = readBack(write(name));
    const Situation &still = at(log, 0.1).situation;
    QCOMPARE(still.own.size(), std::size_t(6));
    QCOMPARE(still.opponents.size(), std::size_t(6));
    QCOMPARE(still.own[std::size_t(still.ballCarrierIndex())].id, 5);
    QCOMPARE((*still.ball - robot(still.own, 5)->position).norm(), 100.0);
    for (const Sample &s : log.samples) {
        if (s.t < 0.1)
            continue;
        QCOMPARE(s.situation.own, still.own);
        QCOMPARE(s.situation.opponents, still.opponents);
        QCOMPARE(*s.situation.ball, *still.ball);
        QCOMPARE(s.command, s.t < 1 - 1e-6 ? 1 : 3); // STOP, then FORCE_START
        QVERIFY(s.geometry);
    }
    const Coach coach = offense();
    QCOMPARE(applicableNames(coach, still), plans);
}

void TestLoggen::frozenChanceHasAFreeShot()
{
    const Situation s = at(readBack(write(QStringLiteral("frozen-chance"))), 1.5).situation;
    const Vec2 goal = Field().opponentGoal();
    QVERIFY((*s.ball - goal).norm() < 3000);
    for (const Robot &r : s.opponents)
        QVERIFY(squaredDistanceToSegment(r.position, *s.ball, goal) > 200.0 * 200.0);
    for (const Robot &r : s.own)
        if (r.id != 5)
            QVERIFY(squaredDistanceToSegment(r.position, *s.ball, goal) > 200.0 * 200.0);
}

void TestLoggen::scriptedGoalPlaysTheUnderlap()
{
    const PassScript p = passScript();
    const Log log = readBack(write(QStringLiteral("scripted-goal")));
    const Coach coach = offense();
    const int plan = planIndex(coach, QStringLiteral("left-underlap"));
    QVERIFY(plan >= 0);
    // At the start the plan applies with A = the passer, B = the runner, and only so.
    const Situation &start = log.samples.front().situation;
    int bindings = 0;
    for (const ApplicablePlan &a : coach.applicable(coach.prepare(start))) {
        if (a.plan != plan)
            continue;
        ++bindings;
        const CompiledPlan &c = coach.compiled(plan);
        auto id = [&](const char *role) {
            return start
                .own[std::size_t(
                    a.robotOfRole[std::size_t(c.roleIndex(QString::fromLatin1(role)))])]
                .id;
        };
        QCOMPARE(id("A"), p.passer);
        QCOMPARE(id("B"), p.runner);
    }
    QCOMPARE(bindings, 1);
    const std::map<QString, int> roles{{QStringLiteral("A"), p.passer},
                                       {QStringLiteral("B"), p.runner}};
    // Step 2 (A on the ball in 7/8/17/18, B in 28, the pass line free) from
    // the moment the runner enters region 28 until the pass.
    QVERIFY(!stepHolds(coach, plan, 1, at(log, p.runnerEntersRegion - 0.05).situation, roles));
    QVERIFY(stepHolds(coach, plan, 1, at(log, p.runnerEntersRegion + 0.05).situation, roles));
    QVERIFY(stepHolds(coach, plan, 1, at(log, p.runnerArrives).situation, roles));
    QVERIFY(stepHolds(coach, plan, 1, at(log, p.passAt).situation, roles));
    QVERIFY(!stepHolds(coach, plan, 1, at(log, p.passAt + 0.1).situation, roles));
    // Step 3 (B on the ball in 28) from the reception until the shot.
    QVERIFY(!stepHolds(coach, plan, 2, at(log, p.passAt + 0.1).situation, roles));
    QVERIFY(stepHolds(coach, plan, 2, at(log, p.passArrives).situation, roles));
    QVERIFY(stepHolds(coach, plan, 2, at(log, p.turnEnds).situation, roles));
    QVERIFY(stepHolds(coach, plan, 2, at(log, p.shotAt).situation, roles));
    QVERIFY(!stepHolds(coach, plan, 2, at(log, p.shotAt + 0.1).situation, roles));

    // The runner arrives at 1.5 s, one frame either way, never faster than 2 m/s.
    double arrived = -1;
    for (std::size_t i = 1; i < log.samples.size(); ++i) {
        const Sample &a = log.samples[i - 1];
        const Sample &b = log.samples[i];
        const Vec2 from = robot(a.situation.own, p.runner)->position;
        const Vec2 to = robot(b.situation.own, p.runner)->position;
        QVERIFY((to - from).norm() / (b.t - a.t) <= 2000);
        if (arrived < 0 && (to - p.runnerTo).norm() < 0.1)
            arrived = b.t;
    }
    QVERIFY(std::abs(arrived - p.runnerArrives) <= 1.0 / 60 + 1e-6);
}

void TestLoggen::scriptedGoalScores()
{
    const PassScript p = passScript();
    const Log log = readBack(write(QStringLiteral("scripted-goal")));
    auto carrier = [](const Situation &s) {
        const int i = s.ballCarrierIndex();
        return i < 0 ? -1 : s.own[std::size_t(i)].id;
    };
    // The ball leaves the passer, flies free of every robot, reaches the runner.
    QCOMPARE(carrier(at(log, p.passAt - 0.01).situation), p.passer);
    bool free = false;
    for (const Sample &s : log.samples)
        if (s.t > p.passAt && s.t < p.passArrives)
            free = free || robotsNearBall(s.situation, 200) == 0;
    QVERIFY(free);
    const Situation &received = at(log, p.passArrives).situation;
    QCOMPARE(carrier(received), p.runner);
    QVERIFY(std::abs((*received.ball - p.runnerTo).norm() - 100) < 1e-3);
    const Situation &mid0 = at(log, p.passAt + 0.1).situation;
    const Situation &mid1 = at(log, p.passAt + 0.2).situation;
    QVERIFY(std::abs((*mid1.ball - *mid0.ball).norm() / 0.1 - p.passSpeed) < 20);

    // The ball crosses the goal line between the posts; the score follows 0.2 s later.
    double crossed = -1;
    for (std::size_t i = 1; i < log.samples.size() && crossed < 0; ++i) {
        const Vec2 a = *log.samples[i - 1].situation.ball;
        const Vec2 b = *log.samples[i].situation.ball;
        if (a.x() <= 4500 && b.x() > 4500) {
            const double y = a.y() + (4500 - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
            QVERIFY(std::abs(y) < Field().goalWidth / 2 - 50);
            crossed = log.samples[i].t;
            QVERIFY(robotsNearBall(log.samples[i].situation, 200) == 0);
        }
    }
    QVERIFY(std::abs(crossed - p.shotCrosses) <= 1.0 / 60 + 1e-6);
    double scored = -1;
    for (const Sample &s : log.samples) {
        QCOMPARE(s.yellowScore, 0u);
        QCOMPARE(s.command, s.blueScore == 0 ? 3 : 1);
        if (scored < 0 && s.blueScore == 1)
            scored = s.t;
    }
    QVERIFY(scored >= crossed + 0.2 - 1.0 / 60 && scored <= crossed + 0.2 + 1.0 / 60);
    QVERIFY(log.samples.back().t - scored >= 2 - 1.0 / 60 - 1e-6);
}

void TestLoggen::scriptedInterceptLosesTheBall()
{
    const PassScript p = passScript();
    const Log goal = readBack(write(QStringLiteral("scripted-goal")));
    const Log log = readBack(write(QStringLiteral("scripted-intercept")));
    QCOMPARE(log.samples.front().situation, goal.samples.front().situation);
    QCOMPARE(at(log, p.interceptorMoves).situation, at(goal, p.interceptorMoves).situation);
    for (const Sample &s : log.samples) {
        QVERIFY(s.situation.ballCarrierIndex() < 0 ||
                s.situation.own[std::size_t(s.situation.ballCarrierIndex())].id == p.passer);
        QCOMPARE(s.blueScore, 0u);
        QCOMPARE(s.command, s.t < p.interceptStop - 1e-6 ? 3 : 1);
    }
    for (double t : {p.intercepted, p.dribbleStarts, p.interceptStop, log.samples.back().t}) {
        const Situation &s = at(log, t).situation;
        const Vec2 taker = robot(s.opponents, p.interceptor)->position;
        QVERIFY((*s.ball - taker).norm() < 200);
        QCOMPARE(s.ballCarrierIndex(), -1); // no blue within 200 mm
        QCOMPARE(robotsNearBall(s, 200), 1);
    }
    const Vec2 away = robot(at(log, p.interceptStop).situation.opponents, p.interceptor)->position;
    QVERIFY((away - p.interceptorAway).norm() < 1);
    for (std::size_t i = 1; i < log.samples.size(); ++i) {
        const Vec2 a = robot(log.samples[i - 1].situation.opponents, p.interceptor)->position;
        const Vec2 b = robot(log.samples[i].situation.opponents, p.interceptor)->position;
        QVERIFY((b - a).norm() / (log.samples[i].t - log.samples[i - 1].t) <= 2000);
    }
}

void TestLoggen::startupSeesHalfThenAll()
{
    const QString path = write(QStringLiteral("startup"));
    const Log log = readBack(path);
    const Coach coach = offense();
    for (const Sample &s : log.samples) {
        const std::size_t robots = s.situation.own.size() + s.situation.opponents.size();
        if (s.t < 0.5 - 1e-6) {
            QVERIFY(robots > 0 && robots < 12);
            for (const auto *team : {&s.situation.own, &s.situation.opponents})
                for (const Robot &r : *team)
                    QVERIFY(r.position.x() < 0);
            QVERIFY(applicableNames(coach, s.situation).isEmpty());
        } else if (s.t > 0.5 + 1.5 / 60) {
            QCOMPARE(robots, std::size_t(12));
        }
        QCOMPARE(s.geometry, s.t >= 1 - 1e-6);
        QCOMPARE(s.situation.field.has_value(), s.geometry);
        if (s.geometry) {
            QCOMPARE(s.situation.field->length, divisionA().length);
            QCOMPARE(s.situation.field->width, divisionA().width);
            QCOMPARE(s.situation.field->goalWidth, divisionA().goalWidth);
            QCOMPARE(applicableNames(coach, s.situation),
                     QStringList{QStringLiteral("dribble-and-shoot-left-centre")});
        }
        QCOMPARE(s.command, 3);
    }
    // The packets of the first 0.5 s come from cameras 0 and 1 only.
    vision::WrapperPacket w;
    const std::int64_t start = log.vision.front().timestampNs;
    for (const LogRecord &r : log.vision) {
        QVERIFY(w.ParseFromArray(r.payload.constData(), int(r.payload.size())));
        if (w.has_detection() && r.timestampNs - start < 500000000)
            QVERIFY(w.detection().camera_id() < 2);
    }
}

void TestLoggen::noiseStatistics()
{
    ScenarioOptions o;
    o.seed = 7;
    o.noise = {20, 0.05, 0.1, 40};
    const Log clean = readBack(write(QStringLiteral("frozen-chance")));
    const Log noisy = readBack(write(QStringLiteral("frozen-chance"), o));
    const Situation &truth = at(clean, 0.1).situation;
    const Field field;
    vision::WrapperPacket w;
    double expected = 0;
    double seen = 0;
    double offBy = 0;
    std::map<std::uint32_t, bool> ballInFrame;
    std::map<int, std::vector<double>> borderX; // yellow 4 on x = 0, per camera
    for (const LogRecord &r : noisy.vision) {
        QVERIFY(w.ParseFromArray(r.payload.constData(), int(r.payload.size())));
        if (!w.has_detection())
            continue;
        const vision::DetectionFrame &d = w.detection();
        const int k = int(d.camera_id());
        ballInFrame[d.frame_number()] |= d.balls_size() > 0;
        for (const bool blue : {true, false}) {
            const std::vector<Robot> &team = blue ? truth.own : truth.opponents;
            for (const Robot &t : team)
                expected += ScenarioWriter::sees(field, k, 2, t.position.x(), true);
            for (const vision::DetectionRobot &dr : blue ? d.robots_blue() : d.robots_yellow()) {
                ++seen;
                const Vec2 p = robot(team, int(dr.robot_id()))->position;
                const bool band = std::abs(p.x()) <= ScenarioWriter::kOverlap;
                const double shift = band ? (k == 0 ? -20 : 20) : 0;
                const Vec2 error(dr.x() - (p.x() + shift), dr.y() - p.y());
                QVERIFY(error.cwiseAbs().maxCoeff() <= 20.01);
                offBy += error.cwiseAbs().sum() / 2;
                if (!blue && dr.robot_id() == 4)
                    borderX[k].push_back(dr.x());
            }
        }
    }
    QVERIFY(std::abs(offBy / seen - 10) < 0.5); // uniform in ±20: mean |error| 10
    QVERIFY(std::abs(1 - seen / expected - 0.05) < 0.01);
    double missing = 0;
    for (const auto &[frame, ball] : ballInFrame)
        missing += !ball;
    QCOMPARE(ballInFrame.size(), std::size_t(3600));
    QVERIFY(std::abs(missing / 3600 - 0.1) < 0.02);
    for (const auto &[k, xs] : borderX) {
        double mean = 0;
        for (double x : xs)
            mean += x / double(xs.size());
        QVERIFY(xs.size() > 3000);
        QVERIFY(std::abs(mean - (k == 0 ? 80 : 120)) < 2);
    }
    QCOMPARE(borderX.size(), std::size_t(2));
    // The world model still sees every robot, held over the dropped detections.
    QVERIFY(at(noisy, 30).situation.own.size() == 6);
}

void TestLoggen::sameSeedSameBytes()
{
    ScenarioOptions o;
    o.seed = 3;
    o.noise = {10, 0.05, 0.02, 30};
    auto bytes = [](const QString &path) {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    const QByteArray a = bytes(write(QStringLiteral("scripted-goal"), o));
    QVERIFY(a.size() > 10000);
    QCOMPARE(bytes(write(QStringLiteral("scripted-goal"), o)), a);
    o.seed = 4;
    QVERIFY(bytes(write(QStringLiteral("scripted-goal"), o)) != a);
}

QTEST_GUILESS_MAIN(TestLoggen)
#include "tst_loggen.moc"
