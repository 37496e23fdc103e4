// SPDX-License-Identifier: GPL-3.0-or-later
// A lean `coach`: the commands that neither draw nor speak SSL never link
// nor load OpenGL, OSMesa, LLVM, Qt Gui, protobuf or Qt Network (docs/performance.md, "Starting
// `coach`"); the ones that draw run in coach-render, replay and live in coach-ssl, with their
// arguments, output and exit code unchanged; play and simulate --physics
// run in coach-sim, the only program that loads the physics (ODE).
#include "processrun.h"

#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::test;

namespace {

/// A library that only drawing needs, as ldd or /proc/PID/maps name it.
const QRegularExpression kDrawingLibrary(
    QStringLiteral("lib(GL|OSMesa|LLVM|EGL|GLX|OpenGL|gallium|Qt6Gui)[^/\\s]*\\.so"));

/// The physics library, that only coach-sim needs.
const QRegularExpression kPhysicsLibrary(QStringLiteral("libode[^/\\s]*\\.so"));

/// A library that only replay and live need.
const QRegularExpression kSslLibrary(QStringLiteral("lib(protobuf|Qt6Network)[^/\\s]*\\.so"));

QString source(const char *relative)
{
    return QStringLiteral(SC_SOURCE_DIR "/") + QString::fromLatin1(relative);
}

/// The libraries in @p text (ldd's output, a maps file) that @p library matches.
QString libraries(const QRegularExpression &library, const QString &text)
{
    QStringList found;
    for (auto it = library.globalMatch(text); it.hasNext();)
        found << it.next().captured(0);
    found.removeDuplicates();
    return found.join(u' ');
}

QString drawingLibraries(const QString &text)
{
    return libraries(kDrawingLibrary, text);
}

QString sslLibraries(const QString &text)
{
    return libraries(kSslLibrary, text);
}

QString physicsLibraries(const QString &text)
{
    return libraries(kPhysicsLibrary, text);
}

QString lddOf(const char *program)
{
    const ProcessRun ldd = runProcess(QStringLiteral("ldd"), {QString::fromLocal8Bit(program)});
    return ldd.code == 0 ? QString::fromLocal8Bit(ldd.out) : QString();
}

} // namespace

class TestLean : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void linkedLibraries();
    void mappedLibraries_data();
    void mappedLibraries();
    void drawingRunsInCoachRender_data();
    void drawingRunsInCoachRender();
    void sslRunsInCoachSsl_data();
    void sslRunsInCoachSsl();
    void physicsRunsInCoachSim();
    void passesEverythingThrough_data();
    void passesEverythingThrough();
    void staysInCoach();
    void missingHelper_data();
    void missingHelper();

private:
    /// Runs coach with SC_COACH_MAPS; @p maps gets what it had mapped.
    ProcessRun coachWithMaps(const QStringList &args, QString *maps) const;

    QTemporaryDir mDir;
};

void TestLean::initTestCase()
{
    QVERIFY(mDir.isValid());
    QVERIFY(QFile::exists(QStringLiteral(COACH_BINARY)));
    QVERIFY(QFile::exists(QStringLiteral(COACH_RENDER_BINARY)));
    QVERIFY(QFile::exists(QStringLiteral(COACH_SSL_BINARY)));
}

void TestLean::linkedLibraries()
{
    const QString coach = lddOf(COACH_BINARY);
    QVERIFY2(coach.contains(u"libQt6Core"), qPrintable(coach));
    QVERIFY2(drawingLibraries(coach).isEmpty(), qPrintable(drawingLibraries(coach)));
    QVERIFY2(sslLibraries(coach).isEmpty(), qPrintable(sslLibraries(coach)));
    // The same checks find them where they belong, and only there.
    const QString render = lddOf(COACH_RENDER_BINARY);
    const QString drawing = drawingLibraries(render);
    QVERIFY2(drawing.contains(u"libOSMesa") && drawing.contains(u"libQt6Gui"), qPrintable(drawing));
    QVERIFY2(sslLibraries(render).isEmpty(), qPrintable(sslLibraries(render)));
    const QString ssl = lddOf(COACH_SSL_BINARY);
    QVERIFY2(sslLibraries(ssl).contains(u"libprotobuf") &&
                 sslLibraries(ssl).contains(u"libQt6Network"),
             qPrintable(ssl));
    QVERIFY2(drawingLibraries(ssl).isEmpty(), qPrintable(drawingLibraries(ssl)));
    QVERIFY2(physicsLibraries(coach + render + ssl).isEmpty(),
             qPrintable(physicsLibraries(coach + render + ssl)));
#ifdef COACH_SIM_BINARY
    const QString sim = lddOf(COACH_SIM_BINARY);
    QVERIFY2(physicsLibraries(sim).contains(u"libode"), qPrintable(sim));
    QVERIFY2(drawingLibraries(sim).isEmpty(), qPrintable(drawingLibraries(sim)));
#endif
}

ProcessRun TestLean::coachWithMaps(const QStringList &args, QString *maps) const
{
    const QString path = mDir.filePath(QStringLiteral("maps.txt"));
    QFile::remove(path);
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("SC_COACH_MAPS"), path);
    const ProcessRun run = runProcess(QStringLiteral(COACH_BINARY), args, env);
    QFile f(path);
    *maps = f.open(QIODevice::ReadOnly) ? QString::fromLocal8Bit(f.readAll()) : QString();
    return run;
}

void TestLean::mappedLibraries_data()
{
    QTest::addColumn<QStringList>("args");
    const QString planbase = source("planbases/ssl-offense.planbase.xml");
    const QString situation = source("planbases/situations/left-wing-attack.situation.xml");
    const QString opponent = source("planbases/opponents/tight-marking.opponent.xml");
    const QString memory = mDir.filePath(QStringLiteral("lean.memory.xml"));
    QTest::newRow("validate") << QStringList{QStringLiteral("validate"), planbase};
    QTest::newRow("applicable") << QStringList{QStringLiteral("applicable"), planbase, situation};
    QTest::newRow("assess") << QStringList{QStringLiteral("assess"), planbase, situation,
                                           QStringLiteral("--json")};
    QTest::newRow("pick") << QStringList{QStringLiteral("pick"), planbase, situation,
                                         QStringLiteral("--seed"), QStringLiteral("7")};
    QTest::newRow("learn") << QStringList{
        QStringLiteral("learn"),      memory,
        QStringLiteral("--planbase"), planbase,
        QStringLiteral("--plan"),     QStringLiteral("left-underlap"),
        QStringLiteral("--outcome"),  QStringLiteral("success")};
    QTest::newRow("bench") << QStringList{QStringLiteral("bench"), planbase, situation,
                                          QStringLiteral("--iterations"), QStringLiteral("50")};
    QTest::newRow("simulate") << QStringList{
        QStringLiteral("simulate"),   planbase, situation,
        QStringLiteral("--opponent"), opponent, QStringLiteral("--episodes"),
        QStringLiteral("20")};
    QTest::newRow("map") << QStringList{QStringLiteral("map"), planbase, situation};
    QTest::newRow("help") << QStringList{QStringLiteral("--help")};
    QTest::newRow("help replay") << QStringList{QStringLiteral("help"), QStringLiteral("replay")};
}

void TestLean::mappedLibraries()
{
    QFETCH(QStringList, args);
    QString maps;
    const ProcessRun run = coachWithMaps(args, &maps);
    QVERIFY2(run.code == 0, run.err.constData());
    // The copy is really the process's map: Qt Core and the program itself.
    QVERIFY2(maps.contains(u"libQt6Core") && maps.contains(u"/coach\n"), qPrintable(maps));
    QVERIFY2(drawingLibraries(maps).isEmpty(), qPrintable(drawingLibraries(maps)));
    QVERIFY2(sslLibraries(maps).isEmpty(), qPrintable(sslLibraries(maps)));
}

void TestLean::drawingRunsInCoachRender_data()
{
    QTest::addColumn<QStringList>("args");
    const QString planbase = source("planbases/ssl-offense.planbase.xml");
    const QString png = mDir.filePath(QStringLiteral("drawn.png"));
    QTest::newRow("render") << QStringList{
        QStringLiteral("render"),   planbase,
        QStringLiteral("--plan"),   QStringLiteral("left-underlap"),
        QStringLiteral("--output"), png,
        QStringLiteral("--size"),   QStringLiteral("320x200")};
    QTest::newRow("map --output") << QStringList{
        QStringLiteral("map"),
        planbase,
        source("planbases/situations/left-wing-attack.situation.xml"),
        QStringLiteral("--output=") + png,
        QStringLiteral("--size"),
        QStringLiteral("320x200")};
}

// The positive control of mappedLibraries(): drawing shows the renderer
// in the map, and in coach-render's, not coach's.
void TestLean::drawingRunsInCoachRender()
{
    QFETCH(QStringList, args);
    QFile::remove(mDir.filePath(QStringLiteral("drawn.png")));
    QString maps;
    const ProcessRun run = coachWithMaps(args, &maps);
    QVERIFY2(run.code == 0, run.err.constData());
    QVERIFY(QFile::exists(mDir.filePath(QStringLiteral("drawn.png"))));
    QVERIFY2(drawingLibraries(maps).contains(u"libOSMesa"), qPrintable(maps));
    QVERIFY2(maps.contains(u"/coach-render\n"), qPrintable(maps));
}

void TestLean::sslRunsInCoachSsl_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QByteArray>("out");
    // A log with the header and no record: a replay from start to end.
    const QString log = writeTestFile(mDir.filePath(QStringLiteral("empty.log")),
                                      QByteArray("SSL_LOG_FILE\0\0\0\1", 16));
    QTest::newRow("replay") << QStringList{QStringLiteral("replay"),
                                           log,
                                           QStringLiteral("--team"),
                                           QStringLiteral("blue"),
                                           QStringLiteral("--planbase"),
                                           source("planbases/ssl-offense.planbase.xml"),
                                           QStringLiteral("--json")}
                            << QByteArray("{\"summary\": {\"records\": 0,");
    QTest::newRow("replay --help")
        << QStringList{QStringLiteral("replay"), QStringLiteral("--help")}
        << QByteArray("Usage: coach replay LOG --team");
    QTest::newRow("live --help") << QStringList{QStringLiteral("live"), QStringLiteral("--help")}
                                 << QByteArray("Usage: coach live --team");
}

// replay and live through `coach`: protobuf and Qt Network in the map,
// in coach-ssl's, and not the renderer.
void TestLean::sslRunsInCoachSsl()
{
    QFETCH(QStringList, args);
    QFETCH(QByteArray, out);
    QString maps;
    const ProcessRun run = coachWithMaps(args, &maps);
    QVERIFY2(run.code == 0, run.err.constData());
    QVERIFY2(run.out.startsWith(out), run.out.constData());
    QVERIFY2(maps.contains(u"/coach-ssl\n"), qPrintable(maps));
    QVERIFY2(sslLibraries(maps).contains(u"libprotobuf") &&
                 sslLibraries(maps).contains(u"libQt6Network"),
             qPrintable(maps));
    QVERIFY2(drawingLibraries(maps).isEmpty(), qPrintable(drawingLibraries(maps)));
}

// play through `coach`: ODE in the map, in coach-sim's, and not the renderer.
void TestLean::physicsRunsInCoachSim()
{
#ifdef COACH_SIM_BINARY
    QString maps;
    const ProcessRun run =
        coachWithMaps({QStringLiteral("play"), source("planbases/paper-fig6.planbase.xml"),
                       source("planbases/situations/paper-fig6.situation.xml"),
                       QStringLiteral("--episodes"), QStringLiteral("1"), QStringLiteral("--json")},
                      &maps);
    QVERIFY2(run.code == 0, run.err.constData());
    QVERIFY2(run.out.startsWith("{\"episode\": 1, "), run.out.constData());
    QVERIFY2(maps.contains(u"/coach-sim\n"), qPrintable(maps));
    QVERIFY2(physicsLibraries(maps).contains(u"libode"), qPrintable(maps));
    QVERIFY2(drawingLibraries(maps).isEmpty(), qPrintable(drawingLibraries(maps)));
#else
    QSKIP("built without the physics simulator (SC_BUILD_SIM)");
#endif
}

void TestLean::passesEverythingThrough_data()
{
    QTest::addColumn<QString>("variable");
    QTest::addColumn<QStringList>("args");
    QTest::newRow("render") << QStringLiteral("SC_COACH_RENDER")
                            << QStringList{QStringLiteral("render"),   QStringLiteral("a b.xml"),
                                           QStringLiteral("--plan"),   QStringLiteral("é"),
                                           QStringLiteral("--output"), QStringLiteral("x.png")};
    QTest::newRow("replay") << QStringLiteral("SC_COACH_SSL")
                            << QStringList{QStringLiteral("replay"), QStringLiteral("a b.log"),
                                           QStringLiteral("--team"), QStringLiteral("é"),
                                           QStringLiteral("--json")};
    QTest::newRow("live") << QStringLiteral("SC_COACH_SSL")
                          << QStringList{QStringLiteral("live"), QStringLiteral("--help")};
#ifdef COACH_SIM_BINARY
    QTest::newRow("play") << QStringLiteral("SC_COACH_SIM")
                          << QStringList{QStringLiteral("play"), QStringLiteral("a b.xml"),
                                         QStringLiteral("é"), QStringLiteral("--json")};
    QTest::newRow("simulate --physics")
        << QStringLiteral("SC_COACH_SIM")
        << QStringList{QStringLiteral("simulate"), QStringLiteral("p.xml"), QStringLiteral("s.xml"),
                       QStringLiteral("--physics")};
#endif
}

// The variable names a stand-in that reports what it got.
void TestLean::passesEverythingThrough()
{
    QFETCH(QString, variable);
    QFETCH(QStringList, args);
    const QString fake = writeTestFile(mDir.filePath(QStringLiteral("fake-helper")),
                                       "#!/bin/sh\n"
                                       "for a in \"$@\"; do echo \"arg:$a\"; done\n"
                                       "echo \"to stderr\" >&2\n"
                                       "exit 7\n");
    QVERIFY(QFile::setPermissions(fake, QFile::ReadOwner | QFile::ExeOwner));
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(variable, fake);
    const ProcessRun run = runProcess(QStringLiteral(COACH_BINARY), args, env);
    QCOMPARE(run.code, 7);
    QByteArray expected;
    for (const QString &a : args)
        expected += "arg:" + a.toUtf8() + '\n';
    QCOMPARE(run.out, expected);
    QCOMPARE(run.err, QByteArray("to stderr\n"));
}

// With stand-ins for both helpers, what neither draws nor speaks SSL
// stays in coach: map without --output, the overview, `help replay`.
void TestLean::staysInCoach()
{
    const QString fake = writeTestFile(mDir.filePath(QStringLiteral("fake-any")),
                                       "#!/bin/sh\necho \"arg:$1\"\nexit 7\n");
    QVERIFY(QFile::setPermissions(fake, QFile::ReadOwner | QFile::ExeOwner));
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("SC_COACH_RENDER"), fake);
    env.insert(QStringLiteral("SC_COACH_SSL"), fake);
    env.insert(QStringLiteral("SC_COACH_SIM"), fake);
    const QStringList lines[] = {
        {QStringLiteral("simulate"), source("planbases/paper-fig6.planbase.xml"),
         source("planbases/situations/paper-fig6.situation.xml"), QStringLiteral("--opponent"),
         source("planbases/opponents/weak-keeper.opponent.xml"), QStringLiteral("--episodes"),
         QStringLiteral("10")},
        {QStringLiteral("map"), source("planbases/ssl-offense.planbase.xml"),
         source("planbases/situations/left-wing-attack.situation.xml"), QStringLiteral("--json")},
        {QStringLiteral("--help")},
        {QStringLiteral("help"), QStringLiteral("replay")}};
    for (const QStringList &args : lines) {
        const ProcessRun run = runProcess(QStringLiteral(COACH_BINARY), args, env);
        QCOMPARE(run.code, 0);
        QVERIFY2(!run.out.contains("arg:"), run.out.constData());
    }
    const ProcessRun help =
        runProcess(QStringLiteral(COACH_BINARY), {QStringLiteral("--help")}, env);
    QVERIFY2(help.out.contains("  replay ") && help.out.contains("  live ") &&
                 help.out.contains("  play "),
             help.out.constData());
}

void TestLean::missingHelper_data()
{
    QTest::addColumn<QString>("variable");
    QTest::addColumn<QStringList>("args");
    const QString planbase = source("planbases/ssl-offense.planbase.xml");
    QTest::newRow("render") << QStringLiteral("SC_COACH_RENDER")
                            << QStringList{QStringLiteral("render"),
                                           planbase,
                                           QStringLiteral("--plan"),
                                           QStringLiteral("left-underlap"),
                                           QStringLiteral("--output"),
                                           mDir.filePath(QStringLiteral("x.png"))};
    QTest::newRow("replay") << QStringLiteral("SC_COACH_SSL")
                            << QStringList{QStringLiteral("replay"),
                                           mDir.filePath(QStringLiteral("empty.log")),
                                           QStringLiteral("--team"),
                                           QStringLiteral("blue"),
                                           QStringLiteral("--planbase"),
                                           planbase};
}

void TestLean::missingHelper()
{
    QFETCH(QString, variable);
    QFETCH(QStringList, args);
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    const QString missing = mDir.filePath(QStringLiteral("no-such-helper"));
    env.insert(variable, missing);
    const ProcessRun run = runProcess(QStringLiteral(COACH_BINARY), args, env);
    QCOMPARE(run.code, 1);
    QVERIFY2(run.out.isEmpty(), run.out.constData());
    QVERIFY2(run.err.contains(("coach: cannot run " + missing).toLocal8Bit()) &&
                 run.err.contains(("'coach " + args.constFirst() + "'").toLocal8Bit()) &&
                 run.err.contains("No such file") && run.err.contains(variable.toLocal8Bit()),
             run.err.constData());
}

QTEST_GUILESS_MAIN(TestLean)
#include "tst_lean.moc"
