// SPDX-License-Identifier: GPL-3.0-or-later
// A lean `coach`: the commands that do not draw never link nor load
// OpenGL, OSMesa, LLVM or Qt Gui (issue 12), and the ones that draw run in
// coach-render with their arguments, output and exit code unchanged.
#include "processrun.h"

#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::test;

namespace {

/// A library that only drawing needs, as ldd or /proc/PID/maps name it.
const QRegularExpression kDrawingLibrary(
    QStringLiteral("lib(GL|OSMesa|LLVM|EGL|GLX|OpenGL|gallium|Qt6Gui)[^/\\s]*\\.so"));

QString source(const char *relative)
{
    return QStringLiteral(SC_SOURCE_DIR "/") + QString::fromLatin1(relative);
}

QString drawingLibraries(const QString &text)
{
    QStringList found;
    for (auto it = kDrawingLibrary.globalMatch(text); it.hasNext();)
        found << it.next().captured(0);
    found.removeDuplicates();
    return found.join(u' ');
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
    void passesEverythingThrough();
    void missingCoachRender();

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
}

void TestLean::linkedLibraries()
{
    const ProcessRun coach = runProcess(QStringLiteral("ldd"), {QStringLiteral(COACH_BINARY)});
    QCOMPARE(coach.code, 0);
    QVERIFY2(coach.out.contains("libQt6Core"), coach.out.constData());
    QVERIFY2(drawingLibraries(QString::fromLocal8Bit(coach.out)).isEmpty(),
             qPrintable(drawingLibraries(QString::fromLocal8Bit(coach.out))));
    // The same check finds them where they belong.
    const ProcessRun render =
        runProcess(QStringLiteral("ldd"), {QStringLiteral(COACH_RENDER_BINARY)});
    QCOMPARE(render.code, 0);
    const QString drawing = drawingLibraries(QString::fromLocal8Bit(render.out));
    QVERIFY2(drawing.contains(u"libOSMesa") && drawing.contains(u"libQt6Gui"), qPrintable(drawing));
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

// SC_COACH_RENDER names a stand-in that reports what it got.
void TestLean::passesEverythingThrough()
{
    const QString fake = writeTestFile(mDir.filePath(QStringLiteral("fake-render")),
                                       "#!/bin/sh\n"
                                       "for a in \"$@\"; do echo \"arg:$a\"; done\n"
                                       "echo \"to stderr\" >&2\n"
                                       "exit 7\n");
    QVERIFY(QFile::setPermissions(fake, QFile::ReadOwner | QFile::ExeOwner));
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("SC_COACH_RENDER"), fake);
    const ProcessRun run =
        runProcess(QStringLiteral(COACH_BINARY),
                   {QStringLiteral("render"), QStringLiteral("a b.xml"), QStringLiteral("--plan"),
                    QStringLiteral("é"), QStringLiteral("--output"), QStringLiteral("x.png")},
                   env);
    QCOMPARE(run.code, 7);
    QCOMPARE(run.out, QByteArray("arg:render\narg:a b.xml\narg:--plan\narg:\xc3\xa9\n"
                                 "arg:--output\narg:x.png\n"));
    QCOMPARE(run.err, QByteArray("to stderr\n"));
    // map without --output stays in coach.
    const ProcessRun map = runProcess(
        QStringLiteral(COACH_BINARY),
        {QStringLiteral("map"), source("planbases/ssl-offense.planbase.xml"),
         source("planbases/situations/left-wing-attack.situation.xml"), QStringLiteral("--json")},
        env);
    QCOMPARE(map.code, 0);
    QVERIFY(!map.out.contains("arg:"));
}

void TestLean::missingCoachRender()
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    const QString missing = mDir.filePath(QStringLiteral("no-such-coach-render"));
    env.insert(QStringLiteral("SC_COACH_RENDER"), missing);
    const ProcessRun run =
        runProcess(QStringLiteral(COACH_BINARY),
                   {QStringLiteral("render"), source("planbases/ssl-offense.planbase.xml"),
                    QStringLiteral("--plan"), QStringLiteral("left-underlap"),
                    QStringLiteral("--output"), mDir.filePath(QStringLiteral("x.png"))},
                   env);
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains(("coach: cannot run " + missing).toLocal8Bit()) &&
                 run.err.contains("No such file"),
             run.err.constData());
}

QTEST_GUILESS_MAIN(TestLean)
#include "tst_lean.moc"
