// SPDX-License-Identifier: GPL-3.0-or-later
// `coach render` end to end: the built binary, run with no display at all
// (DISPLAY, WAYLAND_DISPLAY and QT_QPA_PLATFORM removed from its
// environment), on the example planbase and situations.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

class TestRenderCli : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void rendersWithoutDisplay();
    void stepsGiveDifferentImages();
    void runsAreIdentical();
    void situationAndBinding();
    void playbook();
    void animate();
    void printTheme();
    void badArguments_data();
    void badArguments();

private:
    struct Run
    {
        int code = -1;
        QString out;
        QString err;
    };
    Run coach(const QStringList &args) const;
    QString out(const QString &name) const { return mDir.filePath(name); }
    static QString source(const char *relative)
    {
        return QStringLiteral(SC_SOURCE_DIR "/") + QString::fromLatin1(relative);
    }
    static QString planbase() { return source("planbases/ssl-offense.planbase.xml"); }
    static QString leftWing()
    {
        return source("planbases/situations/left-wing-attack.situation.xml");
    }
    QImage render(const QStringList &extra, const QString &file);

    QTemporaryDir mDir;
};

TestRenderCli::Run TestRenderCli::coach(const QStringList &args) const
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char *name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
        env.remove(QString::fromLatin1(name));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(COACH_BINARY), QStringList{QStringLiteral("render")} + args);
    Run r;
    if (!p.waitForFinished(60000))
        return r;
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

QImage TestRenderCli::render(const QStringList &extra, const QString &file)
{
    const Run r = coach(QStringList{planbase(), QStringLiteral("--output"), file} + extra);
    if (r.code != 0)
        qWarning("coach render failed (%d): %s", r.code, qPrintable(r.err));
    return r.code == 0 ? QImage(file).convertToFormat(QImage::Format_RGB32) : QImage();
}

void TestRenderCli::initTestCase()
{
    QVERIFY(mDir.isValid());
    QVERIFY(QFile::exists(QStringLiteral(COACH_BINARY)));
}

void TestRenderCli::rendersWithoutDisplay()
{
    const QString file = out(QStringLiteral("whole.png"));
    const Run r = coach({planbase(), QStringLiteral("--plan"), QStringLiteral("left-wing-cross"),
                         QStringLiteral("--output"), file, QStringLiteral("--size"),
                         QStringLiteral("900x560")});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err)); // no warnings about displays or paths
    QVERIFY(r.out.contains(file));
    const QImage image(file);
    QCOMPARE(image.size(), QSize(900, 560));
    // A drawn board, not a blank frame: slate, chalk and role colours.
    QSet<QRgb> colors;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            colors.insert(image.pixel(x, y));
    QVERIFY2(colors.size() > 200, qPrintable(QString::number(colors.size())));
    // Without --size: 1280x800.
    QCOMPARE(render({QStringLiteral("--plan"), QStringLiteral("left-wing-cross")},
                    out(QStringLiteral("default.png")))
                 .size(),
             QSize(1280, 800));
}

void TestRenderCli::stepsGiveDifferentImages()
{
    const QStringList plan{QStringLiteral("--plan"), QStringLiteral("left-wing-cross")};
    const QImage whole = render(plan, out(QStringLiteral("s0.png")));
    const QImage step1 = render(plan + QStringList{QStringLiteral("--step"), QStringLiteral("1")},
                                out(QStringLiteral("s1.png")));
    const QImage step3 = render(plan + QStringList{QStringLiteral("--step"), QStringLiteral("3")},
                                out(QStringLiteral("s3.png")));
    QVERIFY(!whole.isNull() && !step1.isNull() && !step3.isNull());
    QVERIFY(whole != step1);
    QVERIFY(step1 != step3);
    QVERIFY(whole != step3);
}

void TestRenderCli::runsAreIdentical()
{
    const QStringList args{
        QStringLiteral("--plan"),      QStringLiteral("overload-left-then-switch"),
        QStringLiteral("--step"),      QStringLiteral("2"),
        QStringLiteral("--situation"), leftWing()};
    const QImage first = render(args, out(QStringLiteral("a.png")));
    const QImage second = render(args, out(QStringLiteral("b.png")));
    QVERIFY(!first.isNull());
    QCOMPARE(first.size(), second.size());
    QVERIFY2(first == second, "two runs gave different pixels");
}

void TestRenderCli::situationAndBinding()
{
    const QString file = out(QStringLiteral("situation.png"));
    const Run r =
        coach({planbase(), QStringLiteral("--plan"), QStringLiteral("left-wing-cross"),
               QStringLiteral("--situation"), leftWing(), QStringLiteral("--output"), file});
    QCOMPARE(r.code, 0);
    // The first consistent variant's binding, as `coach applicable` reports it.
    QVERIFY2(r.out.contains(QStringLiteral("variant 1 A=5 B=6")), qPrintable(r.out));
    const QImage with = QImage(file).convertToFormat(QImage::Format_RGB32);
    const QImage without = render({QStringLiteral("--plan"), QStringLiteral("left-wing-cross")},
                                  out(QStringLiteral("plain.png")));
    QVERIFY(with != without);
    // A plan with no consistent variant there still draws, and says so.
    const Run none = coach({planbase(), QStringLiteral("--plan"),
                            QStringLiteral("right-wing-cross"), QStringLiteral("--situation"),
                            leftWing(), QStringLiteral("--output"), out(QStringLiteral("n.png"))});
    QCOMPARE(none.code, 0);
    QVERIFY(none.err.contains(QStringLiteral("no variant")));
}

void TestRenderCli::playbook()
{
    const QString file = out(QStringLiteral("playbook.pdf"));
    const Run r = coach({planbase(), QStringLiteral("--playbook"), file});
    QCOMPARE(r.code, 0);
    QFile pdf(file);
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    const QString text = QString::fromLatin1(pdf.readAll());
    QVERIFY(text.startsWith(QStringLiteral("%PDF-")));
    QFile xml(planbase());
    QVERIFY(xml.open(QIODevice::ReadOnly));
    const int plans = int(QString::fromUtf8(xml.readAll()).count(QStringLiteral("<plan ")));
    QVERIFY(plans > 1);
    // The title page with the index, then a page per plan.
    QCOMPARE(int(text.count(QRegularExpression(QStringLiteral("/Type\\s*/Page[^s]")))), plans + 1);
    QCOMPARE(r.out,
             QStringLiteral("%1: %2 pages (%3 plans)\n").arg(file).arg(plans + 1).arg(plans));
}

void TestRenderCli::animate()
{
    // left-wing-cross has 3 steps: 3 s at 4 fps, and the frame at 3 s.
    const QString dir = out(QStringLiteral("frames"));
    const Run r = coach({planbase(), QStringLiteral("--plan"), QStringLiteral("left-wing-cross"),
                         QStringLiteral("--animate"), dir, QStringLiteral("--fps"),
                         QStringLiteral("4"), QStringLiteral("--size"), QStringLiteral("320x200")});
    QCOMPARE(r.code, 0);
    QCOMPARE(r.out, QStringLiteral("%1: 13 frames at 4 fps\n").arg(dir));
    const QStringList frames = QDir(dir).entryList({QStringLiteral("*.png")}, QDir::Files);
    QCOMPARE(frames.size(), 13);
    QCOMPARE(frames.first(), QStringLiteral("frame-0000.png"));
    QCOMPARE(frames.last(), QStringLiteral("frame-0012.png"));
    // The roles move: consecutive frames differ, and the first is the plan's start.
    QImage previous;
    for (const QString &name : frames) {
        const QImage frame = QImage(QDir(dir).filePath(name)).convertToFormat(QImage::Format_RGB32);
        QCOMPARE(frame.size(), QSize(320, 200));
        if (!previous.isNull() && name != frames.last())
            QVERIFY2(frame != previous, qPrintable(name));
        previous = frame;
    }
}

void TestRenderCli::printTheme()
{
    const QStringList plan{QStringLiteral("--plan"), QStringLiteral("left-wing-cross")};
    const QImage board = render(plan, out(QStringLiteral("board.png")));
    const QImage print =
        render(plan + QStringList{QStringLiteral("--theme"), QStringLiteral("print")},
               out(QStringLiteral("print.png")));
    QVERIFY(!board.isNull() && !print.isNull());
    QCOMPARE(QColor(print.pixel(3, 3)), QColor(Qt::white));
    QVERIFY(QColor(board.pixel(3, 3)).lightnessF() < 0.2);
}

void TestRenderCli::badArguments_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("message");
    const QString png = QStringLiteral("x.png");
    const QString pb = planbase();
    const QString plan = QStringLiteral("left-wing-cross");
    auto args = [](std::initializer_list<QString> list) { return QStringList(list); };
    QTest::newRow("unknown plan") << args({pb, "--plan", "no-such-plan", "--output", png}) << 1
                                  << "no plan named 'no-such-plan'";
    QTest::newRow("step too large") << args({pb, "--plan", plan, "--step", "4", "--output", png})
                                    << 1 << "step 4 is out of range";
    QTest::newRow("step zero") << args({pb, "--plan", plan, "--step", "0", "--output", png}) << 1
                               << "out of range";
    QTest::newRow("unwritable output")
        << args({pb, "--plan", plan, "--output", "/nonexistent-dir/x.png"}) << 1
        << "/nonexistent-dir/x.png: error: No such file or directory";
    QTest::newRow("missing planbase")
        << args({"/nonexistent.planbase.xml", "--plan", plan, "--output", png}) << 1 << "error";
    QTest::newRow("bad situation")
        << args({pb, "--plan", plan, "--situation", "/nonexistent.situation.xml", "--output", png})
        << 1 << "error";
    QTest::newRow("no output") << args({pb, "--plan", plan}) << 2 << "--output FILE.png";
    QTest::newRow("no plan") << args({pb, "--output", png}) << 2 << "--plan NAME";
    QTest::newRow("not a png") << args({pb, "--plan", plan, "--output", "x.jpg"}) << 2 << ".png";
    QTest::newRow("step not a number")
        << args({pb, "--plan", plan, "--step", "two", "--output", png}) << 2 << "whole number";
    QTest::newRow("bad size") << args({pb, "--plan", plan, "--size", "big", "--output", png}) << 2
                              << "--size";
    QTest::newRow("no planbase") << args({"--plan", plan, "--output", png}) << 2 << "Usage";
    QTest::newRow("unknown option")
        << args({pb, "--plan", plan, "--colour", "red"}) << 2 << "Unknown option";
    QTest::newRow("bad theme") << args({pb, "--plan", plan, "--theme", "pink", "--output", png})
                               << 2 << "--theme takes board or print, not 'pink'";
    QTest::newRow("animate with output")
        << args({pb, "--plan", plan, "--animate", "frames", "--output", png}) << 2
        << "--animate takes no --output";
    QTest::newRow("fps without animate")
        << args({pb, "--plan", plan, "--fps", "10", "--output", png}) << 2 << "--fps needs";
    QTest::newRow("fps zero") << args({pb, "--plan", plan, "--animate", "frames", "--fps", "0"})
                              << 2 << "--fps takes 1 to 120";
    QTest::newRow("playbook with plan")
        << args({pb, "--playbook", "x.pdf", "--plan", plan}) << 2 << "--playbook takes no --plan";
}

void TestRenderCli::badArguments()
{
    QFETCH(QStringList, args);
    QFETCH(int, code);
    QFETCH(QString, message);
    // Relative outputs land in the temporary directory, never in the source tree.
    for (QString &a : args)
        if (a == QLatin1String("x.png") || a == QLatin1String("x.jpg") ||
            a == QLatin1String("x.pdf"))
            a = out(a);
    const Run r = coach(args);
    QCOMPARE(r.code, code);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(!QFile::exists(out(QStringLiteral("x.png"))));
}

QTEST_GUILESS_MAIN(TestRenderCli)
#include "tst_render_cli.moc"
