// SPDX-License-Identifier: GPL-3.0-or-later
// Episodes in physics judged by the engine's PlanRun: an open pass is
// received, one through a defender is intercepted, a shot at an empty goal
// scores, a keeper saves a weak central shot; the recorded frames keep the
// physics' limits; the same seed plays the same episode.
#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "engine/model/opponentprofile.h"
#include "sim/defence/defence.h"
#include "sim/episode/episode.h"
#include "sim/physics/physicsworld.h"
#include "testplans.h"

#include <QDir>

#include <QTest>

using namespace sc;
using namespace sc::sim;
using namespace sc::test;

namespace {

const Field kField;

/// Plans for the scenes: 0 a pass A -> B in our half (32 to 35: no goal
/// opportunity on the way), 1 a shot by A, 2 the paper's pass then shot,
/// 3 a dribble and a move, 4 a run and a pass that starts on the way.
Planbase scenePlans()
{
    const Variant back{{ballcarrier("A", "32"), player("B", "35")}};
    Plan pass{QStringLiteral("pass"), {}, {back}, {}};
    const Variant passing{{ballcarrier("A", "35"), player("B", "38")}};
    pass.steps.push_back({{}, {sc::test::pass("A", "B")}});
    Plan shot{QStringLiteral("shot"), {}, {Variant{{ballcarrier("A", "38")}}}, {}};
    shot.steps.push_back({{}, {goalshot("A")}});
    Plan passShot{QStringLiteral("pass-shot"), {}, {passing}, {}};
    passShot.steps.push_back({{}, {sc::test::pass("A", "B")}});
    passShot.steps.push_back({{ballcarrier("B", "38")}, {goalshot("B")}});
    Plan run{QStringLiteral("run"), {}, {passing}, {}};
    run.steps.push_back({{}, {dribble("A", 36), move("B", 28)}});
    // 4: B runs two regions on; the pass comes once B is half-way.
    Plan runPass{QStringLiteral("run-pass"), {}, {back}, {}};
    runPass.steps.push_back({{}, {move("B", 37)}});
    runPass.steps.push_back({{player("B", "36 37")}, {sc::test::pass("A", "B")}});
    return {QStringLiteral("scenes"), {}, std::nullopt, {pass, shot, passShot, run, runPass}};
}

/// Own robot 1 in @p carrierRegion with the ball in front of it, robot 2
/// three regions ahead (in 28 when the carrier is in 38).
Situation scene(int carrierRegion, std::vector<Vec2> opponents = {})
{
    Situation s;
    s.field = kField;
    const Vec2 a = kField.regionCenter(carrierRegion);
    const int other = carrierRegion == 38 ? 28 : carrierRegion + 3;
    s.own = {{1, a, 0}, {2, kField.regionCenter(other), 0}};
    s.ball = a + Vec2(100, 0);
    for (int i = 0; i < int(opponents.size()); ++i)
        s.opponents.push_back({10 + i, opponents[std::size_t(i)], 0});
    return s;
}

/// Plays plan @p plan of scenePlans() in @p situation against @p opponent's
/// defence (nullptr: the default one); @p sink sees the frames.
EpisodeResult playPlan(int plan, const Situation &situation, std::uint64_t seed,
                       const FrameSink &sink = {}, const OpponentProfile *opponent = nullptr)
{
    Coach coach(scenePlans());
    const World world = coach.prepare(situation);
    for (const ApplicablePlan &a : coach.applicable(world))
        if (a.plan == plan)
            return Episode(coach, situation, opponent, EpisodeOptions{}).play(a, seed, sink);
    qFatal("plan %d is not applicable", plan);
}

/// Every frame within the physics' limits, no two robots overlapping; the
/// first violation, or empty.
QString limitsBroken(const std::vector<WorldView> &frames)
{
    for (const WorldView &v : frames) {
        if (v.ballVelocity.norm() > 6500 + 1e-6)
            return QStringLiteral("ball at %1 mm/s at %2 s").arg(v.ballVelocity.norm()).arg(v.time);
        std::vector<BodyState> all = v.ours;
        all.insert(all.end(), v.theirs.begin(), v.theirs.end());
        for (std::size_t i = 0; i < all.size(); ++i) {
            if (all[i].velocity.norm() > 3000 + 1e-6)
                return QStringLiteral("robot %1 too fast at %2 s").arg(all[i].id).arg(v.time);
            for (std::size_t j = i + 1; j < all.size(); ++j)
                if ((all[i].position - all[j].position).norm() < 180)
                    return QStringLiteral("robots %1 and %2 overlap by %3 mm at %4 s")
                        .arg(all[i].id)
                        .arg(all[j].id)
                        .arg(180 - (all[i].position - all[j].position).norm())
                        .arg(v.time);
        }
    }
    return {};
}

/// A frame where one of our robots drives into a robot it overlaps; empty if none.
QString oursDriveInto(const std::vector<WorldView> &frames)
{
    for (const WorldView &v : frames)
        for (const BodyState &a : v.ours)
            for (const auto *team : {&v.ours, &v.theirs})
                for (const BodyState &b : *team) {
                    const Eigen::Vector2d gap = b.position - a.position;
                    if (&a == &b || gap.norm() >= 180)
                        continue;
                    if (a.velocity.dot(gap.normalized()) > 100)
                        return QStringLiteral("robot %1 drives into %2 at %3 s")
                            .arg(a.id)
                            .arg(b.id)
                            .arg(v.time);
                }
    return {};
}

QString describe(const EpisodeResult &r)
{
    return QStringLiteral("%1 at step %2 after %3 s")
        .arg(playCauseName(r.end.cause))
        .arg(r.step)
        .arg(r.seconds);
}

} // namespace

class TestSimEpisode : public QObject
{
    Q_OBJECT

private slots:
    void openPassIsReceived()
    {
        int received = 0;
        for (std::uint64_t seed = 0; seed < 10; ++seed) {
            const EpisodeResult r = playPlan(0, scene(32), seed);
            received += r.end.cause == PlayCause::Completed;
            if (r.end.cause != PlayCause::Completed)
                qWarning("seed %d: %s", int(seed), qPrintable(describe(r)));
        }
        QVERIFY2(received >= 9, qPrintable(QString::number(received)));
    }

    void passThroughADefenderIsIntercepted()
    {
        const Vec2 midway = (kField.regionCenter(32) + kField.regionCenter(35)) / 2;
        for (std::uint64_t seed = 0; seed < 3; ++seed) {
            const EpisodeResult r = playPlan(0, scene(32, {midway}), seed);
            QVERIFY2(r.end.cause == PlayCause::Intercepted, qPrintable(describe(r)));
            QCOMPARE(r.end.outcome, Outcome::failed(1, 1));
            QVERIFY(r.end.learned());
        }
    }

    void shotAtAnEmptyGoalScores()
    {
        for (std::uint64_t seed = 0; seed < 3; ++seed) {
            const EpisodeResult r = playPlan(1, scene(38), seed);
            QVERIFY2(r.end.cause == PlayCause::Goal, qPrintable(describe(r)));
            QCOMPARE(r.end.outcome, Outcome::success());
        }
    }

    void passThenShotScores()
    {
        const EpisodeResult r = playPlan(2, scene(35), 1);
        QVERIFY2(r.end.cause == PlayCause::Goal, qPrintable(describe(r)));
        QCOMPARE(r.step, 2);
    }

    void aMoveGoesOnIntoTheNextStep()
    {
        // The bundled underlap: step 2 starts while B is still running to
        // 28; B goes on there (not back to where it stood) and takes the pass.
        auto pb =
            readPlanbaseFile(QStringLiteral(SC_SOURCE_DIR "/planbases/ssl-offense.planbase.xml"));
        auto s = readSituationFile(
            QStringLiteral(SC_SOURCE_DIR "/planbases/situations/left-wing-attack.situation.xml"));
        QVERIFY(pb.value && s.value);
        Coach coach(std::move(*pb.value));
        int played = 0;
        for (const ApplicablePlan &a : coach.applicable(coach.prepare(*s.value))) {
            if (coach.planbase().plans[a.plan].name != u"left-underlap")
                continue;
            for (std::uint64_t seed = 0; seed < 6; ++seed) {
                const EpisodeResult r =
                    Episode(coach, *s.value, nullptr, EpisodeOptions{}).play(a, seed);
                QVERIFY2(r.end.cause == PlayCause::Goal, qPrintable(describe(r)));
                QCOMPARE(r.step, 3);
                ++played;
            }
        }
        QCOMPARE(played, 6);
    }

    void movesAndDribblesComplete()
    {
        const EpisodeResult r = playPlan(3, scene(35), 0);
        QVERIFY2(r.end.cause == PlayCause::Completed, qPrintable(describe(r)));
    }

    void framesKeepThePhysicsLimits()
    {
        std::vector<WorldView> frames;
        const EpisodeResult r = playPlan(2, scene(35, {{0, 1500}, {-1500, -1000}}), 3,
                                         [&](const WorldView &v) { frames.push_back(v); });
        QVERIFY(frames.size() > 60);
        QVERIFY2(r.end.cause == PlayCause::Goal, qPrintable(describe(r)));
        const QString broken = limitsBroken(frames);
        QVERIFY2(broken.isEmpty(), qPrintable(broken));
    }

    void framesKeepTheLimitsAgainstEveryProfile()
    {
        // The bundled opponents mark, press and keep goal around our robots:
        // the limits hold, and ours never drive into anyone. (A marker or a
        // presser may still run into one of ours: keeping clear of robots is
        // each side's own controllers' task, and theirs is sim/defence's.)
        const QDir dir(QStringLiteral(SC_SOURCE_DIR "/planbases/opponents"));
        const QStringList files = dir.entryList({QStringLiteral("*.opponent.xml")});
        QVERIFY(files.size() >= 3);
        const Situation s = scene(35, {{1200, 200}, {2600, -400}, {700, -900}, {4300, 0}});
        for (const QString &file : files) {
            const OpponentReadResult read = readOpponentFile(dir.filePath(file));
            QVERIFY2(read.value, qPrintable(file));
            for (std::uint64_t seed = 0; seed < 3; ++seed) {
                std::vector<WorldView> frames;
                playPlan(
                    2, s, seed, [&](const WorldView &v) { frames.push_back(v); }, &*read.value);
                QString broken = limitsBroken(frames);
                if (broken.contains(QStringLiteral("overlap")))
                    broken = oursDriveInto(frames);
                QVERIFY2(broken.isEmpty(), qPrintable(file + QStringLiteral(": ") + broken));
            }
        }
    }

    void sameSeedSameEpisode()
    {
        std::vector<WorldView> a, b, c;
        const Situation s = scene(35, {{500, 1200}});
        playPlan(2, s, 7, [&](const WorldView &v) { a.push_back(v); });
        playPlan(2, s, 7, [&](const WorldView &v) { b.push_back(v); });
        playPlan(2, s, 8, [&](const WorldView &v) { c.push_back(v); });
        QCOMPARE(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            QCOMPARE(a[i].ball.x(), b[i].ball.x());
            QCOMPARE(a[i].ball.y(), b[i].ball.y());
            QCOMPARE(a[i].ours[1].position.x(), b[i].ours[1].position.x());
        }
        QVERIFY(a.size() != c.size() || a.back().ball != c.back().ball);
    }

    void keeperSavesAWeakCentralShot()
    {
        // The default defence: the robot in its penalty area keeps goal.
        PhysicsWorld world(kField, PhysicsOptions{}, 0);
        world.addRobot(PhysicsWorld::Team::Theirs, 5, {4300, 300}, M_PI);
        world.setBall({2500, 0}, {2500, 0});
        Defence defence(kField, nullptr, world.view());
        bool saved = false;
        for (int frame = 0; frame < 180 && !saved; ++frame) {
            const std::vector<RobotCommand> c = defence.commands(world.view());
            world.setCommand(PhysicsWorld::Team::Theirs, 0, c.front());
            for (int s = 0; s < 3; ++s)
                world.step();
            for (const PhysicsWorld::Touch &t : world.takeTouches())
                saved = saved || (t.team == PhysicsWorld::Team::Theirs && t.id == 5);
        }
        QVERIFY(saved);
        QVERIFY(world.view().ball.x() < kField.length / 2);
    }
};

QTEST_GUILESS_MAIN(TestSimEpisode)
#include "tst_sim_episode.moc"
