// SPDX-License-Identifier: GPL-3.0-or-later
// `coach play` and `coach simulate --physics` end to end: the JSON lines of
// docs/cli.md, the text report, the same seed giving the same log byte for
// byte, a recorded log that `coach replay` reads, every cause produced and
// learned into the memory, and the errors.
#include "causescenes.h"
#include "engine/io/memoryio.h"
#include "engine/io/planbasewriter.h"
#include "engine/io/situationio.h"
#include "processrun.h"

#include <QJsonArray>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace sc;
using namespace sc::test;

namespace {

QString source(const char *path)
{
    return QStringLiteral(SC_SOURCE_DIR "/") + QLatin1String(path);
}

ProcessRun coach(const QStringList &args)
{
    return runProcess(QStringLiteral(COACH_BINARY), args);
}

QList<QJsonObject> jsonLines(const QByteArray &out)
{
    QList<QJsonObject> lines;
    for (const QByteArray &line : out.split('\n'))
        if (!line.isEmpty())
            lines << QJsonDocument::fromJson(line).object();
    return lines;
}

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// The output without its one number that is no game's: wall_seconds.
QByteArray withoutWallTime(QByteArray out)
{
    static const QRegularExpression wall(QStringLiteral("\"wall_seconds\": [0-9.e-]+"));
    return QString::fromUtf8(out).replace(wall, QString()).toUtf8();
}

} // namespace

class TestSimPlay : public QObject
{
    Q_OBJECT

private slots:
    void jsonLinesOfTheContract();
    void textReport();
    void sameSeedSameLog();
    void recordedLogReplays();
    void everyCauseIsProducedAndLearned_data();
    void everyCauseIsProducedAndLearned();
    void simulateInPhysics();
    void planNotApplicable();
    void usageErrors_data();
    void usageErrors();

private:
    QTemporaryDir mDir;
    const QString mPlanbase = source("planbases/paper-fig6.planbase.xml");
    const QString mSituation = source("planbases/situations/paper-fig6.situation.xml");
};

void TestSimPlay::jsonLinesOfTheContract()
{
    const ProcessRun r =
        coach({QStringLiteral("play"), mPlanbase, mSituation, QStringLiteral("--episodes"),
               QStringLiteral("6"), QStringLiteral("--seed"), QStringLiteral("3"),
               QStringLiteral("--json")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QList<QByteArray> raw = r.out.trimmed().split('\n');
    QCOMPARE(raw.size(), 7);
    // The keys in the documented order.
    static const QRegularExpression episode(QStringLiteral(
        "^\\{\"episode\": \\d+, \"plan\": \"[^\"]+\", \"variant\": \\d+, \"outcome\": "
        "\"(success|failed)\", \"cause\": \"[a-z]+\", \"step\": \\d+, \"action\": \\d+, "
        "\"seconds\": [0-9.]+\\}$"));
    const QList<QJsonObject> lines = jsonLines(r.out);
    for (int i = 0; i < 6; ++i) {
        QVERIFY2(episode.match(QString::fromUtf8(raw[i])).hasMatch(), raw[i].constData());
        QCOMPARE(lines[i].value(QStringLiteral("episode")).toInt(), i + 1);
        QVERIFY(lines[i].value(QStringLiteral("seconds")).toDouble() > 0);
    }
    QVERIFY2(raw[6].startsWith("{\"summary\": {\"episodes\": 6, \"game_seconds\": "),
             raw[6].constData());
    const QJsonObject summary = lines[6].value(QStringLiteral("summary")).toObject();
    QVERIFY(summary.value(QStringLiteral("wall_seconds")).toDouble() >= 0);
    const QJsonObject plans = summary.value(QStringLiteral("plans")).toObject();
    int picked = 0, succeeded = 0;
    for (const QString &plan : plans.keys()) {
        const QJsonObject p = plans.value(plan).toObject();
        picked += p.value(QStringLiteral("picked")).toInt();
        succeeded += p.value(QStringLiteral("succeeded")).toInt();
        int causes = 0;
        for (const QJsonValue &n : p.value(QStringLiteral("causes")).toObject())
            causes += n.toInt();
        QCOMPARE(causes, p.value(QStringLiteral("picked")).toInt());
    }
    QCOMPARE(picked, 6);
    int successes = 0;
    for (int i = 0; i < 6; ++i)
        successes += lines[i].value(QStringLiteral("outcome")).toString() == u"success";
    QCOMPARE(succeeded, successes);
    // The plans in planbase order (A before B), picked at least once.
    QVERIFY(raw[6].indexOf("\"A\"") < raw[6].indexOf("\"B\"") || !plans.contains(u"A") ||
            !plans.contains(u"B"));
}

void TestSimPlay::textReport()
{
    const ProcessRun r =
        coach({QStringLiteral("play"), mPlanbase, mSituation, QStringLiteral("--episodes"),
               QStringLiteral("3"), QStringLiteral("--plan"), QStringLiteral("B")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QString out = QString::fromUtf8(r.out);
    QVERIFY2(out.startsWith(QStringLiteral("episode 1: B (variant 1) ")), r.out.constData());
    QVERIFY2(out.contains(QStringLiteral("\n3 episodes, ")), r.out.constData());
    QVERIFY2(out.contains(QStringLiteral("\nB: picked 3, succeeded ")), r.out.constData());
    QVERIFY(!out.contains(QStringLiteral("\nA: ")));
}

void TestSimPlay::sameSeedSameLog()
{
    const auto play = [&](const char *seed, const QString &log) {
        return coach({QStringLiteral("play"), mPlanbase, mSituation, QStringLiteral("--episodes"),
                      QStringLiteral("4"), QStringLiteral("--seed"), QLatin1String(seed),
                      QStringLiteral("--record"), log, QStringLiteral("--json")});
    };
    const QString a = mDir.filePath(QStringLiteral("a.log")),
                  b = mDir.filePath(QStringLiteral("b.log")),
                  c = mDir.filePath(QStringLiteral("c.log"));
    const ProcessRun ra = play("11", a), rb = play("11", b), rc = play("12", c);
    QVERIFY2(ra.code == 0 && rb.code == 0 && rc.code == 0, ra.err.constData());
    QCOMPARE(withoutWallTime(ra.out), withoutWallTime(rb.out));
    QVERIFY(readAll(a).size() > 10000);
    QVERIFY(readAll(a) == readAll(b));
    QVERIFY(readAll(a) != readAll(c));
}

void TestSimPlay::recordedLogReplays()
{
    const QString log = mDir.filePath(QStringLiteral("replayed.log.gz"));
    const ProcessRun played =
        coach({QStringLiteral("play"), mPlanbase, mSituation, QStringLiteral("--episodes"),
               QStringLiteral("3"), QStringLiteral("--record"), log});
    QVERIFY2(played.code == 0, played.err.constData());
    const ProcessRun r =
        coach({QStringLiteral("replay"), log, QStringLiteral("--team"), QStringLiteral("blue"),
               QStringLiteral("--planbase"), mPlanbase, QStringLiteral("--json")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QList<QJsonObject> lines = jsonLines(r.out);
    QVERIFY(lines.size() > 10);
    const QJsonObject summary = lines.last().value(QStringLiteral("summary")).toObject();
    QCOMPARE(summary.value(QStringLiteral("bad")).toInt(), 0);
    QVERIFY(summary.value(QStringLiteral("vision_frames")).toInt() > 3 * 60);
    // The replayed Coach sees play running and our ball carrier: it picks plans.
    int picked = 0, running = 0;
    for (const QJsonValue &p : summary.value(QStringLiteral("plans")).toObject())
        picked += p.toObject().value(QStringLiteral("picked")).toInt();
    for (const QJsonObject &l : lines)
        running += l.value(QStringLiteral("command")).toString() == u"FORCE_START";
    QVERIFY2(picked >= 3, r.out.right(2000).constData());
    QVERIFY(running > 0);
}

void TestSimPlay::everyCauseIsProducedAndLearned_data()
{
    QTest::addColumn<int>("scene");
    const std::vector<CauseScene> scenes = causeScenes();
    for (int i = 0; i < int(scenes.size()); ++i)
        QTest::newRow(qPrintable(scenes[std::size_t(i)].cause)) << i;
}

void TestSimPlay::everyCauseIsProducedAndLearned()
{
    QFETCH(int, scene);
    const CauseScene s = causeScenes()[std::size_t(scene)];
    const QString dir = mDir.filePath(s.cause);
    const Planbase pb{s.cause, {}, std::nullopt, {s.plan}};
    const QString planbase =
        writeTestFile(dir + QStringLiteral("/p.planbase.xml"), writePlanbase(pb));
    const QString situation =
        writeTestFile(dir + QStringLiteral("/s.situation.xml"), writeSituation(s.situation));
    const QString memory = dir + QStringLiteral("/m.memory.xml");
    const ProcessRun r =
        coach({QStringLiteral("play"), planbase, situation, QStringLiteral("--episodes"),
               QStringLiteral("3"), QStringLiteral("--memory"), memory, QStringLiteral("--learn"),
               QStringLiteral("--step-timeout"), QString::number(s.stepTimeout),
               QStringLiteral("--json")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QList<QJsonObject> lines = jsonLines(r.out);
    QCOMPARE(lines.size(), 4);
    // The episodes are seeded: which end how is the same on every run. The
    // scene's cause ends most of them; each end is learned.
    int byCause = 0, failures = 0;
    for (int i = 0; i < 3; ++i) {
        byCause += lines[i].value(QStringLiteral("cause")).toString() == s.cause;
        failures += lines[i].value(QStringLiteral("outcome")).toString() == u"failed";
    }
    QVERIFY2(byCause >= 2, r.out.constData());
    const MemoryReadResult m = readMemoryFile(memory);
    QVERIFY(m.value);
    const Record standard = m.value->record(QStringLiteral("standard"), s.cause);
    QCOMPARE(standard.failure, double(failures));
    QCOMPARE(standard.success, double(3 - failures));
    const bool success = s.cause == u"goal" || s.cause == u"completed";
    QVERIFY((success ? standard.success : standard.failure) >= byCause);
}

void TestSimPlay::simulateInPhysics()
{
    const ProcessRun r =
        coach({QStringLiteral("simulate"), mPlanbase, mSituation, QStringLiteral("--opponent"),
               source("planbases/opponents/weak-keeper.opponent.xml"), QStringLiteral("--episodes"),
               QStringLiteral("10"), QStringLiteral("--physics"), QStringLiteral("--json")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject report = r.json();
    QCOMPARE(report.value(QStringLiteral("episodes")).toInt(), 10);
    QVERIFY(!report.contains(QStringLiteral("oracle_rate")));
    QCOMPARE(report.value(QStringLiteral("windows")).toArray().size(), 5);
    int chosen = 0;
    for (const QJsonValue &p : report.value(QStringLiteral("plans")).toArray())
        chosen += p.toObject().value(QStringLiteral("chosen")).toInt();
    QCOMPARE(chosen, 10);
    // The same seed plays the same episodes.
    const ProcessRun again =
        coach({QStringLiteral("simulate"), mPlanbase, mSituation, QStringLiteral("--opponent"),
               source("planbases/opponents/weak-keeper.opponent.xml"), QStringLiteral("--episodes"),
               QStringLiteral("10"), QStringLiteral("--physics"), QStringLiteral("--json")});
    QCOMPARE(again.out, r.out);
}

void TestSimPlay::planNotApplicable()
{
    // Four plans apply on the left wing; the central build-up does not.
    const ProcessRun r =
        coach({QStringLiteral("play"), source("planbases/ssl-offense.planbase.xml"),
               source("planbases/situations/left-wing-attack.situation.xml"),
               QStringLiteral("--plan"), QStringLiteral("central-buildup-through-pivot")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("error: plan 'central-buildup-through-pivot' is not applicable"),
             r.err.constData());
    QVERIFY(r.out.isEmpty());
    const ProcessRun unknown = coach({QStringLiteral("play"), mPlanbase, mSituation,
                                      QStringLiteral("--plan"), QStringLiteral("nonesuch")});
    QCOMPARE(unknown.code, 1);
    QVERIFY2(unknown.err.contains("no plan 'nonesuch'"), unknown.err.constData());
    // No plan of the paper's applies in the central build-up: nothing to play.
    const ProcessRun none = coach({QStringLiteral("play"), mPlanbase,
                                   source("planbases/situations/central-buildup.situation.xml")});
    QCOMPARE(none.code, 1);
    QVERIFY2(none.err.contains("no plan is applicable"), none.err.constData());
}

void TestSimPlay::usageErrors_data()
{
    QTest::addColumn<QStringList>("options");
    QTest::newRow("episodes 0") << QStringList{QStringLiteral("--episodes"), QStringLiteral("0")};
    QTest::newRow("policy oracle")
        << QStringList{QStringLiteral("--policy"), QStringLiteral("oracle")};
    QTest::newRow("learn without memory") << QStringList{QStringLiteral("--learn")};
    QTest::newRow("step-timeout x")
        << QStringList{QStringLiteral("--step-timeout"), QStringLiteral("x")};
    QTest::newRow("seed -1") << QStringList{QStringLiteral("--seed"), QStringLiteral("-1")};
    QTest::newRow("unknown option") << QStringList{QStringLiteral("--fast")};
    QTest::newRow("bad selection")
        << QStringList{QStringLiteral("--selection"), QStringLiteral("best")};
}

void TestSimPlay::usageErrors()
{
    QFETCH(QStringList, options);
    const ProcessRun r =
        coach(QStringList{QStringLiteral("play"), mPlanbase, mSituation} + options);
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains("coach play"), r.err.constData());
    QVERIFY(r.out.isEmpty());
}

QTEST_GUILESS_MAIN(TestSimPlay)
#include "tst_sim_play.moc"
