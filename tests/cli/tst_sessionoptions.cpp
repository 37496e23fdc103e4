// SPDX-License-Identifier: GPL-3.0-or-later
// SessionOptions (app/coach/sessionoptions.h): the --json, --memory, factor
// and adaptive options the commands on PLANBASE SITUATION share, read in one
// place, so that a bad value gets the same words from every command that
// takes it, and the Session they open has the memory and options given.
#include "commands.h"
#include "sessionoptions.h"

#include "engine/io/memoryio.h"

#include <QTemporaryDir>
#include <QTest>

using namespace sc;
using namespace sc::cli;

class TestSessionOptions : public QObject
{
    Q_OBJECT
private slots:
    void jsonHelpIsTheCommands();
    void readsTheAdaptiveOptions();
    void presetYieldsToExplicitFlags();
    void badValueIsTheSameErrorInEveryCommand_data();
    void badValueIsTheSameErrorInEveryCommand();
    void memoryOnlyTakesNoFactors();
    void withoutMemoryOptionsOpensAnEmptyMemory();
    void openAppliesMemoryAndOptions();
    void openPrintsEveryDiagnostic();
    void wrongArgumentCountIsAUsageError();

private:
    QTemporaryDir mDir;
};

namespace {

QString repo(const char *path)
{
    return QStringLiteral(SC_SOURCE_DIR "/") + QLatin1StringView(path);
}

QStringList fig6()
{
    return {repo("planbases/paper-fig6.planbase.xml"),
            repo("planbases/situations/paper-fig6.situation.xml")};
}

QStringList words(std::initializer_list<const char *> list)
{
    QStringList out;
    for (const char *w : list)
        out << QString::fromUtf8(w);
    return out;
}

const Command &command(const QString &name)
{
    for (const Command &c : commands())
        if (c.name == name)
            return c;
    qFatal("no command %s", qPrintable(name));
}

/// A command's stdout, stderr and exit code, run in this process.
struct Run
{
    QString out;
    QString err;
    int code = -1;
};

Run runCommand(const QString &name, const QStringList &args)
{
    Run r;
    QTextStream out(&r.out);
    QTextStream err(&r.err);
    Io io{out, err};
    r.code = command(name).run(args, io);
    out.flush();
    err.flush();
    return r;
}

/// SessionOptions::parse() on @p args, as a command with the Coach's
/// options (or only --memory) would call it.
struct Parsed
{
    QCommandLineParser parser;
    SessionOptions options;
    Run run;
};

std::unique_ptr<Parsed> parse(const QStringList &args, SessionOptions::Coaching coaching)
{
    auto p = std::make_unique<Parsed>();
    p->parser.addOption(p->options.json);
    p->options.addMemoryOptions(p->parser, coaching);
    QTextStream out(&p->run.out);
    QTextStream err(&p->run.err);
    Io io{out, err};
    p->run.code = p->options.parse(p->parser, command(QStringLiteral("assess")), args, io);
    out.flush();
    err.flush();
    return p;
}

} // namespace

void TestSessionOptions::jsonHelpIsTheCommands()
{
    const SessionOptions plain;
    QCOMPARE(plain.json.names(), QStringList{QStringLiteral("json")});
    QCOMPARE(plain.json.description(), QStringLiteral("Print the result as JSON."));
    const SessionOptions figures(QStringLiteral("Print the figures as JSON."));
    QCOMPARE(figures.json.description(), QStringLiteral("Print the figures as JSON."));
    QVERIFY(figures.json.valueName().isEmpty()); // a flag, not an option with a value
}

void TestSessionOptions::readsTheAdaptiveOptions()
{
    const auto p =
        parse(fig6() + words({"--selection", "thompson", "--samples", "50", "--success-factor", "2",
                              "--failure-factor=0.5", "--context", "--discount", "0.9", "--json"}),
              SessionOptions::Coaching::Adaptive);
    QCOMPARE(p->run.code, -1);
    QCOMPARE(p->run.err, QString());
    const CoachOptions &o = p->options.coachOptions();
    QCOMPARE(o.selection, SelectionRule::Thompson);
    QCOMPARE(o.samples, 50);
    QCOMPARE(o.factors.success, 2.0);
    QCOMPARE(o.factors.failure, 0.5);
    QVERIFY(o.context);
    QCOMPARE(o.discount, 0.9);
    QVERIFY(p->options.isJson(p->parser));
}

void TestSessionOptions::presetYieldsToExplicitFlags()
{
    const auto preset =
        parse(fig6() << QStringLiteral("--adaptive"), SessionOptions::Coaching::Adaptive);
    QCOMPARE(preset->run.code, -1);
    const CoachOptions adaptive = CoachOptions::adaptive();
    QCOMPARE(preset->options.coachOptions().selection, adaptive.selection);
    QCOMPARE(preset->options.coachOptions().discount, adaptive.discount);
    QCOMPARE(preset->options.coachOptions().context, adaptive.context);
    QCOMPARE(preset->options.coachOptions().detectChange, adaptive.detectChange);
    QCOMPARE(preset->options.coachOptions().sharpen, 100.0);
    QCOMPARE(preset->options.coachOptions().factors.success, 1.0);
    QCOMPARE(preset->options.coachOptions().factors.failure, 1.0);
    QVERIFY(adaptive.detectChange);
    QVERIFY(!preset->options.isJson(preset->parser));

    const auto overridden =
        parse(fig6() + words({"--adaptive", "--selection", "greedy-mode", "--discount", "1",
                              "--failure-factor", "1.5", "--sharpen", "0"}),
              SessionOptions::Coaching::Adaptive);
    QCOMPARE(overridden->run.code, -1);
    QCOMPARE(overridden->options.coachOptions().factors.success, 1.0); // from the preset
    QCOMPARE(overridden->options.coachOptions().factors.failure, 1.5);
    QCOMPARE(overridden->options.coachOptions().sharpen, 0.0);
    QCOMPARE(overridden->options.coachOptions().selection, SelectionRule::GreedyMode);
    QCOMPARE(overridden->options.coachOptions().discount, 1.0);
    QVERIFY(overridden->options.coachOptions().context); // from the preset

    const auto none = parse(fig6(), SessionOptions::Coaching::Adaptive);
    QVERIFY(none->options.coachOptions().isPaper());
}

void TestSessionOptions::badValueIsTheSameErrorInEveryCommand_data()
{
    QTest::addColumn<QStringList>("bad");
    QTest::addColumn<QString>("message");
    QTest::newRow("success-factor")
        << words({"--success-factor", "-1"})
        << QStringLiteral("--success-factor takes a non-negative number, not '-1'");
    QTest::newRow("failure-factor")
        << words({"--failure-factor=abc"})
        << QStringLiteral("--failure-factor takes a non-negative number, not 'abc'");
    QTest::newRow("infinite factor")
        << words({"--success-factor", "inf"})
        << QStringLiteral("--success-factor takes a non-negative number, not 'inf'");
    QTest::newRow("selection")
        << words({"--selection", "best"})
        << QStringLiteral("--selection takes proportional, thompson or greedy-mode, not 'best'");
    QTest::newRow("discount") << words({"--discount", "0"})
                              << QStringLiteral(
                                     "--discount takes a number G with 0 < G <= 1, not '0'");
    QTest::newRow("sharpen")
        << words({"--sharpen", "-5"})
        << QStringLiteral(
               "--sharpen takes a number of plays N with 0 <= N <= 1e9 (0: off), not '-5'");
    QTest::newRow("samples") << words({"--samples", "0"})
                             << QStringLiteral(
                                    "--samples takes a whole number of at least 1, not '0'");
    QTest::newRow("many samples") << words({"--samples", "10000001"})
                                  << QStringLiteral("--samples takes at most 10000000");
}

void TestSessionOptions::badValueIsTheSameErrorInEveryCommand()
{
    QFETCH(QStringList, bad);
    QFETCH(QString, message);
    // The helper's own words, then each command's: the same, after its name.
    const auto p = parse(fig6() + bad, SessionOptions::Coaching::Adaptive);
    QCOMPARE(p->run.code, int(UsageError));
    QCOMPARE(p->run.err.section(u'\n', 0, 0), QStringLiteral("coach assess: ") + message);
    const QString opponent = repo("planbases/opponents/tight-marking.opponent.xml");
    for (const char *name : {"assess", "pick", "map", "simulate"}) {
        QStringList args = fig6() + bad;
        if (qstrcmp(name, "simulate") == 0)
            args << QStringLiteral("--opponent") << opponent;
        const Run r = runCommand(QLatin1StringView(name), args);
        QCOMPARE(r.code, int(UsageError));
        QCOMPARE(r.out, QString());
        QCOMPARE(r.err.section(u'\n', 0, 0),
                 QStringLiteral("coach %1: %2").arg(QLatin1StringView(name), message));
        QCOMPARE(r.err.section(u'\n', 2, 2),
                 QStringLiteral("Run 'coach %1 --help' for more.").arg(QLatin1StringView(name)));
    }
}

void TestSessionOptions::memoryOnlyTakesNoFactors()
{
    const auto p =
        parse(fig6() + words({"--success-factor", "2"}), SessionOptions::Coaching::MemoryOnly);
    QCOMPARE(p->run.code, int(UsageError));
    QVERIFY2(p->run.err.startsWith(QStringLiteral("coach assess: Unknown option 'success-factor'")),
             qPrintable(p->run.err));
    // bench is such a command.
    const Run bench =
        runCommand(QStringLiteral("bench"), fig6() + words({"--success-factor", "2"}));
    QCOMPARE(bench.code, int(UsageError));
    QVERIFY(bench.err.startsWith(QStringLiteral("coach bench: Unknown option 'success-factor'")));

    const auto memoryOnly = parse(fig6(), SessionOptions::Coaching::MemoryOnly);
    QCOMPARE(memoryOnly->run.code, -1);
    QVERIFY(memoryOnly->options.coachOptions().isPaper());
}

void TestSessionOptions::withoutMemoryOptionsOpensAnEmptyMemory()
{
    // `applicable`: neither --memory nor the factors; reading them must not
    // ask the parser about options it was never given.
    QCommandLineParser parser;
    SessionOptions options;
    parser.addOption(options.json);
    QString outText;
    QString errText;
    QTextStream out(&outText);
    QTextStream err(&errText);
    Io io{out, err};
    QCOMPARE(options.parse(parser, command(QStringLiteral("applicable")), fig6(), io), -1);
    QCOMPARE(options.readCoachOptions(parser), QString());
    const auto session = options.open(parser, io);
    QVERIFY(session);
    QVERIFY(session->coach->memory().tables().isEmpty());
    QVERIFY(session->coach->options().isPaper());
    err.flush();
    QCOMPARE(errText, QString());
}

void TestSessionOptions::openAppliesMemoryAndOptions()
{
    const QString memory = mDir.filePath(QStringLiteral("open.memory.xml"));
    const Run learnt = runCommand(QStringLiteral("learn"),
                                  QStringList{memory, QStringLiteral("--planbase"), fig6()[0]} +
                                      words({"--plan", "A", "--outcome", "success"}));
    QCOMPARE(learnt.code, int(Done));
    const auto p = parse(fig6() + QStringList{QStringLiteral("--memory"), memory} +
                             words({"--selection", "greedy-mode"}),
                         SessionOptions::Coaching::Adaptive);
    QCOMPARE(p->run.code, -1);
    QString outText;
    QString errText;
    QTextStream out(&outText);
    QTextStream err(&errText);
    Io io{out, err};
    CheckOptions checks;
    checks.nodeBudget = 7;
    const auto session = p->options.open(p->parser, io, checks);
    QVERIFY(session);
    QCOMPARE(session->coach->options().selection, SelectionRule::GreedyMode);
    QCOMPARE(session->coach->memory().tables(), readMemoryFile(memory).value->tables());
    QVERIFY(!session->coach->memory().tables().isEmpty());
    QCOMPARE(session->world.ballCarrier >= 0, true);
}

void TestSessionOptions::openPrintsEveryDiagnostic()
{
    const QString missing = mDir.filePath(QStringLiteral("missing.planbase.xml"));
    const QString badMemory = QStringLiteral(SC_TEST_DATA_DIR "/invalid/bad-record.memory.xml");
    const auto p = parse({missing, fig6()[1], QStringLiteral("--memory"), badMemory},
                         SessionOptions::Coaching::Adaptive);
    QCOMPARE(p->run.code, -1);
    QString outText;
    QString errText;
    QTextStream out(&outText);
    QTextStream err(&errText);
    Io io{out, err};
    QVERIFY(!p->options.open(p->parser, io));
    err.flush();
    // Both inputs' problems, the planbase's first.
    const QStringList lines = errText.split(u'\n', Qt::SkipEmptyParts);
    QVERIFY2(lines.size() >= 2, qPrintable(errText));
    QVERIFY2(lines[0].startsWith(missing + QStringLiteral(":1:1: error:")), qPrintable(lines[0]));
    for (qsizetype i = 1; i < lines.size(); ++i)
        QVERIFY2(lines[i].startsWith(badMemory + u':'), qPrintable(lines[i]));
}

void TestSessionOptions::wrongArgumentCountIsAUsageError()
{
    const auto one = parse({fig6()[0]}, SessionOptions::Coaching::Adaptive);
    QCOMPARE(one->run.code, int(UsageError));
    QVERIFY(one->run.err.startsWith(QStringLiteral("coach assess: missing arguments\n")));
    const auto three = parse(fig6() << fig6()[1], SessionOptions::Coaching::Adaptive);
    QCOMPARE(three->run.code, int(UsageError));
    QVERIFY(three->run.err.startsWith(
        QStringLiteral("coach assess: unexpected argument '%1'\n").arg(fig6()[1])));
    const auto help = parse({QStringLiteral("--help")}, SessionOptions::Coaching::Adaptive);
    QCOMPARE(help->run.code, int(Done));
    QVERIFY(help->run.out.contains(QStringLiteral("--success-factor <F>")));
    QVERIFY(help->run.out.contains(QStringLiteral("PLANBASE")));
}

QTEST_GUILESS_MAIN(TestSessionOptions)
#include "tst_sessionoptions.moc"
