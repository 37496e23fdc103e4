// SPDX-License-Identifier: GPL-3.0-or-later
// Set plays in a game: the referee command and our colour make the game
// state (GameStateTracker), and the live Coach picks set plays in it.
#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "loggen/syntheticgame.h"
#include "ssl/gamestatetracker.h"
#include "ssl/livecoach.h"
#include "ssl/logformat.h"
#include "ssl/logwriter.h"
#include "ssl/replay.h"

#include <QTemporaryDir>
#include <QTest>

#include <set>

using namespace sc;
using namespace sc::ssl;

namespace {

// Referee.Command values (ssl/proto/ssl_referee.proto, Referee.Command).
constexpr int kHalt = 0, kStop = 1, kNormalStart = 2, kForceStart = 3, kPrepareKickoffYellow = 4,
              kPrepareKickoffBlue = 5, kPreparePenaltyBlue = 7, kDirectFreeYellow = 8,
              kDirectFreeBlue = 9, kIndirectFreeYellow = 10, kBallPlacementBlue = 17;

RefereeState referee(int command, std::uint32_t counter)
{
    RefereeState r;
    r.command = command;
    r.commandCounter = counter;
    return r;
}

QString planbaseDir()
{
    return QStringLiteral(SC_SOURCE_DIR "/planbases/");
}

Planbase setPlays()
{
    auto read = readPlanbaseFile(planbaseDir() + QStringLiteral("ssl-setplays.planbase.xml"));
    return read.value.value_or(Planbase{});
}

Situation freeKick()
{
    auto read = readSituationFile(planbaseDir() +
                                  QStringLiteral("situations/setplays/free-kick-edge-of-box."
                                                 "situation.xml"));
    return read.value.value_or(Situation{});
}

int planIndex(const Coach &coach, const char *name)
{
    const auto &plans = coach.planbase().plans;
    for (int i = 0; i < int(plans.size()); ++i)
        if (plans[i].name == QLatin1StringView(name))
            return i;
    return -1;
}

} // namespace

Q_DECLARE_METATYPE(std::optional<GameState>)

class TestGameState : public QObject
{
    Q_OBJECT

private slots:
    void commands_data();
    void commands();
    void freeKickEndsWhenTheBallMoves();
    void kickoffIsItsPreparation();
    void liveCoachPicksASetPlay();
    void preparingAKickoffIsNoStepTimeout();
    void replayOfAFreeKick();
    void liveCoachChoosesByTheSelectionRule();
};

void TestGameState::commands_data()
{
    QTest::addColumn<int>("command");
    QTest::addColumn<bool>("blue");
    QTest::addColumn<std::optional<GameState>>("state");
    const std::optional<GameState> stopped;
    QTest::newRow("HALT") << kHalt << true << stopped;
    QTest::newRow("STOP") << kStop << true << stopped;
    QTest::newRow("BALL_PLACEMENT_BLUE") << kBallPlacementBlue << true << stopped;
    QTest::newRow("NORMAL_START") << kNormalStart << true << std::optional(GameState::Running);
    QTest::newRow("FORCE_START") << kForceStart << false << std::optional(GameState::Running);
    QTest::newRow("PREPARE_KICKOFF_YELLOW, yellow")
        << kPrepareKickoffYellow << false << std::optional(GameState::KickoffOurs);
    QTest::newRow("PREPARE_KICKOFF_YELLOW, blue")
        << kPrepareKickoffYellow << true << std::optional(GameState::KickoffTheirs);
    QTest::newRow("PREPARE_KICKOFF_BLUE, blue")
        << kPrepareKickoffBlue << true << std::optional(GameState::KickoffOurs);
    QTest::newRow("PREPARE_PENALTY_BLUE, yellow")
        << kPreparePenaltyBlue << false << std::optional(GameState::PenaltyTheirs);
    QTest::newRow("PREPARE_PENALTY_BLUE, blue")
        << kPreparePenaltyBlue << true << std::optional(GameState::PenaltyOurs);
    QTest::newRow("DIRECT_FREE_YELLOW, yellow")
        << kDirectFreeYellow << false << std::optional(GameState::DirectFreeOurs);
    QTest::newRow("DIRECT_FREE_BLUE, yellow")
        << kDirectFreeBlue << false << std::optional(GameState::DirectFreeTheirs);
    QTest::newRow("INDIRECT_FREE_YELLOW, yellow")
        << kIndirectFreeYellow << false << std::optional(GameState::IndirectFreeOurs);
    QTest::newRow("INDIRECT_FREE_YELLOW, blue")
        << kIndirectFreeYellow << true << std::optional(GameState::IndirectFreeTheirs);
}

void TestGameState::commands()
{
    QFETCH(int, command);
    QFETCH(bool, blue);
    QFETCH(std::optional<GameState>, state);
    GameStateTracker tracker(blue ? TeamColor::Blue : TeamColor::Yellow);
    QCOMPARE(tracker.update(referee(command, 1), Vec2(0, 0)), state);
    QVERIFY(!tracker.update(std::nullopt, Vec2(0, 0))); // no referee: stopped
}

void TestGameState::freeKickEndsWhenTheBallMoves()
{
    {
        // As docs/ssl.md, "Game state: set plays in a game" has it: the free kick's state as long
        // as its command.
        GameStateTracker contract(TeamColor::Blue);
        const auto ours = std::optional(GameState::DirectFreeOurs);
        QCOMPARE(contract.update(referee(kDirectFreeBlue, 4), Vec2(1000, 500)), ours);
        QCOMPARE(contract.update(referee(kDirectFreeBlue, 4), Vec2(3000, 500)), ours);
    }
    GameStateTracker tracker(TeamColor::Blue, true);
    const auto ours = std::optional(GameState::DirectFreeOurs);
    QCOMPARE(tracker.update(referee(kDirectFreeBlue, 4), Vec2(1000, 500)), ours);
    QCOMPARE(tracker.update(referee(kDirectFreeBlue, 4), Vec2(1030, 520)), ours); // jitter
    QCOMPARE(tracker.update(referee(kDirectFreeBlue, 4), std::nullopt), ours);    // ball unseen
    // The command stays while the ball is in play.
    QCOMPARE(tracker.update(referee(kDirectFreeBlue, 4), Vec2(1051, 500)),
             std::optional(GameState::Running));
    QCOMPARE(tracker.update(referee(kDirectFreeBlue, 4), Vec2(1000, 500)),
             std::optional(GameState::Running));
    // A new free kick, even of the same command, starts afresh.
    QCOMPARE(tracker.update(referee(kStop, 5), Vec2(0, 0)), std::nullopt);
    QCOMPARE(tracker.update(referee(kDirectFreeBlue, 6), Vec2(0, 0)), ours);
}

void TestGameState::kickoffIsItsPreparation()
{
    GameStateTracker tracker(TeamColor::Yellow);
    const auto ours = std::optional(GameState::KickoffOurs);
    QCOMPARE(tracker.update(referee(kPrepareKickoffYellow, 1), Vec2(0, 0)), ours);
    QVERIFY(tracker.isPreparing());
    // Preparing, the ball may be nudged: the kick-off is not taken yet.
    QCOMPARE(tracker.update(referee(kPrepareKickoffYellow, 1), Vec2(300, 0)), ours);
    QCOMPARE(tracker.update(referee(kHalt, 2), Vec2(300, 0)), std::nullopt);
    QVERIFY(!tracker.isPreparing());
    QCOMPARE(tracker.update(referee(kPrepareKickoffYellow, 3), Vec2(0, 0)), ours);
    // NORMAL_START is running play, as docs/ssl.md, "Game state: set plays in a game" has it, ball
    // moved or not.
    QCOMPARE(tracker.update(referee(kNormalStart, 4), Vec2(0, 0)),
             std::optional(GameState::Running));
    QVERIFY(!tracker.isPreparing());
}

void TestGameState::liveCoachPicksASetPlay()
{
    Coach coach(setPlays());
    const int freeKickPlan = planIndex(coach, "free-kick-edge-of-box");
    QVERIFY(freeKickPlan >= 0);
    const Situation s = freeKick();
    QVERIFY(s.ball);
    {
        LiveCoach live(coach, TeamColor::Blue);
        const LiveDecision &d = live.update(0, s, referee(kDirectFreeBlue, 1));
        QVERIFY(d.running);
        QCOMPARE(d.gameState, std::optional(GameState::DirectFreeOurs));
        QCOMPARE(d.applicable, std::vector<int>{freeKickPlan});
        QCOMPARE(d.plan, freeKickPlan);
        QCOMPARE(d.step, 1);
    }
    {
        // Their free kick: no set play of ours applies; nor in running play.
        LiveCoach live(coach, TeamColor::Yellow);
        QVERIFY(live.update(0, s, referee(kDirectFreeBlue, 1)).applicable.empty());
        QVERIFY(live.update(0.1, s, referee(kForceStart, 2)).applicable.empty());
        QCOMPARE(live.decision().gameState, std::optional(GameState::Running));
        QCOMPARE(live.update(0.2, s, referee(kStop, 3)).gameState, std::nullopt);
        QVERIFY(!live.decision().running);
    }
}

void TestGameState::preparingAKickoffIsNoStepTimeout()
{
    // The kick-off play is picked as the kick-off is prepared and goes on
    // into running play; the preparation may last longer than a step may,
    // the step's clock starts at NORMAL_START.
    Coach coach(setPlays());
    const int kickoffPlan = planIndex(coach, "kickoff-left-switch");
    auto read = readSituationFile(planbaseDir() +
                                  QStringLiteral("situations/setplays/kickoff.situation.xml"));
    QVERIFY(read.value && kickoffPlan >= 0);
    LiveCoachOptions options;
    options.play.stepTimeout = 10;
    LiveCoach live(coach, TeamColor::Blue, options);
    QCOMPARE(live.update(0, *read.value, referee(kPrepareKickoffBlue, 1)).plan, kickoffPlan);
    QCOMPARE(live.update(25, *read.value, referee(kPrepareKickoffBlue, 1)).plan, kickoffPlan);
    const LiveDecision &started = live.update(26, *read.value, referee(kNormalStart, 2));
    QCOMPARE(started.plan, kickoffPlan);
    QCOMPARE(started.gameState, std::optional(GameState::Running));
    QCOMPARE(live.update(35, *read.value, referee(kNormalStart, 2)).plan, kickoffPlan);
    // Nothing happens after the kick-off may be taken: the step times out.
    const LiveDecision &late = live.update(36.5, *read.value, referee(kNormalStart, 2));
    QCOMPARE(late.plan, -1);
    // Nothing moved: the timeout is learned from nothing.
    QVERIFY(late.ended && late.ended->cause == PlayCause::Timeout);
    QCOMPARE(late.ended->notLearned, PlayEnd::NotLearned::NothingMoved);
}

void TestGameState::replayOfAFreeKick()
{
    // A log: STOP, then our direct free kick at the edge of the box; the
    // kicker passes to the striker, who then has the ball.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("free-kick.log"));
    const Situation s = freeKick();
    std::vector<loggen::RobotSpot> blue, yellow;
    for (const Robot &r : s.own)
        blue.push_back({r.id, r.position});
    for (const Robot &r : s.opponents)
        yellow.push_back({r.id, r.position});
    const Vec2 spot = *s.ball;
    const Vec2 atStriker(3160, -300); // 140 mm in front of robot 4
    {
        LogWriter log;
        QVERIFY(log.open(path));
        const std::int64_t start = 1734000000LL * 1000000000LL;
        for (int i = 0; i < 120; ++i) {
            const double t = i / 60.0;
            const std::int64_t ns = start + std::llround(t * 1e9);
            if (i == 0)
                log.write(ns, std::int32_t(LogMessageType::Vision2014),
                          loggen::geometryPacket(Field()));
            if (i % 6 == 0)
                log.write(ns, std::int32_t(LogMessageType::Referee2013),
                          loggen::refereePacket(t < 0.5 ? kStop : kDirectFreeBlue, t < 0.5 ? 1 : 2,
                                                0, 0, false, std::uint64_t(ns / 1000)));
            const double k = std::clamp((t - 1.0) / 0.3, 0.0, 1.0); // the pass
            const Vec2 ball = spot * (1 - k) + atStriker * k;
            log.write(ns + 50000, std::int32_t(LogMessageType::Vision2014),
                      loggen::visionPacket(0, std::uint32_t(i), double(ns) * 1e-9, {ball}, {0.9f},
                                           yellow, blue));
        }
        QVERIFY(log.close());
    }
    for (const bool playOn : {false, true}) {
        Coach coach(setPlays());
        const int freeKickPlan = planIndex(coach, "free-kick-edge-of-box");
        LiveCoachOptions options;
        options.playOnAfterFreeKick = playOn;
        Replay replay(coach, TeamColor::Blue, options);
        QString error;
        QVERIFY2(replay.open(path, &error), qPrintable(error));
        std::vector<std::tuple<double, std::optional<GameState>, int, int>> changes;
        replay.run({}, [&](const Frame &f) {
            const auto now =
                std::tuple(f.t, f.decision.gameState, f.decision.plan, f.decision.step);
            if (changes.empty() || std::get<1>(changes.back()) != std::get<1>(now) ||
                std::get<2>(changes.back()) != std::get<2>(now) ||
                std::get<3>(changes.back()) != std::get<3>(now))
                changes.push_back(now);
            return true;
        });
        // Idle in the STOP; the set play picked as the free kick is awarded
        // (and kept: the kicker at the edge of the box is no goal opportunity
        // while the kick waits); with play-on, running play once the ball is
        // off (as docs/ssl.md has it, the free kick's state all along); the
        // striker has it: step 2.
        QCOMPARE(changes.size(), std::size_t(playOn ? 4 : 3));
        QCOMPARE(std::get<1>(changes[0]), std::nullopt);
        QCOMPARE(std::get<1>(changes[1]), std::optional(GameState::DirectFreeOurs));
        QCOMPARE(std::get<2>(changes[1]), freeKickPlan);
        QCOMPARE(std::get<3>(changes[1]), 1);
        QVERIFY(std::get<0>(changes[1]) >= 0.5 && std::get<0>(changes[1]) < 0.6);
        if (playOn) {
            QCOMPARE(std::get<1>(changes[2]), std::optional(GameState::Running));
            QCOMPARE(std::get<2>(changes[2]), freeKickPlan);
            QVERIFY(std::get<0>(changes[2]) > 1.0 && std::get<0>(changes[2]) < 1.1);
        }
        QCOMPARE(std::get<1>(changes.back()),
                 std::optional(playOn ? GameState::Running : GameState::DirectFreeOurs));
        QCOMPARE(std::get<2>(changes.back()), freeKickPlan);
        QCOMPARE(std::get<3>(changes.back()), 2);
    }
}

// The live Coach picks by the Coach's selection rule: Fig. 6 (A 1/3,
// B 2/3), greedy-mode takes B whatever the seed, the paper's draw does not.
void TestGameState::liveCoachChoosesByTheSelectionRule()
{
    auto pb = readPlanbaseFile(planbaseDir() + QStringLiteral("paper-fig6.planbase.xml"));
    auto s =
        readSituationFile(planbaseDir() + QStringLiteral("situations/paper-fig6.situation.xml"));
    QVERIFY(pb.value && s.value);
    auto picks = [&](SelectionRule rule) {
        std::set<QString> picked;
        for (std::uint64_t seed = 0; seed < 20; ++seed) {
            Coach coach(*pb.value);
            CoachOptions options;
            options.selection = rule;
            coach.setOptions(options);
            LiveCoachOptions liveOptions;
            liveOptions.seed = seed;
            LiveCoach live(coach, TeamColor::Blue, liveOptions);
            const LiveDecision &d = live.update(0, *s.value, referee(kForceStart, 1));
            if (d.plan >= 0)
                picked.insert(coach.planbase().plans[std::size_t(d.plan)].name);
        }
        return picked;
    };
    QCOMPARE(picks(SelectionRule::GreedyMode), (std::set<QString>{QStringLiteral("B")}));
    QCOMPARE(picks(SelectionRule::Proportional),
             (std::set<QString>{QStringLiteral("A"), QStringLiteral("B")}));
}

QTEST_GUILESS_MAIN(TestGameState)
#include "tst_gamestate.moc"
