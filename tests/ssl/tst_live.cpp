// SPDX-License-Identifier: GPL-3.0-or-later
// coach live driven by a fake vision and referee sender on 127.0.0.1: the
// scripted game of sc-loggen, sent at twice its speed, gives the same
// decision lines as coach replay over the same packets, and the memory
// learnt is saved; `coach replay --send` sends a log as that sender does.
#include "processrun.h"
#include "scenario.h"
#include "syntheticgame.h"

#include "engine/io/memoryfilename.h"
#include "engine/io/memoryio.h"
#include "ssl/logreader.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QUdpSocket>

#include <csignal>

using namespace sc;
using namespace sc::test;

namespace {

const QString kPlanbase = QStringLiteral(SC_TEST_DATA_DIR "/ssl/replay.planbase.xml");

quint16 freePort()
{
    QUdpSocket s;
    if (!s.bind(QHostAddress::LocalHost, 0))
        qFatal("no free UDP port");
    return s.localPort();
}

quint16 freeTcpPort()
{
    QTcpServer s;
    if (!s.listen(QHostAddress::LocalHost, 0))
        qFatal("no free TCP port");
    return s.serverPort();
}

/// Starts `coach live` on the two "ADDR:PORT"s with @p extra and waits until it listens.
void startLive(QProcess &live, const QString &vision, const QString &referee,
               const QStringList &extra)
{
    live.setReadChannel(QProcess::StandardError);
    live.start(QStringLiteral(COACH_BINARY),
               QStringList{QStringLiteral("live"), QStringLiteral("--team"), QStringLiteral("blue"),
                           QStringLiteral("--planbase"), kPlanbase, QStringLiteral("--vision"),
                           vision, QStringLiteral("--referee"), referee} +
                   extra);
    QByteArray err;
    while (!err.contains("listening") && live.waitForReadyRead(10000))
        err += live.readAllStandardError();
    if (!err.contains("listening"))
        qFatal("coach live did not start: %s", err.constData());
}

QString local(quint16 port)
{
    return QStringLiteral("127.0.0.1:%1").arg(port);
}

/// The lines without their times, and without those before the first
/// referee message (live, a vision packet may overtake it).
QStringList decisions(const QByteArray &out)
{
    QStringList lines;
    for (const QByteArray &line : out.split('\n')) {
        if (line.isEmpty() || line.startsWith("{\"summary\""))
            continue;
        const qsizetype comma = line.indexOf(',');
        QString rest = QString::fromUtf8(line.mid(comma + 1));
        if (const qsizetype details = rest.indexOf(u", \"variant\""); details >= 0)
            rest = rest.left(details) + u'}'; // keys that only the live lines carry
        if (!rest.startsWith(u" \"command\": null"))
            lines.append(rest);
    }
    return lines;
}

/// Sends every vision and referee record of @p log to each pair of vision
/// and referee ports at @p speed times the speed it was recorded at.
void sendLogTo(const QString &log, const QList<QPair<quint16, quint16>> &ports, double speed)
{
    ssl::LogReader reader;
    QString error;
    if (!reader.open(log, &error))
        qFatal("%s", qPrintable(error));
    QUdpSocket socket;
    QElapsedTimer clock;
    clock.start();
    ssl::LogRecord r;
    std::optional<std::int64_t> first;
    while (reader.next(r)) {
        if (!first)
            first = r.timestampNs;
        const auto due = qint64(double(r.timestampNs - *first) / speed);
        const qint64 wait = due - clock.nsecsElapsed();
        if (wait > 0)
            QThread::usleep(wait / 1000);
        for (const auto &[vision, referee] : ports)
            socket.writeDatagram(r.payload, QHostAddress::LocalHost,
                                 r.type == 4 ? vision : referee);
    }
}

void sendLog(const QString &log, quint16 vision, quint16 referee, double speed)
{
    sendLogTo(log, {{vision, referee}}, speed);
}

/// sc-loggen's scripted game, written to DIR/game.log.
QString scriptedGame(const QTemporaryDir &dir)
{
    const QString log = dir.filePath(QStringLiteral("game.log"));
    QString error;
    if (!loggen::writeSyntheticGame(log, {}, &error))
        qFatal("%s", qPrintable(error));
    return log;
}

/// `coach replay LOG --team blue --planbase P --json`: what coach live must match.
ProcessRun replayJson(const QString &log, const QString &planbase = kPlanbase)
{
    return runProcess(QStringLiteral(COACH_BINARY),
                      {QStringLiteral("replay"), log, QStringLiteral("--team"),
                       QStringLiteral("blue"), QStringLiteral("--planbase"), planbase,
                       QStringLiteral("--json")});
}

/// The synthetic game's opponent's memory in @p dir.
QString syntheticYellowMemory(const QString &dir)
{
    return QDir(dir).filePath(memoryFileNameForTeam(QStringLiteral("Synthetic Yellow")));
}

Record wingCross(const QString &memory)
{
    return readMemoryFile(memory)
        .value.value_or(CoachMemory{})
        .record(QStringLiteral("standard"), QStringLiteral("wing-cross"));
}

} // namespace

class TestLive : public QObject
{
    Q_OBJECT
private slots:
    void scriptedGameAsTheReplay();
    void oneMemoryPerOpponent();
    void decisionsOverTcp();
    void multicastGroups();
    void memoryDirIsMade();
    void memoryDirThatCannotBeMade();
    void twoLivesAndLearnOnOneMemoryDir();
    void stopsOnSignal_data();
    void stopsOnSignal();
    void decisionClientsAreCapped();
    void contextRecordsAreLearntAndSaved();
    void usageErrors_data();
    void usageErrors();
    void scenarioAsTheReplay_data();
    void scenarioAsTheReplay();
    void replaySendsTheLog();
    void replaySendIntoLive();

private:
    /// Plays the scripted game (written to @p dir as game.log), sent at
    /// twice its speed, to `coach live` with the memory @p dir/live.memory.xml
    /// and @p options; its standard output into @p out.
    void playScriptedGame(const QTemporaryDir &dir, const QStringList &options, QByteArray *out);
};

void TestLive::scenarioAsTheReplay_data()
{
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<bool>("noisy");
    QTest::addColumn<double>("seconds");    // 0: the scenario's own
    QTest::addColumn<QStringList>("extra"); // for both replay and live
    QTest::addColumn<QString>("ended");     // a decision line must hold it; empty: none ends
    const QString goal =
        QStringLiteral(R"("ended": {"plan": "left-underlap", "outcome": "success", )"
                       R"("cause": "goal", "learned": true})");
    QTest::newRow("scripted-goal")
        << QStringLiteral("scripted-goal") << false << 0.0 << QStringList{} << goal;
    QTest::newRow("scripted-goal, noisy vision")
        << QStringLiteral("scripted-goal") << true << 0.0 << QStringList{} << goal;
    QTest::newRow("scripted-intercept")
        << QStringLiteral("scripted-intercept") << false << 0.0 << QStringList{}
        << QStringLiteral(R"("ended": {"plan": "left-underlap", "outcome": "failed", )"
                          R"("cause": "intercepted", "step": 2, "action": 1, "learned": true})");
    // Picks at 1.5 s, times out at 3.5 and 5.5 s: a second from the end
    // either way, so the live clock's lag cannot add or drop one.
    QTest::newRow("frozen-chance, 6.5 s, step timeout 2")
        << QStringLiteral("frozen-chance") << false << 6.5
        << QStringList{QStringLiteral("--step-timeout"), QStringLiteral("2")}
        << QStringLiteral(R"("cause": "timeout", "learned": false, "why": "nothing-moved"})");
    QTest::newRow("startup") << QStringLiteral("startup") << false << 0.0 << QStringList{}
                             << QString();
}

void TestLive::scenarioAsTheReplay()
{
    // A generated game sent at real time to `coach live` on 127.0.0.1: the
    // same decisions as `coach replay` of its log, ending the same way.
    QFETCH(QString, scenario);
    QFETCH(bool, noisy);
    QFETCH(double, seconds);
    QFETCH(QStringList, extra);
    QFETCH(QString, ended);
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    loggen::ScenarioOptions options;
    options.seconds = seconds;
    if (noisy)
        options.noise = loggen::VisionNoise::realistic();
    QString error;
    QVERIFY2(loggen::writeScenario(scenario, log, options, &error), qPrintable(error));
    const QString offense = QStringLiteral(SC_SOURCE_DIR "/planbases/ssl-offense.planbase.xml");
    const double length = seconds > 0 ? seconds : loggen::scenarioSeconds(scenario);
    const quint16 vision = freePort();
    const quint16 referee = freePort();
    QProcess live;
    live.setReadChannel(QProcess::StandardError);
    live.start(QStringLiteral(COACH_BINARY),
               QStringList{QStringLiteral("live"), QStringLiteral("--team"), QStringLiteral("blue"),
                           QStringLiteral("--planbase"), offense, QStringLiteral("--vision"),
                           local(vision), QStringLiteral("--referee"), local(referee),
                           QStringLiteral("--duration"), QString::number(length + 1.5)} +
                   extra);
    QByteArray err;
    while (!err.contains("listening") && live.waitForReadyRead(10000))
        err += live.readAllStandardError();
    QVERIFY2(err.contains("listening"), err.constData());
    sendLog(log, vision, referee, 1.0);
    QVERIFY(live.waitForFinished(30000));
    QCOMPARE(live.exitCode(), 0);
    const QByteArray out = live.readAllStandardOutput();
    const ProcessRun replay = runProcess(
        QStringLiteral(COACH_BINARY),
        QStringList{QStringLiteral("replay"), log, QStringLiteral("--team"), QStringLiteral("blue"),
                    QStringLiteral("--planbase"), offense, QStringLiteral("--json")} +
            extra);
    QCOMPARE(replay.code, 0);
    QStringList got = decisions(out);
    QStringList want = decisions(replay.out);
    // The log's first frame comes before its first ball carrier is seen in
    // both cameras; live, that frame may come before the referee's first
    // message and is not a line then.
    if (!want.isEmpty() && want.size() == got.size() + 1 &&
        want.front().contains(u"\"ballcarrier\": null"))
        want.removeFirst();
    QCOMPARE(got, want);
    QVERIFY(!want.isEmpty());
    if (!ended.isEmpty()) {
        QVERIFY2(replay.out.contains(ended.toUtf8()), replay.out.constData());
        QVERIFY2(out.contains(ended.toUtf8()), out.constData());
    }
}

void TestLive::playScriptedGame(const QTemporaryDir &dir, const QStringList &options,
                                QByteArray *out)
{
    const QString log = dir.filePath(QStringLiteral("game.log"));
    QString error;
    QVERIFY2(loggen::writeSyntheticGame(log, {}, &error), qPrintable(error));
    const quint16 vision = freePort();
    const quint16 referee = freePort();
    QProcess live;
    live.start(QStringLiteral(COACH_BINARY),
               QStringList{QStringLiteral("live"), QStringLiteral("--team"), QStringLiteral("blue"),
                           QStringLiteral("--planbase"), kPlanbase, QStringLiteral("--vision"),
                           local(vision), QStringLiteral("--referee"), local(referee),
                           QStringLiteral("--memory"),
                           dir.filePath(QStringLiteral("live.memory.xml")),
                           QStringLiteral("--duration"), QStringLiteral("9")} +
                   options);
    live.setReadChannel(QProcess::StandardError);
    QByteArray err;
    while (!err.contains("listening") && live.waitForReadyRead(10000))
        err += live.readAllStandardError();
    QVERIFY2(err.contains("listening"), err.constData());
    sendLog(log, vision, referee, 2.0); // 6.5 s
    QVERIFY(live.waitForFinished(20000));
    QCOMPARE(live.exitCode(), 0);
    *out = live.readAllStandardOutput();
}

void TestLive::scriptedGameAsTheReplay()
{
    QTemporaryDir dir;
    QByteArray out;
    playScriptedGame(dir, {}, &out);
    if (QTest::currentTestFailed())
        return;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    const QString memory = dir.filePath(QStringLiteral("live.memory.xml"));

    const ProcessRun replay = replayJson(log);
    QCOMPARE(replay.code, 0);
    QCOMPARE(decisions(out), decisions(replay.out));
    QCOMPARE(decisions(out).size(), 17);
    // What the team's software gets: the binding and each action's target,
    // in vision coordinates (this cycle has blue's goal on +x: the cross goes
    // to region 39's centre turned, (-3150, -375)).
    QVERIFY2(out.contains(R"("plan": "wing-cross", "step": 2, "variant": 2, )"
                          R"("binding": {"A": 5, "B": 3}, "actions": [{"action": "pass", )"
                          R"("role": "A", "robot": 5, "target": [-3150, -375]}]})"),
             out.constData());

    // The success (the goal), saved as it happened; the plan the STOP ended
    // taught nothing.
    const MemoryReadResult saved = readMemoryFile(memory);
    QVERIFY(saved.value);
    QCOMPARE(saved.value->record(QStringLiteral("standard"), QStringLiteral("wing-cross")),
             (Record{1, 0}));
    QVERIFY(
        out.contains(R"("ended": {"plan": "wing-cross", "outcome": "success", "cause": "goal", )"
                     R"("learned": true})"));
}

void TestLive::oneMemoryPerOpponent()
{
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    QString error;
    QVERIFY(loggen::writeSyntheticGame(log, {}, &error));
    const QString memories = dir.filePath(QStringLiteral("memories"));
    QVERIFY(QDir().mkpath(memories));
    // What the Coach knew of this opponent before: one failure of the plan.
    const QString known = syntheticYellowMemory(memories);
    writeTestFile(known,
                  R"(<coachmemory format="1"><expert name="standard">)"
                  R"(<record key="wing-cross" success="0" failure="1"/></expert></coachmemory>)");
    const quint16 vision = freePort();
    const quint16 referee = freePort();
    QProcess live;
    live.setReadChannel(QProcess::StandardError);
    live.start(QStringLiteral(COACH_BINARY),
               {QStringLiteral("live"), QStringLiteral("--team"), QStringLiteral("blue"),
                QStringLiteral("--planbase"), kPlanbase, QStringLiteral("--vision"),
                QStringLiteral("127.0.0.1:%1").arg(vision), QStringLiteral("--referee"),
                QStringLiteral("127.0.0.1:%1").arg(referee), QStringLiteral("--memory-dir"),
                memories, QStringLiteral("--duration"), QStringLiteral("6")});
    QByteArray err;
    while (!err.contains("listening") && live.waitForReadyRead(10000))
        err += live.readAllStandardError();
    QVERIFY2(err.contains("listening"), err.constData());
    sendLog(log, vision, referee, 4.0); // 3.25 s
    QVERIFY(live.waitForFinished(20000));
    err += live.readAllStandardError();
    QVERIFY2(err.contains("playing Synthetic Yellow"), err.constData());
    const MemoryReadResult saved = readMemoryFile(known);
    QVERIFY(saved.value);
    // The old failure, then this game's success.
    QCOMPARE(saved.value->record(QStringLiteral("standard"), QStringLiteral("wing-cross")),
             (Record{1, 1}));
}

void TestLive::decisionsOverTcp()
{
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    QString error;
    QVERIFY(loggen::writeSyntheticGame(log, {}, &error));
    const quint16 vision = freePort();
    const quint16 referee = freePort();
    const quint16 decisionsPort = freeTcpPort();
    QProcess live;
    startLive(live, local(vision), local(referee),
              {QStringLiteral("--decisions"), QStringLiteral("tcp:127.0.0.1:%1").arg(decisionsPort),
               QStringLiteral("--duration"), QStringLiteral("6")});

    QTcpSocket first;
    first.connectToHost(QHostAddress::LocalHost, decisionsPort);
    QVERIFY(first.waitForConnected(5000));
    QThread::msleep(100);               // let the Coach accept it before the game starts
    sendLog(log, vision, referee, 4.0); // 3.25 s
    QByteArray got;
    while (first.waitForReadyRead(500))
        got += first.readAll();
    // A client that connects late gets the current decision at once.
    QTcpSocket late;
    late.connectToHost(QHostAddress::LocalHost, decisionsPort);
    QVERIFY(late.waitForConnected(5000));
    QVERIFY(late.waitForReadyRead(5000));
    const QByteArray latest = late.readAll();
    QVERIFY(live.waitForFinished(20000));
    QCOMPARE(live.exitCode(), 0);
    QCOMPARE(live.readAllStandardOutput(), QByteArray()); // nothing on stdout

    const ProcessRun replay = replayJson(log);
    QCOMPARE(decisions(got), decisions(replay.out));
    const QList<QByteArray> lines = got.trimmed().split('\n');
    QCOMPARE(latest, lines.last() + '\n');
}

void TestLive::multicastGroups()
{
    // The league's default: vision and referee on multicast groups. Whether
    // this machine loops multicast back to its own sockets is checked first.
    const quint16 vision = freePort();
    const quint16 referee = freePort();
    const QHostAddress visionGroup(QStringLiteral("224.5.23.2"));
    {
        QUdpSocket probe;
        QVERIFY(probe.bind(QHostAddress::AnyIPv4, vision, QUdpSocket::ShareAddress));
        if (!probe.joinMulticastGroup(visionGroup))
            QSKIP("this machine cannot join a multicast group");
        QUdpSocket sender;
        sender.writeDatagram("probe", visionGroup, vision);
        if (!probe.waitForReadyRead(2000))
            QSKIP("this machine does not loop multicast back to its own sockets");
    }
    QProcess live;
    startLive(live, QStringLiteral("224.5.23.2:%1").arg(vision),
              QStringLiteral("224.5.23.1:%1").arg(referee),
              {QStringLiteral("--duration"), QStringLiteral("3")});
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    QString error;
    QVERIFY(loggen::writeSyntheticGame(log, {}, &error));
    ssl::LogReader reader;
    QVERIFY(reader.open(log, &error));
    QUdpSocket sender;
    ssl::LogRecord r;
    int sent[2] = {0, 0};
    while (reader.next(r) && sent[0] + sent[1] < 400) {
        const bool isVision = r.type == 4;
        sender.writeDatagram(
            r.payload,
            QHostAddress(isVision ? QStringLiteral("224.5.23.2") : QStringLiteral("224.5.23.1")),
            isVision ? vision : referee);
        ++sent[isVision ? 0 : 1];
        QThread::usleep(200);
    }
    QVERIFY(live.waitForFinished(20000));
    const QByteArray err = live.readAllStandardError();
    QVERIFY2(err.contains(QStringLiteral("coach live: %1 vision and %2 referee datagrams, 0 bad")
                              .arg(sent[0])
                              .arg(sent[1])
                              .toUtf8()),
             err.constData());
}

// The adaptive options reach the live Coach: with --context it saves the
// records by region (memory format 2) besides the paper's, and decides as
// the replay with the same options.
void TestLive::contextRecordsAreLearntAndSaved()
{
    QTemporaryDir dir;
    QByteArray out;
    playScriptedGame(dir, {QStringLiteral("--context")}, &out);
    if (QTest::currentTestFailed())
        return;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    const QString memory = dir.filePath(QStringLiteral("live.memory.xml"));
    const ProcessRun replay =
        runProcess(QStringLiteral(COACH_BINARY),
                   {QStringLiteral("replay"), log, QStringLiteral("--team"), QStringLiteral("blue"),
                    QStringLiteral("--planbase"), kPlanbase, QStringLiteral("--json"),
                    QStringLiteral("--context")});
    QCOMPARE(replay.code, 0);
    QCOMPARE(decisions(out), decisions(replay.out));

    const MemoryReadResult saved = readMemoryFile(memory);
    QVERIFY(saved.value);
    QCOMPARE(saved.value->record(QStringLiteral("standard"), QStringLiteral("wing-cross")),
             (Record{1, 0}));
    QCOMPARE(saved.value->record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{1, 0}));
    double contexts = 0;
    const auto passes = saved.value->tables().value(QStringLiteral("pass"));
    for (auto r = passes.cbegin(); r != passes.cend(); ++r)
        if (r.key().startsWith(QStringLiteral("pass@")))
            contexts += r.value().success + r.value().failure;
    QCOMPARE(contexts, 1.0);
    QFile file(memory);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.readAll().contains("format=\"2\""));
}

void TestLive::usageErrors_data()
{
    QTest::addColumn<QStringList>("args");
    const QStringList base{QStringLiteral("live"), QStringLiteral("--team"), QStringLiteral("blue"),
                           QStringLiteral("--planbase"), kPlanbase};
    QTest::newRow("no team") << QStringList{QStringLiteral("live"), QStringLiteral("--planbase"),
                                            kPlanbase};
    QTest::newRow("no port") << base + QStringList{QStringLiteral("--vision"),
                                                   QStringLiteral("127.0.0.1")};
    QTest::newRow("bad address") << base + QStringList{QStringLiteral("--referee"),
                                                       QStringLiteral("nowhere:10003")};
    QTest::newRow("port 70000") << base + QStringList{QStringLiteral("--decisions"),
                                                      QStringLiteral("127.0.0.1:70000")};
    QTest::newRow("memory and memory-dir")
        << base + QStringList{QStringLiteral("--memory"), QStringLiteral("m.xml"),
                              QStringLiteral("--memory-dir"), QStringLiteral(".")};
    QTest::newRow("decisions over smtp")
        << base + QStringList{QStringLiteral("--decisions"), QStringLiteral("smtp:1.2.3.4:25")};
    QTest::newRow("tcp without port")
        << base + QStringList{QStringLiteral("--decisions"), QStringLiteral("tcp:127.0.0.1")};
    QTest::newRow("negative step timeout")
        << base + QStringList{QStringLiteral("--step-timeout"), QStringLiteral("-1")};
    QTest::newRow("bad duration") << base + QStringList{QStringLiteral("--duration"),
                                                        QStringLiteral("-1")};
    QTest::newRow("bad selection")
        << base + QStringList{QStringLiteral("--selection"), QStringLiteral("best")};
    QTest::newRow("bad discount") << base + QStringList{QStringLiteral("--discount"),
                                                        QStringLiteral("0")};
    QTest::newRow("no clients") << base + QStringList{QStringLiteral("--max-clients"),
                                                      QStringLiteral("0")};
}

void TestLive::usageErrors()
{
    QFETCH(QStringList, args);
    QCOMPARE(runProcess(QStringLiteral(COACH_BINARY), args).code, 2);
}

void TestLive::memoryDirIsMade()
{
    // The README's `--memory-dir memories`, the folder not there yet.
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    QString error;
    QVERIFY(loggen::writeSyntheticGame(log, {}, &error));
    const QString memories = dir.filePath(QStringLiteral("new/memories"));
    const quint16 vision = freePort();
    const quint16 referee = freePort();
    QProcess live;
    startLive(live, local(vision), local(referee),
              {QStringLiteral("--memory-dir"), memories, QStringLiteral("--duration"),
               QStringLiteral("5")});
    sendLog(log, vision, referee, 4.0);
    QVERIFY(live.waitForFinished(20000));
    const QByteArray err = live.readAllStandardError();
    QCOMPARE(live.exitCode(), 0);
    QVERIFY2(!err.contains("error"), err.constData());
    QCOMPARE(wingCross(syntheticYellowMemory(memories)), (Record{1, 0}));
    QVERIFY2(err.contains("memory saved to " + syntheticYellowMemory(memories).toUtf8()),
             err.constData());
}

void TestLive::memoryDirThatCannotBeMade()
{
    QTemporaryDir dir;
    const QString file = writeTestFile(dir.filePath(QStringLiteral("file")), "x");
    const ProcessRun run = runProcess(
        QStringLiteral(COACH_BINARY),
        {QStringLiteral("live"), QStringLiteral("--team"), QStringLiteral("blue"),
         QStringLiteral("--planbase"), kPlanbase, QStringLiteral("--vision"), local(freePort()),
         QStringLiteral("--referee"), local(freePort()), QStringLiteral("--memory-dir"),
         file + QStringLiteral("/memories"), QStringLiteral("--duration"), QStringLiteral("1")});
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains("error: cannot create the memory folder"), run.err.constData());
    QVERIFY2(!run.err.contains("listening"), run.err.constData()); // never learns into nothing
}

void TestLive::twoLivesAndLearnOnOneMemoryDir()
{
    // Two Coaches on one folder play the same game while `coach learn`
    // counts ten more into the same memory: every count survives.
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    QString error;
    QVERIFY(loggen::writeSyntheticGame(log, {}, &error));
    const QString memories = dir.filePath(QStringLiteral("memories"));
    const QString memory = syntheticYellowMemory(memories);
    QList<QPair<quint16, quint16>> ports;
    QProcess lives[2];
    for (QProcess &live : lives) {
        ports.append({freePort(), freePort()});
        startLive(live, local(ports.back().first), local(ports.back().second),
                  {QStringLiteral("--memory-dir"), memories, QStringLiteral("--duration"),
                   QStringLiteral("6")});
    }
    QProcess learners[10];
    for (QProcess &learn : learners)
        learn.start(QStringLiteral(COACH_BINARY),
                    {QStringLiteral("learn"), memory, QStringLiteral("--planbase"), kPlanbase,
                     QStringLiteral("--plan"), QStringLiteral("wing-cross"),
                     QStringLiteral("--outcome"), QStringLiteral("success")});
    sendLogTo(log, ports, 4.0);
    for (QProcess &learn : learners) {
        QVERIFY(learn.waitForFinished(20000));
        QCOMPARE(learn.exitCode(), 0);
    }
    for (QProcess &live : lives) {
        QVERIFY(live.waitForFinished(20000));
        QCOMPARE(live.exitCode(), 0);
    }
    QCOMPARE(wingCross(memory), (Record{12, 0}));
}

void TestLive::stopsOnSignal_data()
{
    QTest::addColumn<int>("signal");
    QTest::addColumn<QByteArray>("name");
    QTest::newRow("SIGTERM") << int(SIGTERM) << QByteArray("SIGTERM");
    QTest::newRow("SIGINT") << int(SIGINT) << QByteArray("SIGINT");
}

void TestLive::stopsOnSignal()
{
    QFETCH(int, signal);
    QFETCH(QByteArray, name);
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("game.log"));
    QString error;
    QVERIFY(loggen::writeSyntheticGame(log, {}, &error));
    const QString memories = dir.filePath(QStringLiteral("memories"));
    const quint16 vision = freePort();
    const quint16 referee = freePort();
    QProcess live;
    startLive(live, local(vision), local(referee), {QStringLiteral("--memory-dir"), memories});
    sendLog(log, vision, referee, 4.0);
    QThread::msleep(200);
    QCOMPARE(::kill(pid_t(live.processId()), signal), 0);
    QVERIFY(live.waitForFinished(20000));
    const QByteArray err = live.readAllStandardError();
    QCOMPARE(live.exitStatus(), QProcess::NormalExit);
    QCOMPARE(live.exitCode(), 0);
    QVERIFY2(err.contains("coach live: " + name + ", stopping"), err.constData());
    QVERIFY2(err.contains(" referee datagrams, 0 bad, "), err.constData());
    QVERIFY2(err.contains("memory saved to " + syntheticYellowMemory(memories).toUtf8()),
             err.constData());
    QCOMPARE(wingCross(syntheticYellowMemory(memories)), (Record{1, 0}));
}

void TestLive::decisionClientsAreCapped()
{
    const quint16 decisionsPort = freeTcpPort();
    QProcess live;
    startLive(live, local(freePort()), local(freePort()),
              {QStringLiteral("--decisions"), QStringLiteral("tcp:127.0.0.1:%1").arg(decisionsPort),
               QStringLiteral("--max-clients"), QStringLiteral("2"), QStringLiteral("--duration"),
               QStringLiteral("2")});
    QTcpSocket clients[4];
    for (QTcpSocket &client : clients) {
        client.connectToHost(QHostAddress::LocalHost, decisionsPort);
        QVERIFY(client.waitForConnected(5000));
        QThread::msleep(50); // accepted in this order
    }
    // The two past the cap are closed at once; the first two stay.
    QVERIFY(clients[2].waitForDisconnected(5000));
    QVERIFY(clients[3].state() == QAbstractSocket::UnconnectedState ||
            clients[3].waitForDisconnected(5000));
    QVERIFY(!clients[0].waitForDisconnected(300));
    QCOMPARE(clients[1].state(), QAbstractSocket::ConnectedState);
    QVERIFY(live.waitForFinished(20000));
    QCOMPARE(live.exitCode(), 0);
    const QByteArray err = live.readAllStandardError();
    QVERIFY2(err.contains("decision clients: 2 connected, 2 refused, 0 dropped"), err.constData());
}

// `coach replay LOG --send V,R --speed 10`: every vision record to V and
// every referee record to R, in the log's order, ten times as fast as
// they were received.
void TestLive::replaySendsTheLog()
{
    QTemporaryDir dir;
    const QString log = scriptedGame(dir);
    QString error;
    QList<QByteArray> wantVision, wantReferee;
    double logSeconds = 0;
    {
        ssl::LogReader reader;
        QVERIFY2(reader.open(log, &error), qPrintable(error));
        ssl::LogRecord r;
        std::optional<std::int64_t> first;
        while (reader.next(r)) {
            first = first.value_or(r.timestampNs);
            logSeconds = double(r.timestampNs - *first) * 1e-9;
            if (r.type == 2 || r.type == 4)
                wantVision << r.payload;
            else if (r.type == 3)
                wantReferee << r.payload;
        }
    }
    QVERIFY(logSeconds > 10);
    QVERIFY(!wantVision.isEmpty() && !wantReferee.isEmpty());

    QUdpSocket vision, referee;
    for (QUdpSocket *s : {&vision, &referee}) {
        QVERIFY(s->bind(QHostAddress::LocalHost, 0));
        s->setSocketOption(QAbstractSocket::ReceiveBufferSizeSocketOption, 4 << 20);
    }
    QProcess sender;
    sender.start(QStringLiteral(COACH_BINARY),
                 {QStringLiteral("replay"), log, QStringLiteral("--send"),
                  local(vision.localPort()) + u',' + local(referee.localPort()),
                  QStringLiteral("--speed"), QStringLiteral("10")});
    QVERIFY(sender.waitForStarted());
    QList<QByteArray> gotVision, gotReferee;
    QElapsedTimer clock;
    qint64 firstNs = -1, lastNs = -1;
    const auto drain = [&](QUdpSocket &s, QList<QByteArray> &into) {
        while (s.hasPendingDatagrams()) {
            QByteArray d(int(s.pendingDatagramSize()), Qt::Uninitialized);
            d.resize(s.readDatagram(d.data(), d.size()));
            into << d;
            if (firstNs < 0) {
                clock.start();
                firstNs = 0;
            }
            lastNs = clock.nsecsElapsed();
        }
    };
    QElapsedTimer limit;
    limit.start();
    while (sender.state() != QProcess::NotRunning && limit.elapsed() < 30000) {
        vision.waitForReadyRead(5);
        drain(vision, gotVision);
        drain(referee, gotReferee);
        sender.waitForFinished(0);
    }
    QVERIFY(sender.state() == QProcess::NotRunning || sender.waitForFinished(10000));
    QThread::msleep(50);
    drain(vision, gotVision);
    drain(referee, gotReferee);
    QCOMPARE(sender.exitCode(), 0);
    QVERIFY2(sender.readAllStandardOutput().isEmpty(), "--send writes nothing to stdout");
    const QByteArray said = sender.readAllStandardError();
    QVERIFY2(
        said.contains(QStringLiteral("sent %1 vision datagrams").arg(wantVision.size()).toUtf8()),
        said.constData());
    QCOMPARE(gotVision.size(), wantVision.size());
    QCOMPARE(gotReferee.size(), wantReferee.size());
    QVERIFY(gotVision == wantVision);
    QVERIFY(gotReferee == wantReferee);
    // About a tenth of the log's time: a loose bound, the machine may be busy.
    const double seconds = double(lastNs) * 1e-9;
    QVERIFY2(seconds > 0.7 * logSeconds / 10 && seconds < logSeconds / 10 + 3,
             qPrintable(
                 QStringLiteral("%1 s for a %2 s log at --speed 10").arg(seconds).arg(logSeconds)));
}

// What a team does with --send: play a log into a running `coach live`,
// which then decides as `coach replay --json` does over the same log.
void TestLive::replaySendIntoLive()
{
    QTemporaryDir dir;
    const QString log = scriptedGame(dir);
    const quint16 vision = freePort();
    const quint16 referee = freePort();
    QProcess live;
    startLive(live, local(vision), local(referee), {});
    const ProcessRun sent = runProcess(QStringLiteral(COACH_BINARY),
                                       {QStringLiteral("replay"), log, QStringLiteral("--send"),
                                        local(vision) + u',' + local(referee),
                                        QStringLiteral("--speed"), QStringLiteral("2")});
    QCOMPARE(sent.code, 0);
    QThread::msleep(300); // the last datagrams through coach live
    live.terminate();
    QVERIFY(live.waitForFinished(10000));
    QCOMPARE(live.exitCode(), 0);
    const QByteArray out = live.readAllStandardOutput();

    const ProcessRun replay = replayJson(log);
    QCOMPARE(replay.code, 0);
    QCOMPARE(decisions(out), decisions(replay.out));
    QCOMPARE(decisions(out).size(), 17);
}

QTEST_GUILESS_MAIN(TestLive)
#include "tst_live.moc"
