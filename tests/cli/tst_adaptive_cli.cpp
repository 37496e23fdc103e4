// SPDX-License-Identifier: GPL-3.0-or-later
// The adaptive options on the command line (docs/adaptation.md): --selection,
// --context, --discount, --samples, --adaptive on assess, pick, map and
// simulate; simulate --switch-to/--switch-at, --stats and --runs; context
// memories. The paper's default output is covered, unchanged, by tst_cli.
#include "processrun.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::test;

class TestAdaptiveCli : public QObject
{
    Q_OBJECT
private slots:
    void helpDocumentsTheOptions_data();
    void helpDocumentsTheOptions();
    void badValuesAreUsageErrors_data();
    void badValuesAreUsageErrors();
    void defaultFlagsChangeNothing();
    void thompsonProbabilitiesAreSampledEstimates();
    void greedyModePicksTheBestScore();
    void contextMemoryIsReadAndShown();
    void learnRefusesAContextMemory();
    void badContextKeyIsAnError();
    void mapTakesTheOptions();
    void simulateSwitchesOpponent();
    void adaptivePresetIsItsFlags();
    void commitIsAReferenceRun();
    void runsRepeatWithSuccessiveSeeds();

private:
    QTemporaryDir mDir;
};

namespace {

ProcessRun coach(const QStringList &args)
{
    return runProcess(QStringLiteral(COACH_BINARY), args);
}

QString repo(const char *path)
{
    return QStringLiteral(SC_SOURCE_DIR "/") + QLatin1StringView(path);
}

QStringList fig6()
{
    return {repo("planbases/paper-fig6.planbase.xml"),
            repo("planbases/situations/paper-fig6.situation.xml")};
}

QStringList offense(const char *situation)
{
    return {repo("planbases/ssl-offense.planbase.xml"), repo("planbases/situations/") +
                                                            QLatin1StringView(situation) +
                                                            QStringLiteral(".situation.xml")};
}

QString opponent(const char *name)
{
    return repo("planbases/opponents/") + QLatin1StringView(name) + QStringLiteral(".opponent.xml");
}

} // namespace

void TestAdaptiveCli::helpDocumentsTheOptions_data()
{
    QTest::addColumn<QString>("command");
    for (const char *c : {"assess", "pick", "map", "simulate"})
        QTest::newRow(c) << QString::fromLatin1(c);
}

void TestAdaptiveCli::helpDocumentsTheOptions()
{
    QFETCH(QString, command);
    const ProcessRun r = coach({command, QStringLiteral("--help")});
    QCOMPARE(r.code, 0);
    for (const char *text : {"--selection <RULE>", "proportional", "thompson", "greedy-mode",
                             "--context", "--discount <G>", "--detect-change", "--adaptive",
                             "--selection thompson --context --detect-change"})
        QVERIFY2(r.out.contains(text), text);
    if (command == u"simulate")
        for (const char *text : {"--switch-to <PROFILE>", "--switch-at <N>", "--stats"})
            QVERIFY2(r.out.contains(text), text);
}

void TestAdaptiveCli::badValuesAreUsageErrors_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QStringList assess = QStringList{QStringLiteral("assess")} + fig6();
    const QStringList simulate = QStringList{QStringLiteral("simulate")} + fig6() +
                                 QStringList{QStringLiteral("--opponent"), opponent("weak-keeper")};
    QTest::newRow("selection")
        << (assess + QStringList{QStringLiteral("--selection"), QStringLiteral("random")})
        << QStringLiteral("--selection takes proportional, thompson or greedy-mode, not 'random'");
    QTest::newRow("discount 0") << (assess +
                                    QStringList{QStringLiteral("--discount"), QStringLiteral("0")})
                                << QStringLiteral("--discount takes a number G with 0 < G <= 1");
    QTest::newRow("discount 1.5") << (assess + QStringList{QStringLiteral("--discount"),
                                                           QStringLiteral("1.5")})
                                  << QStringLiteral("not '1.5'");
    QTest::newRow("discount text")
        << (QStringList{QStringLiteral("pick")} + fig6() +
            QStringList{QStringLiteral("--discount"), QStringLiteral("half")})
        << QStringLiteral("not 'half'");
    QTest::newRow("samples") << (assess +
                                 QStringList{QStringLiteral("--samples"), QStringLiteral("0")})
                             << QStringLiteral("--samples takes a whole number of at least 1");
    QTest::newRow("map selection")
        << (QStringList{QStringLiteral("map")} + fig6() +
            QStringList{QStringLiteral("--selection"), QStringLiteral("Thompson")})
        << QStringLiteral("not 'Thompson'");
    QTest::newRow("switch-at alone")
        << (simulate + QStringList{QStringLiteral("--switch-at"), QStringLiteral("10")})
        << QStringLiteral("--switch-at needs --switch-to");
    QTest::newRow("switch-at negative")
        << (simulate + QStringList{QStringLiteral("--switch-to"), opponent("high-press"),
                                   QStringLiteral("--switch-at"), QStringLiteral("-1")})
        << QStringLiteral("--switch-at takes a whole number of at least 0");
    QTest::newRow("policy")
        << (simulate + QStringList{QStringLiteral("--policy"), QStringLiteral("horizon")})
        << QStringLiteral(
               "--policy takes coach, uniform, weights, oracle or commit, not 'horizon'");
    QTest::newRow("simulate discount")
        << (simulate + QStringList{QStringLiteral("--discount"), QStringLiteral("-0.5")})
        << QStringLiteral("--discount takes");
}

void TestAdaptiveCli::badValuesAreUsageErrors()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const ProcessRun r = coach(args);
    QCOMPARE(r.code, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
}

void TestAdaptiveCli::defaultFlagsChangeNothing()
{
    // The paper's method spelt out is the paper's method, byte for byte.
    const QStringList spelt{QStringLiteral("--selection"), QStringLiteral("proportional"),
                            QStringLiteral("--discount"), QStringLiteral("1")};
    for (const char *command : {"assess", "pick", "map"}) {
        for (const QStringList &extra : {QStringList{}, QStringList{QStringLiteral("--json")}}) {
            const QStringList base = QStringList{QString::fromLatin1(command)} + fig6() + extra +
                                     QStringList{QStringLiteral("--seed"), QStringLiteral("4")};
            const QStringList args =
                command == QByteArrayView("pick") ? base : base.mid(0, base.size() - 2);
            const ProcessRun plain = coach(args);
            const ProcessRun explicitly = coach(args + spelt);
            QCOMPARE(plain.code, 0);
            QCOMPARE(explicitly.out, plain.out);
        }
    }
}

void TestAdaptiveCli::thompsonProbabilitiesAreSampledEstimates()
{
    const QStringList args = QStringList{QStringLiteral("assess")} + fig6() +
                             QStringList{QStringLiteral("--selection"), QStringLiteral("thompson"),
                                         QStringLiteral("--json")};
    const ProcessRun r = coach(args);
    QCOMPARE(r.code, 0);
    const QJsonObject o = r.json();
    QCOMPARE(o.value(QStringLiteral("selection")).toString(), QStringLiteral("thompson"));
    QCOMPARE(o.value(QStringLiteral("samples")).toInt(), 1000);
    const QJsonArray plans = o.value(QStringLiteral("plans")).toArray();
    QCOMPARE(plans.size(), 2);
    const double a = plans[0].toObject().value(QStringLiteral("probability")).toDouble();
    const double b = plans[1].toObject().value(QStringLiteral("probability")).toDouble();
    QCOMPARE(a + b, 1.0);
    // Thompson's chance for A is about 0.2, not the proportional 1/3; whole thousandths.
    QVERIFY2(a > 0.15 && a < 0.26, qPrintable(QString::number(a)));
    QCOMPARE(std::round(a * 1000), a * 1000);
    QCOMPARE(coach(args).out, r.out); // seeded
    const ProcessRun fewer =
        coach(args + QStringList{QStringLiteral("--samples"), QStringLiteral("40")});
    QCOMPARE(fewer.json().value(QStringLiteral("samples")).toInt(), 40);
    const double a40 = fewer.json()
                           .value(QStringLiteral("plans"))
                           .toArray()[0]
                           .toObject()
                           .value(QStringLiteral("probability"))
                           .toDouble();
    QCOMPARE(std::round(a40 * 40), a40 * 40);
    const ProcessRun text = coach(args.mid(0, args.size() - 1));
    QVERIFY(text.out.contains("probabilities estimated from 1000 Thompson draws"));
}

void TestAdaptiveCli::greedyModePicksTheBestScore()
{
    for (const char *seed : {"1", "2", "3", "4"}) {
        const ProcessRun r =
            coach(QStringList{QStringLiteral("pick")} + fig6() +
                  QStringList{QStringLiteral("--selection"), QStringLiteral("greedy-mode"),
                              QStringLiteral("--seed"), QString::fromLatin1(seed),
                              QStringLiteral("--json")});
        QCOMPARE(r.code, 0);
        QCOMPARE(r.json().value(QStringLiteral("plan")).toString(), QStringLiteral("B"));
        QCOMPARE(r.json().value(QStringLiteral("probability")).toDouble(), 1.0);
        QCOMPARE(r.json().value(QStringLiteral("selection")).toString(),
                 QStringLiteral("greedy-mode"));
    }
}

void TestAdaptiveCli::contextMemoryIsReadAndShown()
{
    const QString memory =
        writeTestFile(mDir.filePath(QStringLiteral("context.memory.xml")),
                      "<coachmemory format=\"2\">\n"
                      "  <expert name=\"pass\">\n"
                      "    <record key=\"pass\" success=\"1\" failure=\"1\"/>\n"
                      "    <record key=\"pass@36&gt;39\" success=\"0\" failure=\"4\"/>\n"
                      "  </expert>\n"
                      "</coachmemory>\n");
    const QStringList args =
        QStringList{QStringLiteral("assess")} + fig6() +
        QStringList{QStringLiteral("--memory"), memory, QStringLiteral("--json")};
    // Without --context the kind-wide record: B's pass 2/4.
    const ProcessRun plain = coach(args);
    QCOMPARE(plain.code, 0);
    const auto passOf = [](const ProcessRun &r, int plan) {
        return r.json()
            .value(QStringLiteral("plans"))
            .toArray()[plan]
            .toObject()
            .value(QStringLiteral("experts"))
            .toObject()
            .value(QStringLiteral("pass"))
            .toDouble();
    };
    QCOMPARE(passOf(plain, 1), 0.5);
    const ProcessRun context = coach(args + QStringList{QStringLiteral("--context")});
    QCOMPARE(context.code, 0);
    // w = 4/8: 0.5 * 1/6 + 0.5 * 1/2 = 1/3.
    QVERIFY(std::abs(passOf(context, 1) - 1.0 / 3) < 1e-12);
    QCOMPARE(passOf(context, 0), 0.5); // A passes 37 > 39: no observation there
    const QJsonObject record = context.json()
                                   .value(QStringLiteral("plans"))
                                   .toArray()[1]
                                   .toObject()
                                   .value(QStringLiteral("records"))
                                   .toArray()[0]
                                   .toObject();
    const QJsonObject c = record.value(QStringLiteral("context")).toObject();
    QCOMPARE(c.value(QStringLiteral("key")).toString(), QStringLiteral("pass@36>39"));
    QCOMPARE(c.value(QStringLiteral("weight")).toDouble(), 0.5);
    QCOMPARE(c.value(QStringLiteral("failure")).toInt(), 4);
}

void TestAdaptiveCli::learnRefusesAContextMemory()
{
    const QByteArray data = "<coachmemory format=\"2\">\n"
                            "  <expert name=\"goalshot\">\n"
                            "    <record key=\"goalshot@39\" success=\"1\" failure=\"0\"/>\n"
                            "  </expert>\n"
                            "</coachmemory>\n";
    const QString memory = writeTestFile(mDir.filePath(QStringLiteral("learn.memory.xml")), data);
    const ProcessRun r = coach({QStringLiteral("learn"), memory, QStringLiteral("--planbase"),
                                fig6()[0], QStringLiteral("--plan"), QStringLiteral("B"),
                                QStringLiteral("--outcome"), QStringLiteral("success")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("holds context records (format 2)"), r.err.constData());
    QFile f(memory);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), data); // untouched
}

void TestAdaptiveCli::badContextKeyIsAnError()
{
    const QString memory =
        writeTestFile(mDir.filePath(QStringLiteral("bad.memory.xml")),
                      "<coachmemory format=\"1\">\n"
                      "  <expert name=\"pass\">\n"
                      "    <record key=\"pass@36&gt;39\" success=\"0\" failure=\"4\"/>\n"
                      "  </expert>\n"
                      "</coachmemory>\n");
    const ProcessRun r =
        coach(QStringList{QStringLiteral("assess")} + fig6() +
              QStringList{QStringLiteral("--memory"), memory, QStringLiteral("--context")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("bad.memory.xml:3:5: error: record 'pass@36>39' in expert 'pass' is "
                            "a context record, which needs <coachmemory format=\"2\">"),
             r.err.constData());
}

void TestAdaptiveCli::mapTakesTheOptions()
{
    const QStringList args = QStringList{QStringLiteral("map")} + fig6() +
                             QStringList{QStringLiteral("--selection"),
                                         QStringLiteral("greedy-mode"), QStringLiteral("--json")};
    const ProcessRun r = coach(args);
    QCOMPARE(r.code, 0);
    int cells = 0;
    for (const QJsonValue &v : r.json().value(QStringLiteral("regions")).toArray()) {
        const QJsonObject cell = v.toObject();
        if (cell.value(QStringLiteral("applicable")).toInt() == 0)
            continue;
        ++cells;
        QCOMPARE(cell.value(QStringLiteral("probability")).toDouble(), 1.0);
    }
    QVERIFY(cells > 0);
    QCOMPARE(r.json().value(QStringLiteral("selection")).toString(), QStringLiteral("greedy-mode"));
}

void TestAdaptiveCli::simulateSwitchesOpponent()
{
    const QStringList args = QStringList{QStringLiteral("simulate")} + offense("edge-of-box") +
                             QStringList{QStringLiteral("--opponent"),  opponent("weak-keeper"),
                                         QStringLiteral("--switch-to"), opponent("zonal-wings"),
                                         QStringLiteral("--switch-at"), QStringLiteral("200"),
                                         QStringLiteral("--episodes"),  QStringLiteral("400"),
                                         QStringLiteral("--policy"),    QStringLiteral("oracle"),
                                         QStringLiteral("--stats"),     QStringLiteral("--json")};
    const ProcessRun r = coach(args);
    QCOMPARE(r.code, 0);
    const QJsonObject o = r.json();
    QCOMPARE(o.value(QStringLiteral("switch_at")).toInt(), 200);
    QCOMPARE(o.value(QStringLiteral("oracle_rate")).toDouble(), 0.8);       // long-range-shot
    QCOMPARE(o.value(QStringLiteral("oracle_rate_after")).toDouble(), 0.4); // still the best
    const QJsonObject learning = o.value(QStringLiteral("learning")).toObject();
    QCOMPARE(learning.value(QStringLiteral("last100_expected")).toDouble(), 0.4);
    QVERIFY(learning.value(QStringLiteral("recovery")).toInt() >= 20);
    QCOMPARE(coach(args).out, r.out); // seeded
    // Without a switch the plans' rates stay those of the first opponent.
    const ProcessRun text = coach(args.mid(0, args.size() - 1));
    QVERIFY(text.out.contains(
        "opponent switched after 200 episodes; best plan's true rate then 0.400"));
    QVERIFY(text.out.contains("after the switch, episodes to recover"));
    const ProcessRun missing =
        coach(QStringList{args.mid(0, 5)} +
              QStringList{QStringLiteral("--switch-to"),
                          mDir.filePath(QStringLiteral("none.opponent.xml"))});
    QCOMPARE(missing.code, 1);
}

void TestAdaptiveCli::adaptivePresetIsItsFlags()
{
    const QStringList base =
        QStringList{QStringLiteral("simulate")} + offense("left-wing-attack") +
        QStringList{QStringLiteral("--opponent"), opponent("near-post-keeper"),
                    QStringLiteral("--episodes"), QStringLiteral("300"), QStringLiteral("--json")};
    const ProcessRun preset = coach(base + QStringList{QStringLiteral("--adaptive")});
    const ProcessRun flags =
        coach(base + QStringList{QStringLiteral("--selection"), QStringLiteral("thompson"),
                                 QStringLiteral("--context"), QStringLiteral("--detect-change"),
                                 QStringLiteral("--sharpen"), QStringLiteral("100")});
    QCOMPARE(preset.code, 0);
    QCOMPARE(preset.out, flags.out);
    const QJsonObject o = preset.json();
    QCOMPARE(o.value(QStringLiteral("selection")).toString(), QStringLiteral("thompson"));
    QCOMPARE(o.value(QStringLiteral("context")).toBool(), true);
    QCOMPARE(o.value(QStringLiteral("discount")).toDouble(), 1.0);
    QCOMPARE(o.value(QStringLiteral("detect_change")).toBool(), true);
    QCOMPARE(o.value(QStringLiteral("sharpen")).toDouble(), 100.0);
    const ProcessRun text = coach(base.mid(0, base.size() - 1) << QStringLiteral("--adaptive"));
    QVERIFY2(text.out.contains("sharpening over 100 plays"), text.out.constData());
    QCOMPARE(o.value(QStringLiteral("success_factor")).toDouble(), 1.0);
    QCOMPARE(o.value(QStringLiteral("failure_factor")).toDouble(), 1.0);
    // An explicit flag overrides the preset, the sharpening and a factor too.
    const ProcessRun unsharpened =
        coach(base + QStringList{QStringLiteral("--adaptive"), QStringLiteral("--sharpen"),
                                 QStringLiteral("0"), QStringLiteral("--success-factor"),
                                 QStringLiteral("2")});
    QCOMPARE(unsharpened.json().value(QStringLiteral("sharpen")).toDouble(), 0.0);
    QCOMPARE(unsharpened.json().value(QStringLiteral("success_factor")).toDouble(), 2.0);
    QCOMPARE(unsharpened.json().value(QStringLiteral("failure_factor")).toDouble(), 1.0);
    QVERIFY(unsharpened.out != preset.out);
    const ProcessRun greedy =
        coach(base + QStringList{QStringLiteral("--adaptive"), QStringLiteral("--selection"),
                                 QStringLiteral("greedy-mode")});
    QCOMPARE(greedy.json().value(QStringLiteral("selection")).toString(),
             QStringLiteral("greedy-mode"));
    // The paper's policy differs from it on this opponent.
    QVERIFY(coach(base).out != preset.out);
}

void TestAdaptiveCli::commitIsAReferenceRun()
{
    const QStringList base = QStringList{QStringLiteral("simulate")} + offense("edge-of-box") +
                             QStringList{QStringLiteral("--opponent"), opponent("high-press"),
                                         QStringLiteral("--episodes"), QStringLiteral("150"),
                                         QStringLiteral("--adaptive"), QStringLiteral("--stats"),
                                         QStringLiteral("--json")};
    const ProcessRun commit =
        coach(base + QStringList{QStringLiteral("--policy"), QStringLiteral("commit")});
    QCOMPARE(commit.code, 0);
    const QJsonObject o = commit.json();
    QCOMPARE(o.value(QStringLiteral("policy")).toString(), QStringLiteral("commit"));
    // It is the Coach with its options: they are reported as for coach.
    QCOMPARE(o.value(QStringLiteral("selection")).toString(), QStringLiteral("thompson"));
    QCOMPARE(o.value(QStringLiteral("detect_change")).toBool(), true);
    // Its first 50 episodes are coach's; the last 100 are not drawn, so
    // it chooses other plans than coach does.
    const ProcessRun coachRun = coach(base);
    const auto first = [](const QJsonObject &r) {
        return r.value(QStringLiteral("windows")).toArray().first().toDouble();
    };
    QCOMPARE(first(o), first(coachRun.json()));
    const auto chosen = [](const QJsonObject &r) {
        QList<int> counts;
        for (const QJsonValue &p : r.value(QStringLiteral("plans")).toArray())
            counts.append(p.toObject().value(QStringLiteral("chosen")).toInt());
        return counts;
    };
    QVERIFY(chosen(o) != chosen(coachRun.json()));
    const ProcessRun text =
        coach(base.mid(0, base.size() - 1) +
              QStringList{QStringLiteral("--policy"), QStringLiteral("commit")});
    QVERIFY2(text.out.contains("policy commit"), text.out.constData());
}

void TestAdaptiveCli::runsRepeatWithSuccessiveSeeds()
{
    const QStringList base = QStringList{QStringLiteral("simulate")} + offense("counter-attack") +
                             QStringList{QStringLiteral("--opponent"), opponent("high-press"),
                                         QStringLiteral("--episodes"), QStringLiteral("100"),
                                         QStringLiteral("--json"),     QStringLiteral("--seed")};
    const ProcessRun three = coach(
        base + QStringList{QStringLiteral("7"), QStringLiteral("--runs"), QStringLiteral("3")});
    QCOMPARE(three.code, 0);
    const QJsonArray runs = three.json().value(QStringLiteral("runs")).toArray();
    QCOMPARE(runs.size(), 3);
    for (int i = 0; i < 3; ++i) {
        QJsonObject single = coach(base + QStringList{QString::number(7 + i)}).json();
        QJsonObject run = runs[i].toObject();
        run.remove(QStringLiteral("seed"));
        QCOMPARE(run, single);
    }
}

QTEST_GUILESS_MAIN(TestAdaptiveCli)
#include "tst_adaptive_cli.moc"
