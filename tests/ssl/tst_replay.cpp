// SPDX-License-Identifier: GPL-3.0-or-later
// coach replay over sc-loggen's scripted game: the timeline of docs/ssl.md,
// "coach replay", the same whatever the cameras or the compression, what
// the Coach learnt, the window, --situation-at and every error.
#include "processrun.h"
#include "syntheticgame.h"

#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "ssl/logwriter.h"
#include "ssl/replay.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

using namespace sc;
using namespace sc::test;

namespace {

const QString kPlanbase = QStringLiteral(SC_TEST_DATA_DIR "/ssl/replay.planbase.xml");

/// One timeline line without its time: command, carrier, applicable, plan, step.
QString key(const QJsonObject &o)
{
    QStringList applicable;
    for (const QJsonValue &v : o.value(u"applicable").toArray())
        applicable.append(v.toString());
    return QStringLiteral("%1 %2 [%3] %4 %5")
        .arg(o.value(u"command").toString(QStringLiteral("null")),
             o.value(u"ballcarrier").isNull() ? QStringLiteral("null")
                                              : QString::number(o.value(u"ballcarrier").toInt()),
             applicable.join(u','), o.value(u"plan").toString(QStringLiteral("null")),
             o.value(u"step").isNull() ? QStringLiteral("null")
                                       : QString::number(o.value(u"step").toInt()));
}

/// The scripted cycle as the Coach must see it (docs/ssl.md), with the times
/// the script puts each change at.
const std::vector<std::pair<double, QString>> &expectedCycle()
{
    static const std::vector<std::pair<double, QString>> lines{
        {0.0, QStringLiteral("STOP 5 [] null null")},
        {1.0, QStringLiteral("PREPARE_KICKOFF_BLUE 5 [] null null")},
        {2.0, QStringLiteral("NORMAL_START 5 [] null null")}, // kick-off from region 46
        {2.583, QStringLiteral("NORMAL_START 5 [wing-cross] wing-cross 1")}, // reaches 26
        {4.75, QStringLiteral("NORMAL_START 5 [] wing-cross 2")},            // A in 19, B in 39
        {5.05, QStringLiteral("NORMAL_START null [] wing-cross 2")},         // the cross is played
        {5.367, QStringLiteral("NORMAL_START 3 [] wing-cross 3")},           // B has the ball
        {5.533, QStringLiteral("NORMAL_START null [] wing-cross 3")},        // the shot
        {5.783, QStringLiteral("NORMAL_START null [] null null")}, // over the goal line: success
        {6.0, QStringLiteral("STOP null [] null null")},
        {7.0, QStringLiteral("PREPARE_KICKOFF_YELLOW null [] null null")},
        {8.0, QStringLiteral("NORMAL_START null [] null null")},
        {9.0, QStringLiteral("STOP null [] null null")},
        {9.8, QStringLiteral("STOP 5 [] null null")}, // the ball placed at robot 5
        {10.0, QStringLiteral("FORCE_START 5 [wing-cross] wing-cross 1")},
        // A in 19, B not in 39: the step's actions are given their time...
        {10.75, QStringLiteral("FORCE_START 5 [] wing-cross 1")},
        {12.0,
         QStringLiteral("STOP 5 [] null null")}, // ...and the stop ends it, learned from nothing
    };
    return lines;
}

struct Timeline
{
    int code = -1;
    std::vector<std::pair<double, QString>> lines;
    QJsonObject summary;
    QByteArray err;
};

Timeline replayCli(const QStringList &args)
{
    const ProcessRun run =
        runProcess(QStringLiteral(COACH_BINARY), QStringList{QStringLiteral("replay")} + args);
    Timeline t;
    t.code = run.code;
    t.err = run.err;
    for (const QByteArray &line : run.out.split('\n')) {
        if (line.isEmpty())
            continue;
        const QJsonObject o = QJsonDocument::fromJson(line).object();
        if (o.contains(u"summary"))
            t.summary = o.value(u"summary").toObject();
        else
            t.lines.emplace_back(o.value(u"t").toDouble(), key(o));
    }
    return t;
}

} // namespace

class TestReplay : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void timelineOfTheScriptedGame();
    void jsonLinesAsTheContractWrites();
    void sidesSwappedAndCamerasAndGzipChangeNothing_data();
    void sidesSwappedAndCamerasAndGzipChangeNothing();
    void theCoachLearns();
    void theCoachLearnsContextRecords();
    void adaptiveOptionsOnTheCommandLine();
    void window();
    void stepTimeout();
    void violationTimeout();
    void playOnAfterFreeKickOnlyChangesFreeKicks();
    void everyFrame();
    void situationAt();
    void situationAtASetPieceHasItsGameState();
    void badRecordsAreCountedAndSkipped();
    void notALogExitsOne();
    void aLogWithoutVisionWarns();
    void usageErrors_data();
    void usageErrors();

private:
    QString makeLog(const QString &name, loggen::GameOptions options = {});
    QTemporaryDir mDir;
    QString mLog;
};

void TestReplay::initTestCase()
{
    QVERIFY(mDir.isValid());
    mLog = makeLog(QStringLiteral("game.log"));
}

QString TestReplay::makeLog(const QString &name, loggen::GameOptions options)
{
    const QString path = mDir.filePath(name);
    QString error;
    if (!loggen::writeSyntheticGame(path, options, &error))
        qFatal("%s", qPrintable(error));
    return path;
}

void TestReplay::timelineOfTheScriptedGame()
{
    const Timeline t =
        replayCli({mLog, QStringLiteral("--team"), QStringLiteral("blue"),
                   QStringLiteral("--planbase"), kPlanbase, QStringLiteral("--json")});
    QCOMPARE(t.code, 0);
    QCOMPARE(t.lines.size(), expectedCycle().size());
    for (std::size_t i = 0; i < t.lines.size(); ++i) {
        QCOMPARE(t.lines[i].second, expectedCycle()[i].second);
        QVERIFY2(std::abs(t.lines[i].first - expectedCycle()[i].first) < 0.002,
                 qPrintable(QString::number(t.lines[i].first)));
    }
    // 13 s at 60 Hz, two cameras, geometry every 3 s, referee at 10 Hz and on changes.
    QCOMPARE(t.summary.value(u"vision_frames").toInt(), 780 * 2 + 5);
    QCOMPARE(t.summary.value(u"referee").toInt(), 130);
    QCOMPARE(t.summary.value(u"records").toInt(), 780 * 2 + 5 + 130);
    QCOMPARE(t.summary.value(u"bad").toInt(), 0);
    QCOMPARE(t.summary.value(u"skipped").toInt(), 0);
    const QJsonObject wing = t.summary.value(u"plans").toObject().value(u"wing-cross").toObject();
    QCOMPARE(wing.value(u"picked").toInt(), 2);
    QCOMPARE(wing.value(u"succeeded").toInt(), 1);
    QCOMPARE(wing.value(u"failed").toInt(), 0);
    QCOMPARE(wing.value(u"unlearned").toInt(), 1);
    QCOMPARE(wing.value(u"causes").toObject(),
             (QJsonObject{{QStringLiteral("goal"), 1}, {QStringLiteral("stopped"), 1}}));
    QVERIFY(wing.value(u"applicable").toInt() > 100);
    // A plan that never applied is not listed.
    QVERIFY(!t.summary.value(u"plans").toObject().contains(u"right-corner"));
}

void TestReplay::jsonLinesAsTheContractWrites()
{
    const ProcessRun run =
        runProcess(QStringLiteral(COACH_BINARY),
                   {QStringLiteral("replay"), mLog, QStringLiteral("--team"),
                    QStringLiteral("blue"), QStringLiteral("--planbase"), kPlanbase,
                    QStringLiteral("--json"), QStringLiteral("--to"), QStringLiteral("2.6")});
    QCOMPARE(run.code, 0);
    const QList<QByteArray> lines = run.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 5);
    QCOMPARE(lines[0], QByteArray(R"({"t": 0.0, "command": "STOP", "ballcarrier": 5, )"
                                  R"("applicable": [], "plan": null, "step": null})"));
    QCOMPARE(lines[3], QByteArray(R"({"t": 2.583, "command": "NORMAL_START", "ballcarrier": 5, )"
                                  R"("applicable": ["wing-cross"], "plan": "wing-cross", )"
                                  R"("step": 1})"));
    QVERIFY(lines[4].startsWith(R"({"summary": {"records": )"));
    for (const QByteArray &line : lines)
        QVERIFY(!QJsonDocument::fromJson(line).isNull());
}

void TestReplay::sidesSwappedAndCamerasAndGzipChangeNothing_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("cameras");
    QTest::addColumn<bool>("index");
    QTest::newRow("1 camera") << QStringLiteral("one.log") << 1 << false;
    QTest::newRow("4 cameras, gzip") << QStringLiteral("four.log.gz") << 4 << false;
    QTest::newRow("2 cameras, indexed") << QStringLiteral("indexed.log") << 2 << true;
}

void TestReplay::sidesSwappedAndCamerasAndGzipChangeNothing()
{
    QFETCH(QString, name);
    QFETCH(int, cameras);
    QFETCH(bool, index);
    loggen::GameOptions o;
    o.seconds = 26; // the second cycle has blue's goal on -x: not turned
    o.cameras = cameras;
    o.index = index;
    const Timeline t =
        replayCli({makeLog(name, o), QStringLiteral("--team"), QStringLiteral("blue"),
                   QStringLiteral("--planbase"), kPlanbase, QStringLiteral("--json")});
    QCOMPARE(t.code, 0);
    std::vector<QString> got;
    for (const auto &[time, line] : t.lines)
        if (std::fmod(time, 13.0) > 0.1) // a cycle's first frame may find the cameras changing
            got.push_back(line);
    std::vector<QString> want;
    for (int cycle = 0; cycle < 2; ++cycle)
        for (const auto &[time, line] : expectedCycle())
            if (time > 0.1)
                want.push_back(line);
    QCOMPARE(got, want);
    QCOMPARE(t.summary.value(u"bad").toInt(), 0);
    QCOMPARE(t.summary.value(u"skipped").toInt(), index ? 1 : 0);
}

void TestReplay::theCoachLearns()
{
    PlanbaseReadResult read = readPlanbaseFile(kPlanbase);
    QVERIFY(read.value);
    Coach coach(std::move(*read.value));
    ssl::Replay replay(coach, ssl::TeamColor::Blue);
    QString error;
    QVERIFY(replay.open(mLog, &error));
    std::vector<Outcome> outcomes;
    replay.run({}, [&](const ssl::Frame &f) {
        if (f.decision.ended && f.decision.ended->learned())
            outcomes.push_back(f.decision.ended->outcome);
        return true;
    });
    // The goal at 5.8 s (the last step's shot); the second pick ends in the
    // STOP at 12 s, which is no outcome.
    QCOMPARE(outcomes, (std::vector<Outcome>{Outcome::success()}));
    QCOMPARE(coach.memory().record(QStringLiteral("standard"), QStringLiteral("wing-cross")),
             (Record{1, 0}));
    QCOMPARE(coach.memory().record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{1, 0}));
    QCOMPARE(coach.memory().record(QStringLiteral("dribble"), QStringLiteral("dribble")),
             (Record{1, 0}));
}

void TestReplay::theCoachLearnsContextRecords()
{
    // With context records the Executor counts into them too; the
    // kind-wide records stay what the paper's Coach learns.
    PlanbaseReadResult read = readPlanbaseFile(kPlanbase);
    QVERIFY(read.value);
    Coach coach(std::move(*read.value));
    CoachOptions options;
    options.context = true;
    coach.setOptions(options);
    ssl::Replay replay(coach, ssl::TeamColor::Blue);
    QString error;
    QVERIFY(replay.open(mLog, &error));
    replay.run({}, [](const ssl::Frame &) { return true; });
    QCOMPARE(coach.memory().record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{1, 0}));
    QCOMPARE(coach.memory().record(QStringLiteral("dribble"), QStringLiteral("dribble")),
             (Record{1, 0}));
    double passContexts = 0;
    for (auto r = coach.memory().tables().value(QStringLiteral("pass")).cbegin();
         r != coach.memory().tables().value(QStringLiteral("pass")).cend(); ++r)
        if (r.key().startsWith(QStringLiteral("pass@")))
            passContexts += r.value().success + r.value().failure;
    QCOMPARE(passContexts, 1.0); // the one pass, by where it played
}

void TestReplay::adaptiveOptionsOnTheCommandLine()
{
    const QStringList base{
        mLog,      QStringLiteral("--team"), QStringLiteral("blue"), QStringLiteral("--planbase"),
        kPlanbase, QStringLiteral("--json")};
    const Timeline paper = replayCli(base);
    const Timeline greedy =
        replayCli(base + QStringList{QStringLiteral("--selection"), QStringLiteral("greedy-mode")});
    const Timeline adaptive = replayCli(base + QStringList{QStringLiteral("--adaptive")});
    QCOMPARE(greedy.code, 0);
    QCOMPARE(adaptive.code, 0);
    // The options are taken and the scripted game leaves the rules no
    // different choice: the same timeline.
    QCOMPARE(greedy.lines, paper.lines);
    QCOMPARE(adaptive.lines, paper.lines);
    const Timeline bad =
        replayCli(base + QStringList{QStringLiteral("--selection"), QStringLiteral("best")});
    QCOMPARE(bad.code, 2);
    QVERIFY2(bad.err.contains("--selection takes proportional, thompson or greedy-mode"),
             bad.err.constData());
}

void TestReplay::window()
{
    const Timeline t = replayCli({mLog, QStringLiteral("--team"), QStringLiteral("blue"),
                                  QStringLiteral("--planbase"), kPlanbase, QStringLiteral("--json"),
                                  QStringLiteral("--from"), QStringLiteral("9.5"),
                                  QStringLiteral("--to"), QStringLiteral("11")});
    QCOMPARE(t.code, 0);
    QCOMPARE(t.lines.size(), std::size_t(4));
    QVERIFY(t.lines.front().first >= 9.5);
    QCOMPARE(t.lines.front().second, QStringLiteral("STOP null [] null null"));
    QCOMPARE(t.lines.back().second, QStringLiteral("FORCE_START 5 [] wing-cross 1"));
    QVERIFY(t.lines.back().first <= 11);
    const QJsonObject wing = t.summary.value(u"plans").toObject().value(u"wing-cross").toObject();
    QCOMPARE(wing.value(u"picked").toInt(), 1);
}

void TestReplay::stepTimeout()
{
    // wing-cross's first step lasts 2.17 s in the script (2.583 to 4.75):
    // with --step-timeout 1 it is aborted after 1 s and picked again while
    // it applies, until its second step comes about in time.
    const Timeline t = replayCli({mLog, QStringLiteral("--team"), QStringLiteral("blue"),
                                  QStringLiteral("--planbase"), kPlanbase, QStringLiteral("--json"),
                                  QStringLiteral("--step-timeout"), QStringLiteral("1")});
    QCOMPARE(t.code, 0);
    QCOMPARE(t.lines[3],
             std::make_pair(2.583, QStringLiteral("NORMAL_START 5 [wing-cross] wing-cross 1")));
    QCOMPARE(t.lines[4].second, QStringLiteral("NORMAL_START 5 [wing-cross] null null"));
    QVERIFY2(t.lines[4].first > 3.583 && t.lines[4].first < 3.62,
             qPrintable(QString::number(t.lines[4].first)));
    const QJsonObject wing = t.summary.value(u"plans").toObject().value(u"wing-cross").toObject();
    QCOMPARE(wing.value(u"picked").toInt(), 4);
    QCOMPARE(wing.value(u"succeeded").toInt(), 1);
    QCOMPARE(wing.value(u"failed").toInt(), 3);
}

void TestReplay::violationTimeout()
{
    // At 10.75 s A reaches region 19 while B is not in 39. By default the
    // step's dribble is given its time (more than the 1.25 s left before
    // the STOP at 12 s, which ends it unlearned); with --violation-timeout 0
    // it is aborted at once, with 0.5 half a second later, learned either way.
    const QStringList args{
        mLog,      QStringLiteral("--team"), QStringLiteral("blue"),   QStringLiteral("--planbase"),
        kPlanbase, QStringLiteral("--json"), QStringLiteral("--from"), QStringLiteral("9.5")};
    const Timeline patient = replayCli(args);
    const Timeline atOnce =
        replayCli(args + QStringList{QStringLiteral("--violation-timeout"), QStringLiteral("0")});
    const Timeline tolerant =
        replayCli(args + QStringList{QStringLiteral("--violation-timeout"), QStringLiteral("0.5")});
    QCOMPARE(tolerant.code, 0);
    QCOMPARE(tolerant.lines.size(), atOnce.lines.size() + 1);
    const auto aborted = std::make_pair(10.75, QStringLiteral("FORCE_START 5 [] null null"));
    QCOMPARE(atOnce.lines[3], aborted);
    QCOMPARE(tolerant.lines[3].second, QStringLiteral("FORCE_START 5 [] wing-cross 1"));
    QCOMPARE(tolerant.lines[4].second, aborted.second);
    QVERIFY2(tolerant.lines[4].first >= 11.25 && tolerant.lines[4].first < 11.3,
             qPrintable(QString::number(tolerant.lines[4].first)));
    QCOMPARE(tolerant.summary, atOnce.summary);
    const auto wing = [](const Timeline &t) {
        return t.summary.value(u"plans").toObject().value(u"wing-cross").toObject();
    };
    QCOMPARE(wing(atOnce).value(u"failed").toInt(), 1);
    QCOMPARE(wing(atOnce).value(u"causes").toObject(),
             (QJsonObject{{QStringLiteral("violated"), 1}}));
    QCOMPARE(patient.lines[3].second, QStringLiteral("FORCE_START 5 [] wing-cross 1"));
    QCOMPARE(patient.lines[4], std::make_pair(12.0, QStringLiteral("STOP 5 [] null null")));
    QCOMPARE(wing(patient).value(u"failed").toInt(), 0);
    QCOMPARE(wing(patient).value(u"unlearned").toInt(), 1);
}

void TestReplay::playOnAfterFreeKickOnlyChangesFreeKicks()
{
    // The scripted game has kick-offs and a force start but no free kick:
    // the league's rule changes nothing there (tst_gamestate plays one).
    const QStringList args{
        mLog,      QStringLiteral("--team"), QStringLiteral("blue"), QStringLiteral("--planbase"),
        kPlanbase, QStringLiteral("--json")};
    const Timeline contract = replayCli(args);
    const Timeline playOn =
        replayCli(args + QStringList{QStringLiteral("--play-on-after-free-kick")});
    QCOMPARE(playOn.code, 0);
    QCOMPARE(playOn.lines, contract.lines);
    QCOMPARE(playOn.summary, contract.summary);
}

void TestReplay::everyFrame()
{
    const QStringList args{mLog,
                           QStringLiteral("--team"),
                           QStringLiteral("blue"),
                           QStringLiteral("--planbase"),
                           kPlanbase,
                           QStringLiteral("--json"),
                           QStringLiteral("--from"),
                           QStringLiteral("2"),
                           QStringLiteral("--to"),
                           QStringLiteral("6")};
    const Timeline changes = replayCli(args);
    const Timeline every = replayCli(args + QStringList{QStringLiteral("--every-frame")});
    QCOMPARE(every.code, 0);
    // One line per merged frame the Coach ran on (60 Hz over 4 s) ...
    QCOMPARE(qsizetype(every.lines.size()), qsizetype(every.summary.value(u"frames").toInt()));
    QCOMPARE(every.lines.size(), std::size_t(240));
    // ... and where the decision changes, the same lines as without it.
    std::vector<std::pair<double, QString>> changed;
    for (const auto &line : every.lines)
        if (changed.empty() || changed.back().second != line.second)
            changed.push_back(line);
    QCOMPARE(changed, changes.lines);
    QCOMPARE(every.summary, changes.summary);
}

void TestReplay::situationAt()
{
    const QString out = mDir.filePath(QStringLiteral("at4.situation.xml"));
    const ProcessRun run = runProcess(QStringLiteral(COACH_BINARY),
                                      {QStringLiteral("replay"), mLog, QStringLiteral("--team"),
                                       QStringLiteral("blue"), QStringLiteral("--planbase"),
                                       kPlanbase, QStringLiteral("--situation-at"),
                                       QStringLiteral("4"), QStringLiteral("--output"), out});
    QCOMPARE(run.code, 0);
    const SituationReadResult s = readSituationFile(out);
    QVERIFY(s.value);
    // At 4 s robot 5 has carried the ball to region 7, in planbase coordinates
    // (the log has blue's goal on +x, so the world was turned).
    const int carrier = s.value->ballCarrierIndex();
    QVERIFY(carrier >= 0);
    QCOMPARE(s.value->own[carrier].id, 5);
    QCOMPARE(Field().regionAt(s.value->own[carrier].position), 7);
    QCOMPARE(s.value->opponents.size(), std::size_t(6));
    const ProcessRun late =
        runProcess(QStringLiteral(COACH_BINARY),
                   {QStringLiteral("replay"), mLog, QStringLiteral("--team"),
                    QStringLiteral("blue"), QStringLiteral("--planbase"), kPlanbase,
                    QStringLiteral("--situation-at"), QStringLiteral("99")});
    QCOMPARE(late.code, 1);
    QVERIFY(late.err.contains("no vision frame at or after 99 s"));
}

void TestReplay::situationAtASetPieceHasItsGameState()
{
    // At 1.5 s blue prepares its kick-off: blue's kick-off, yellow's wait.
    for (const auto &[team, state] :
         {std::pair{"blue", "kickoff-ours"}, std::pair{"yellow", "kickoff-theirs"}}) {
        const ProcessRun run =
            runProcess(QStringLiteral(COACH_BINARY),
                       {QStringLiteral("replay"), mLog, QStringLiteral("--team"),
                        QString::fromLatin1(team), QStringLiteral("--planbase"), kPlanbase,
                        QStringLiteral("--situation-at"), QStringLiteral("1.5")});
        QCOMPARE(run.code, 0);
        QVERIFY2(run.out.contains(QByteArray("<situation gamestate=\"") + state + '"'),
                 run.out.constData());
    }
    // In running play the attribute is left out, as before set plays.
    const ProcessRun running =
        runProcess(QStringLiteral(COACH_BINARY),
                   {QStringLiteral("replay"), mLog, QStringLiteral("--team"),
                    QStringLiteral("blue"), QStringLiteral("--planbase"), kPlanbase,
                    QStringLiteral("--situation-at"), QStringLiteral("4")});
    QCOMPARE(running.code, 0);
    QVERIFY(running.out.contains("<situation>"));
}

void TestReplay::badRecordsAreCountedAndSkipped()
{
    const QString path = mDir.filePath(QStringLiteral("bad.log"));
    ssl::LogWriter w;
    QVERIFY(w.open(path));
    const std::int64_t t0 = 1734000000LL * 1000000000LL;
    w.write(t0, 3, loggen::refereePacket(3, 1, 0, 0, false, 1));
    w.write(t0 + 1, 4, QByteArray("\xff\xff\xff", 3)); // vision that does not parse
    w.write(t0 + 2, 3, QByteArray("\x08", 1));         // referee cut short
    w.write(t0 + 3, 99, "?");                          // unknown type
    w.write(t0 + 4, 5, "tracker");                     // known, not used
    w.write(t0 + 5, 4,
            loggen::visionPacket(0, 1, 1.0, {Vec2(100, 0)}, {0.9f}, {}, {{5, Vec2(0, 0)}}));
    w.writeRaw(ssl::LogWriter::recordHeader(t0 + 6, 4, 1 << 30)); // size beyond the file
    QVERIFY(w.close());
    const Timeline t =
        replayCli({path, QStringLiteral("--team"), QStringLiteral("blue"),
                   QStringLiteral("--planbase"), kPlanbase, QStringLiteral("--json")});
    QCOMPARE(t.code, 0);
    QCOMPARE(t.summary.value(u"records").toInt(), 7);
    QCOMPARE(t.summary.value(u"vision_frames").toInt(), 1);
    QCOMPARE(t.summary.value(u"referee").toInt(), 1);
    QCOMPARE(t.summary.value(u"skipped").toInt(), 1);
    QCOMPARE(t.summary.value(u"bad").toInt(), 4);
    QCOMPARE(t.lines.size(), std::size_t(1));
    QCOMPARE(t.lines[0].second, QStringLiteral("FORCE_START 5 [] null null"));
    QVERIFY2(t.err.contains("beyond the end of the file"), t.err.constData());
    QVERIFY2(t.err.contains(": a vision packet that does not parse"), t.err.constData());
    QVERIFY(t.err.contains("unknown record type 99"));
    QVERIFY(t.err.contains("a referee message that does not parse"));
    QVERIFY2(!t.err.contains("no vision frames"), t.err.constData());
}

void TestReplay::aLogWithoutVisionWarns()
{
    // A header alone, and a log of referee messages only: exit 0, a warning.
    const QString empty =
        writeTestFile(mDir.filePath(QStringLiteral("empty.log")), ssl::LogWriter::header(1));
    const QString refereeOnly = mDir.filePath(QStringLiteral("referee-only.log"));
    ssl::LogWriter w;
    QVERIFY(w.open(refereeOnly));
    w.write(1734000000LL * 1000000000LL, 3, loggen::refereePacket(3, 1, 0, 0, false, 1));
    QVERIFY(w.close());
    for (const QString &log : {empty, refereeOnly}) {
        const Timeline t = replayCli({log, QStringLiteral("--team"), QStringLiteral("blue"),
                                      QStringLiteral("--planbase"), kPlanbase});
        QCOMPARE(t.code, 0);
        QVERIFY2(t.err.contains((log + QStringLiteral(": warning: no vision frames\n")).toUtf8()),
                 t.err.constData());
    }
}

void TestReplay::notALogExitsOne()
{
    const QString path = writeTestFile(mDir.filePath(QStringLiteral("text.log")), "not a log\n");
    const Timeline t = replayCli({path, QStringLiteral("--team"), QStringLiteral("yellow"),
                                  QStringLiteral("--planbase"), kPlanbase});
    QCOMPARE(t.code, 1);
    QVERIFY2(t.err.startsWith((path + QStringLiteral(":1:1: error: ")).toUtf8()),
             t.err.constData());
    const QString v2 =
        writeTestFile(mDir.filePath(QStringLiteral("v2.log")), ssl::LogWriter::header(2));
    const Timeline w = replayCli({v2, QStringLiteral("--team"), QStringLiteral("yellow"),
                                  QStringLiteral("--planbase"), kPlanbase});
    QCOMPARE(w.code, 1);
    QVERIFY(w.err.contains(":1:1: error: unsupported SSL log file version 2"));
    const Timeline missing =
        replayCli({mDir.filePath(QStringLiteral("none.log")), QStringLiteral("--team"),
                   QStringLiteral("blue"), QStringLiteral("--planbase"), kPlanbase});
    QCOMPARE(missing.code, 1);
}

void TestReplay::usageErrors_data()
{
    QTest::addColumn<QStringList>("args");
    const QString pb = kPlanbase;
    QTest::newRow("no team") << QStringList{mLog, QStringLiteral("--planbase"), pb};
    QTest::newRow("green") << QStringList{mLog, QStringLiteral("--team"), QStringLiteral("green"),
                                          QStringLiteral("--planbase"), pb};
    QTest::newRow("no planbase") << QStringList{mLog, QStringLiteral("--team"),
                                                QStringLiteral("blue")};
    QTest::newRow("bad from") << QStringList{
        mLog, QStringLiteral("--team"), QStringLiteral("blue"), QStringLiteral("--planbase"),
        pb,   QStringLiteral("--from"), QStringLiteral("soon")};
    QTest::newRow("no log") << QStringList{QStringLiteral("--team"), QStringLiteral("blue"),
                                           QStringLiteral("--planbase"), pb};
    QTest::newRow("bad discount") << QStringList{
        mLog, QStringLiteral("--team"),     QStringLiteral("blue"), QStringLiteral("--planbase"),
        pb,   QStringLiteral("--discount"), QStringLiteral("2")};
}

void TestReplay::usageErrors()
{
    QFETCH(QStringList, args);
    QCOMPARE(replayCli(args).code, 2);
}

QTEST_GUILESS_MAIN(TestReplay)
#include "tst_replay.moc"
