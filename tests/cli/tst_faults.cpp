// SPDX-License-Identifier: GPL-3.0-or-later
// Fault injection on the real binaries: a full disk and a read-only
// directory through the LD_PRELOAD shim tests/faultinject/failwrite.c (no
// privileges needed), a really full tmpfs where a user namespace allows
// one, concurrent learners, stale or held locks, and kill -9 amid a save.
#include "engine/io/memoryio.h"
#include "processrun.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLockFile>
#include <QProcess>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QThread>

#include <QTest>

#include <sys/stat.h>
#include <unistd.h>

using sc::test::ProcessRun;
using sc::test::runProcess;
using sc::test::writeTestFile;

class TestFaults : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void learnOnFullDisk_data();
    void learnOnFullDisk();
    void lockOnFullDisk();
    void learnOnFullTmpfs();
    void learnInReadOnlyDirectory();
    void saveInReadOnlyDirectory();
    void planbaseOnFullDisk();
    void concurrentLearners();
    void heldLockTimesOut();
    void staleLockIsTakenOver();
    void killDuringSave();
    void killAtRandomMoments();

private:
    using Run = ProcessRun;
    Run run(const QString &program, const QStringList &args, const QStringList &faults = {}) const;
    Run learn(const QString &memory, const QStringList &faults = {},
              const QStringList &extra = {}) const;
    QString writeFile(const QString &name, const QByteArray &data) const;
    static QByteArray readFile(const QString &path);
    static QByteArray memoryWithRecords(int records);
    QString fig6() const
    {
        return QStringLiteral(SC_SOURCE_DIR "/planbases/paper-fig6.planbase.xml");
    }

    QTemporaryDir mDir;
};

TestFaults::Run TestFaults::run(const QString &program, const QStringList &args,
                                const QStringList &faults) const
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (!faults.isEmpty()) {
        env.insert(QStringLiteral("LD_PRELOAD"), QStringLiteral(FAILWRITE_LIBRARY));
        for (const QString &f : faults)
            env.insert(f.section(QLatin1Char('='), 0, 0), f.section(QLatin1Char('='), 1));
    }
    return runProcess(program, args, env);
}

TestFaults::Run TestFaults::learn(const QString &memory, const QStringList &faults,
                                  const QStringList &extra) const
{
    return run(QStringLiteral(COACH_BINARY),
               QStringList{QStringLiteral("learn"), memory, QStringLiteral("--planbase"), fig6(),
                           QStringLiteral("--plan"), QStringLiteral("A"),
                           QStringLiteral("--outcome"), QStringLiteral("success")} +
                   extra,
               faults);
}

QString TestFaults::writeFile(const QString &name, const QByteArray &data) const
{
    return writeTestFile(mDir.filePath(name), data);
}

QByteArray TestFaults::readFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<missing>");
}

/// A valid memory of about 70 bytes a record.
QByteArray TestFaults::memoryWithRecords(int records)
{
    QByteArray xml = "<coachmemory format=\"1\">\n  <expert name=\"standard\">\n";
    for (int i = 0; i < records; ++i)
        xml += "    <record key=\"plan-" + QByteArray::number(i) + "\" success=\"" +
               QByteArray::number(i) + "\" failure=\"1\"/>\n";
    return xml + "  </expert>\n</coachmemory>\n";
}

void TestFaults::initTestCase()
{
    QVERIFY(mDir.isValid());
    QVERIFY(QFile::exists(QStringLiteral(COACH_BINARY)));
    QVERIFY(QFile::exists(QStringLiteral(FAILWRITE_LIBRARY)));
    // The shim must really bite, or every test below would pass vacuously.
    const QString probe = writeFile(QStringLiteral("probe.memory.xml"), memoryWithRecords(1));
    const Run r = learn(probe, {QStringLiteral("SC_FAIL_WRITE_AFTER=0")});
    QVERIFY2(r.code == 1, r.err.constData());
}

void TestFaults::learnOnFullDisk_data()
{
    QTest::addColumn<int>("records");
    QTest::addColumn<QStringList>("faults");
    const QString skipLock = QStringLiteral("SC_FAIL_SKIP=.lock");
    for (int records : {3, 600}) { // under and well over Qt's 16 KiB write buffer
        const QByteArray size = records < 10 ? "small" : "large";
        QTest::newRow(size + ", no byte fits")
            << records << QStringList{skipLock, QStringLiteral("SC_FAIL_WRITE_AFTER=0")};
        QTest::newRow(size + ", cut off mid-record")
            << records << QStringList{skipLock, QStringLiteral("SC_FAIL_WRITE_AFTER=100")};
        QTest::newRow(size + ", first write call")
            << records << QStringList{skipLock, QStringLiteral("SC_FAIL_WRITE_CALL=1")};
        QTest::newRow(size + ", at the sync")
            << records << QStringList{skipLock, QStringLiteral("SC_FAIL_FSYNC=1")};
    }
}

void TestFaults::learnOnFullDisk()
{
    QFETCH(int, records);
    QFETCH(QStringList, faults);
    const QString dir =
        QStringLiteral("full-%1")
            .arg(QLatin1String(QTest::currentDataTag()))
            .replace(QRegularExpression(QStringLiteral("[^a-z0-9-]")), QStringLiteral("-"));
    const QByteArray original = memoryWithRecords(records);
    QCOMPARE(original.size() > 16 * 1024, records > 10);
    const QString memory = writeFile(dir + QStringLiteral("/m.memory.xml"), original);

    const Run r = learn(memory, faults);
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains((memory + QStringLiteral(": error: No space left on device")).toUtf8()),
             r.err.constData());
    QVERIFY2(!r.err.contains("Unknown error"), r.err.constData());
    QCOMPARE(readFile(memory), original);
    // No temporary file and no lock is left behind.
    QCOMPARE(QDir(mDir.filePath(dir)).entryList(QDir::Files),
             QStringList{QStringLiteral("m.memory.xml")});

    // The same learn on a disk with room succeeds and is readable.
    const Run ok = learn(memory);
    QVERIFY2(ok.code == 0, ok.err.constData());
    QVERIFY(readFile(memory).contains("key=\"A\" success=\"1\""));
}

void TestFaults::lockOnFullDisk()
{
    const QByteArray original = memoryWithRecords(3);
    const QString memory = writeFile(QStringLiteral("lockfull/m.memory.xml"), original);
    const Run r = learn(memory, {QStringLiteral("SC_FAIL_WRITE_AFTER=0")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("m.memory.xml.lock: No space left on device"), r.err.constData());
    QCOMPARE(readFile(memory), original);
    QCOMPARE(QDir(mDir.filePath(QStringLiteral("lockfull"))).entryList(QDir::Files),
             QStringList{QStringLiteral("m.memory.xml")});
}

// A real full file system where one can be had without privileges: a small
// tmpfs in a user and mount namespace of its own (unshare -rm). The disk is
// filled but for one page, which the lock file takes; the save then finds
// no room at all.
void TestFaults::learnOnFullTmpfs()
{
    if (QProcess::execute(QStringLiteral("unshare"),
                          {QStringLiteral("-rm"), QStringLiteral("true")}) != 0)
        QSKIP("no unshare -rm here (user namespaces off): the shim tests stand in");
    const QByteArray original = memoryWithRecords(3);
    const QString source = writeFile(QStringLiteral("tmpfs-source.memory.xml"), original);
    const QString mount = mDir.filePath(QStringLiteral("tmpfs"));
    QVERIFY(QDir().mkpath(mount));
    const QString script = QStringLiteral(
        "set -e; d=\"$1\"; mount -t tmpfs -o size=64k tmpfs \"$d\"; "
        "cp \"$2\" \"$d/m.memory.xml\"; head -c 4096 /dev/zero > \"$d/spare\"; "
        "head -c 1048576 /dev/zero > \"$d/fill\" 2>/dev/null || true; rm \"$d/spare\"; "
        "set +e; \"$3\" learn \"$d/m.memory.xml\" --planbase \"$4\" --plan A --outcome success; "
        "echo \"rc=$?\"; cmp -s \"$d/m.memory.xml\" \"$2\" && echo unchanged; ls \"$d\"");
    const Run r =
        run(QStringLiteral("unshare"),
            {QStringLiteral("-rm"), QStringLiteral("/bin/sh"), QStringLiteral("-c"), script,
             QStringLiteral("sh"), mount, source, QStringLiteral(COACH_BINARY), fig6()});
    if (r.out.isEmpty() && r.err.contains("mount"))
        QSKIP(qPrintable(QStringLiteral("cannot mount a tmpfs here: ") + QString::fromUtf8(r.err)));
    QVERIFY2(r.out.contains("rc=1"), (r.out + r.err).constData());
    QVERIFY2(r.out.contains("unchanged"), (r.out + r.err).constData());
    QVERIFY2(r.err.contains("m.memory.xml: error: No space left on device"), r.err.constData());
    QVERIFY2(!r.err.contains("Unknown error"), r.err.constData());
    // Nothing but the memory and the filler is left: no temporary, no lock.
    QVERIFY2(!r.out.contains(".lock") && !r.out.contains("m.memory.xml."), r.out.constData());
}

void TestFaults::learnInReadOnlyDirectory()
{
    const QByteArray original = memoryWithRecords(3);
    const QString memory = writeFile(QStringLiteral("readonly/m.memory.xml"), original);
    const QString dir = mDir.filePath(QStringLiteral("readonly"));
    QVERIFY(::chmod(QFile::encodeName(dir).constData(), 0555) == 0);
    // root ignores the mode; the shim then denies creating files there.
    const Run r = learn(memory, {QStringLiteral("SC_FAIL_CREATE_IN=") + dir});
    ::chmod(QFile::encodeName(dir).constData(), 0755);
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains((memory + QStringLiteral(": error: ")).toUtf8()), r.err.constData());
    QVERIFY2(r.err.contains("Permission denied"), r.err.constData());
    QCOMPARE(readFile(memory), original);
    QCOMPARE(QDir(dir).entryList(QDir::Files), QStringList{QStringLiteral("m.memory.xml")});
}

void TestFaults::saveInReadOnlyDirectory()
{
    // The lock is allowed; the save's temporary file is not.
    const QByteArray original = memoryWithRecords(3);
    const QString memory = writeFile(QStringLiteral("rosave/m.memory.xml"), original);
    const QString dir = mDir.filePath(QStringLiteral("rosave"));
    const QString gen = QStringLiteral(PLANBASEGEN_BINARY);
    const QString planbase = writeFile(QStringLiteral("rosave/p.planbase.xml"), "old");
    QVERIFY(::chmod(QFile::encodeName(dir).constData(), 0555) == 0);
    const Run r = run(
        gen, {QStringLiteral("--plans"), QStringLiteral("3"), QStringLiteral("--output"), planbase},
        {QStringLiteral("SC_FAIL_CREATE_IN=") + dir});
    ::chmod(QFile::encodeName(dir).constData(), 0755);
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains((planbase + QStringLiteral(": error: Permission denied")).toUtf8()),
             r.err.constData());
    QCOMPARE(readFile(planbase), QByteArray("old"));
    QCOMPARE(readFile(memory), original);
}

void TestFaults::planbaseOnFullDisk()
{
    const QString planbase = writeFile(QStringLiteral("pbfull/p.planbase.xml"), "old");
    for (const char *fault : {"SC_FAIL_WRITE_AFTER=0", "SC_FAIL_WRITE_AFTER=5000",
                              "SC_FAIL_WRITE_CALL=1", "SC_FAIL_FSYNC=1"}) {
        const Run r = run(
            QStringLiteral(PLANBASEGEN_BINARY),
            {QStringLiteral("--plans"), QStringLiteral("50"), QStringLiteral("--output"), planbase},
            {QString::fromLatin1(fault)});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains(
                     (planbase + QStringLiteral(": error: No space left on device")).toUtf8()),
                 r.err.constData());
        QCOMPARE(readFile(planbase), QByteArray("old"));
    }
    QCOMPARE(QDir(mDir.filePath(QStringLiteral("pbfull"))).entryList(QDir::Files),
             QStringList{QStringLiteral("p.planbase.xml")});
}

void TestFaults::concurrentLearners()
{
    // Two shells, each running `coach learn` N times on one memory: with the
    // lock every update counts.
    constexpr int kRuns = 200;
    const QString memory = mDir.filePath(QStringLiteral("shared.memory.xml"));
    const QString script =
        QStringLiteral("i=0; fails=0; while [ $i -lt %1 ]; do "
                       "\"$0\" learn \"$1\" --planbase \"$2\" --plan A --outcome success "
                       ">/dev/null || fails=$((fails+1)); i=$((i+1)); done; exit $fails")
            .arg(kRuns);
    QProcess a, b;
    for (QProcess *p : {&a, &b})
        p->start(QStringLiteral("/bin/sh"),
                 {QStringLiteral("-c"), script, QStringLiteral(COACH_BINARY), memory, fig6()});
    for (QProcess *p : {&a, &b}) {
        QVERIFY(p->waitForFinished(600000));
        QCOMPARE(p->exitCode(), 0);
    }
    const QByteArray xml = readFile(memory);
    for (const char *record : {"key=\"A\"", "key=\"dribble\"", "key=\"pass\"", "key=\"goalshot\""})
        QVERIFY2(xml.contains(record + QByteArray(" success=\"") + QByteArray::number(2 * kRuns) +
                              "\" failure=\"0\""),
                 xml.constData());
    QVERIFY(!QFile::exists(memory + QStringLiteral(".lock")));
}

void TestFaults::heldLockTimesOut()
{
    const QByteArray original = memoryWithRecords(3);
    const QString memory = writeFile(QStringLiteral("held/m.memory.xml"), original);
    QLockFile lock(memory + QStringLiteral(".lock"));
    QVERIFY(lock.tryLock(0));
    const Run r = learn(memory, {}, {QStringLiteral("--lock-timeout"), QStringLiteral("1")});
    QCOMPARE(r.code, 1);
    const QString expected =
        QStringLiteral("%1: error: locked by another process (pid %2) for more than 1 s")
            .arg(memory)
            .arg(QCoreApplication::applicationPid());
    QVERIFY2(r.err.contains(expected.toUtf8()), r.err.constData());
    QCOMPARE(readFile(memory), original);
    lock.unlock();
    QCOMPARE(learn(memory).code, 0);
}

void TestFaults::staleLockIsTakenOver()
{
    // A learner killed while it held the lock leaves its lock file behind.
    const QByteArray original = memoryWithRecords(3);
    const QString memory = writeFile(QStringLiteral("stale/m.memory.xml"), original);
    QProcess gone;
    gone.start(QStringLiteral("/bin/sh"), {QStringLiteral("-c"), QStringLiteral("echo $$")});
    QVERIFY(gone.waitForFinished());
    const qint64 deadPid = gone.readAllStandardOutput().trimmed().toLongLong();
    QVERIFY(deadPid > 0);
    QLockFile probe(mDir.filePath(QStringLiteral("probe.lock")));
    QVERIFY(probe.tryLock(0));
    QByteArray contents = readFile(mDir.filePath(QStringLiteral("probe.lock")));
    probe.unlock();
    // Same format as a real lock file, with the dead learner's pid.
    contents = QByteArray::number(deadPid) + contents.mid(contents.indexOf('\n'));
    writeFile(QStringLiteral("stale/m.memory.xml.lock"), contents);
    const Run r = learn(memory, {}, {QStringLiteral("--lock-timeout"), QStringLiteral("2")});
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY(readFile(memory).contains("key=\"A\" success=\"1\""));
    QVERIFY(!QFile::exists(memory + QStringLiteral(".lock")));
}

/// kill -9 amid the write of a memory and of a planbase (a slow disk from
/// the shim, so that the kill lands while the new file is half written):
/// the old file stays byte for byte, no temporary file is left, and the
/// next `coach learn` takes over the dead process's lock.
void TestFaults::killDuringSave()
{
    const QByteArray original = memoryWithRecords(2000); // about 140 KB: 35 slow writes
    const QString memory = writeFile(QStringLiteral("killed/m.memory.xml"), original);
    const QString planbase = writeFile(QStringLiteral("killed/p.planbase.xml"), "old");
    const QString mark = mDir.filePath(QStringLiteral("save-started"));
    QRandomGenerator rng(7);
    for (int round = 0; round < 6; ++round) {
        const bool learning = round % 2 == 0;
        QFile::remove(mark);
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("LD_PRELOAD"), QStringLiteral(FAILWRITE_LIBRARY));
        // 20 ms a 4 KiB write: the save takes some 0.7 s, far longer than it
        // takes to see the mark and sleep, even on a loaded machine.
        env.insert(QStringLiteral("SC_SLOW_WRITE"), QStringLiteral("20000"));
        env.insert(QStringLiteral("SC_SLOW_WRITE_MARK"), mark);
        env.insert(QStringLiteral("SC_FAIL_SKIP"),
                   QStringLiteral(".lock")); // the save, not the lock
        QProcess p;
        p.setProcessEnvironment(env);
        if (learning)
            p.start(QStringLiteral(COACH_BINARY),
                    {QStringLiteral("learn"), memory, QStringLiteral("--planbase"), fig6(),
                     QStringLiteral("--plan"), QStringLiteral("A"), QStringLiteral("--outcome"),
                     QStringLiteral("success")});
        else
            p.start(QStringLiteral(PLANBASEGEN_BINARY),
                    {QStringLiteral("--plans"), QStringLiteral("150"), QStringLiteral("--output"),
                     planbase});
        QVERIFY(p.waitForStarted());
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(mark), 30000);
        QThread::msleep(rng.bounded(60));
        QCOMPARE(p.state(), QProcess::Running); // still saving: the kill lands mid-write
        p.kill();                               // SIGKILL
        QVERIFY(p.waitForFinished());
        QCOMPARE(p.exitStatus(), QProcess::CrashExit);
        QCOMPARE(readFile(memory), original);
        QCOMPARE(readFile(planbase), QByteArray("old"));
    }
    const QStringList left = QDir(mDir.filePath(QStringLiteral("killed"))).entryList(QDir::Files);
    const QSet<QString> expected{QStringLiteral("m.memory.xml"),
                                 QStringLiteral("m.memory.xml.lock"),
                                 QStringLiteral("p.planbase.xml")};
    for (const QString &f : left)
        QVERIFY2(expected.contains(f), qPrintable(left.join(QLatin1Char(' '))));
    QCOMPARE(learn(memory).code, 0);
    QVERIFY(readFile(memory).contains("key=\"A\" success=\"1\" failure=\"0\""));
    QVERIFY(!QFile::exists(memory + QStringLiteral(".lock")));
}

/// kill -9 at any moment of a run of `coach learn`, on a normal disk: the
/// memory is always whole, either before or after the update, and no
/// update that was reported is lost.
void TestFaults::killAtRandomMoments()
{
    const QString memory =
        writeFile(QStringLiteral("random-kill/m.memory.xml"), memoryWithRecords(5000));
    QElapsedTimer timer;
    timer.start();
    QCOMPARE(learn(memory).code, 0);
    const int runMs = int(qMax<qint64>(timer.elapsed(), 5));
    int counted = 1, killed = 0;
    QRandomGenerator rng(11);
    for (int round = 0; round < 30; ++round) {
        QProcess p;
        p.start(QStringLiteral(COACH_BINARY),
                {QStringLiteral("learn"), memory, QStringLiteral("--planbase"), fig6(),
                 QStringLiteral("--plan"), QStringLiteral("A"), QStringLiteral("--outcome"),
                 QStringLiteral("success")});
        QVERIFY(p.waitForStarted());
        QThread::msleep(rng.bounded(runMs + 1));
        p.kill();
        QVERIFY(p.waitForFinished());
        const bool finished = p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
        killed += !finished;
        const auto read = sc::readMemoryFile(memory);
        QVERIFY2(
            read.value,
            qPrintable(read.diagnostics.empty() ? QString() : read.diagnostics.front().toString()));
        const qint64 successes =
            read.value->record(QStringLiteral("standard"), QStringLiteral("A")).success;
        // Committed or not, but never torn and never lost once reported.
        QVERIFY(successes == counted || (successes == counted + 1));
        if (finished)
            QCOMPARE(successes, counted + 1);
        counted = int(successes);
    }
    QVERIFY2(killed > 0, "no run was killed: the delays are too long");
}

QTEST_GUILESS_MAIN(TestFaults)
#include "tst_faults.moc"
