// SPDX-License-Identifier: GPL-3.0-or-later
// The coach command end to end, through exactly the surface of docs/cli.md.
#include "processrun.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

using sc::test::ProcessRun;
using sc::test::runProcess;
using sc::test::writeTestFile;

class TestCli : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void helpAndUsage();
    void version();
    void validate();
    void applicableJson();
    void applicableExplain();
    void applicableInASetPiece();
    void assessFig6Sequence();
    void assessFactors();
    void pickIsSeeded();
    void pickFrequencies();
    void noApplicablePlan();
    void learnLeavesMemoryOnError();
    void corruptMemoryIsAnError();
    void bench();
    void budgetReported();
    void simulate();
    void simulateTableIsAligned();
    void usageLinesListEveryOption();
    void exitStatusRule_data();
    void exitStatusRule();

private:
    using Run = ProcessRun;
    Run coach(const QStringList &args) const;
    QString source(const QString &relative) const
    {
        return QStringLiteral(SC_SOURCE_DIR "/") + relative;
    }
    QString fig6() const { return source(QStringLiteral("planbases/paper-fig6.planbase.xml")); }
    QString fig6Situation() const
    {
        return source(QStringLiteral("planbases/situations/paper-fig6.situation.xml"));
    }
    QString writeTemp(const QString &name, const QByteArray &data);

    QTemporaryDir mDir;
};

TestCli::Run TestCli::coach(const QStringList &args) const
{
    return runProcess(QStringLiteral(COACH_BINARY), args);
}

QString TestCli::writeTemp(const QString &name, const QByteArray &data)
{
    return writeTestFile(mDir.filePath(name), data);
}

void TestCli::initTestCase()
{
    QVERIFY(mDir.isValid());
    QVERIFY(QFile::exists(QStringLiteral(COACH_BINARY)));
}

void TestCli::helpAndUsage()
{
    QCOMPARE(coach({}).code, 2);
    QCOMPARE(coach({QStringLiteral("frobnicate")}).code, 2);
    const Run help = coach({QStringLiteral("--help")});
    QCOMPARE(help.code, 0);
    for (const char *cmd : {"validate", "applicable", "assess", "pick", "learn", "bench", "map"}) {
        QVERIFY2(help.out.contains(cmd), cmd);
        const Run h = coach({QString::fromLatin1(cmd), QStringLiteral("--help")});
        QCOMPARE(h.code, 0);
        QVERIFY2(h.out.contains("Usage: coach " + QByteArray(cmd)), h.out.constData());
    }
    QCOMPARE(coach({QStringLiteral("applicable"), fig6()}).code, 2); // missing SITUATION
    QCOMPARE(
        coach({QStringLiteral("applicable"), fig6(), fig6Situation(), QStringLiteral("--bogus")})
            .code,
        2);
    QCOMPARE(coach({QStringLiteral("assess"), fig6(), fig6Situation(),
                    QStringLiteral("--success-factor"), QStringLiteral("-1")})
                 .code,
             2);
    QCOMPARE(coach({QStringLiteral("pick"), fig6(), fig6Situation(), QStringLiteral("--seed"),
                    QStringLiteral("x")})
                 .code,
             2);
}

// The release, the commit it was built from, the formats it reads.
void TestCli::version()
{
    const Run v = coach({QStringLiteral("--version")});
    QCOMPARE(v.code, 0);
    const QStringList lines = QString::fromUtf8(v.out).split(u'\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 4);
    QCOMPARE(lines[0], QStringLiteral("coach " SC_PROJECT_VERSION));
    // `git describe --always --dirty` of a checkout, "unknown" from a tarball.
    static const QRegularExpression commit(
        QStringLiteral("^commit: (unknown|([\\w.-]+-g)?[0-9a-f]{7,40}(-dirty)?)$"));
    QVERIFY2(commit.match(lines[1]).hasMatch(), qPrintable(lines[1]));
    QCOMPARE(lines[2], QStringLiteral("planbase format: 1"));
    QCOMPARE(lines[3], QStringLiteral("memory format: 1"));
}

void TestCli::validate()
{
    const Run ok = coach({QStringLiteral("validate"), fig6(),
                          source(QStringLiteral("planbases/ssl-offense.planbase.xml"))});
    QCOMPARE(ok.code, 0);
    QVERIFY(ok.out.contains("paper-fig6.planbase.xml: ok"));
    QVERIFY(ok.out.contains("2 plan(s)"));

    const QString broken = writeTemp(
        QStringLiteral("broken.planbase.xml"),
        "<?xml version=\"1.0\"?>\n<planbase name=\"x\">\n  <plan name=\"p\">\n"
        "    <variant><ballcarrier role=\"A\" regions=\"81\"/></variant>\n"
        "    <step><actions><goalshot role=\"A\"/></actions></step>\n  </plan>\n</planbase>\n");
    const Run bad = coach({QStringLiteral("validate"), fig6(), broken});
    QCOMPARE(bad.code, 1);
    QVERIFY2(bad.err.contains("broken.planbase.xml:4:"), bad.err.constData());
    QVERIFY2(bad.err.contains(": error: "), bad.err.constData());
    QVERIFY(bad.out.contains("paper-fig6.planbase.xml: ok")); // every file gets its summary

    const Run json = coach({QStringLiteral("validate"), QStringLiteral("--json"), fig6()});
    QCOMPARE(json.code, 0);
    QCOMPARE(json.json()
                 .value(QStringLiteral("files"))
                 .toArray()
                 .at(0)
                 .toObject()
                 .value(QStringLiteral("plans"))
                 .toInt(),
             2);
}

void TestCli::applicableJson()
{
    const Run r =
        coach({QStringLiteral("applicable"), fig6(), fig6Situation(), QStringLiteral("--json")});
    QCOMPARE(r.code, 0);
    const QJsonObject o = r.json();
    QCOMPARE(o.value(QStringLiteral("ballcarrier")).toObject().value(QStringLiteral("id")).toInt(),
             2);
    QCOMPARE(
        o.value(QStringLiteral("ballcarrier")).toObject().value(QStringLiteral("region")).toInt(),
        36);
    QCOMPARE(o.value(QStringLiteral("possibly_applicable")).toInt(), 2);
    const QJsonArray plans = o.value(QStringLiteral("applicable")).toArray();
    QCOMPARE(plans.size(), 2);
    QCOMPARE(plans[0].toObject().value(QStringLiteral("plan")).toString(), QStringLiteral("A"));
    QCOMPARE(plans[1].toObject().value(QStringLiteral("plan")).toString(), QStringLiteral("B"));
    QCOMPARE(plans[0].toObject().value(QStringLiteral("variant")).toInt(), 1);
    const QJsonObject binding = plans[0].toObject().value(QStringLiteral("binding")).toObject();
    QCOMPARE(binding.value(QStringLiteral("A")).toInt(), 2);
    QCOMPARE(binding.value(QStringLiteral("B")).toInt(), 3);

    const Run text = coach({QStringLiteral("applicable"), fig6(), fig6Situation()});
    QCOMPARE(text.code, 0);
    QVERIFY(text.out.contains("ball carrier: robot 2 in region 36"));
}

// docs/formats.md, "Why a plan is not applicable": for every plan that is not applicable, the first
// failing condition of each variant, 1-based, with its kind and words.
void TestCli::applicableExplain()
{
    const QString pb = writeTemp(
        QStringLiteral("why.planbase.xml"),
        "<planbase name=\"why\">\n"
        " <plan name=\"fits\"><variant><ballcarrier role=\"A\" regions=\"34\"/></variant>\n"
        "  <step><actions><goalshot role=\"A\"/></actions></step></plan>\n"
        " <plan name=\"blocked\"><variant><ballcarrier role=\"A\" regions=\"34\"/>\n"
        "   <player role=\"B\" regions=\"37\"/><passlinefree from=\"A\" to=\"B\"/></variant>\n"
        "  <variant><ballcarrier role=\"A\" regions=\"1\"/></variant>\n"
        "  <step><actions><goalshot role=\"A\"/></actions></step></plan>\n"
        " <plan name=\"crowded\"><variant><ballcarrier role=\"A\" regions=\"34\"/>\n"
        "   <opponents regions=\"58-60\" max=\"1\"/></variant>\n"
        "  <step><actions><goalshot role=\"A\"/></actions></step></plan>\n"
        "</planbase>\n");
    // Region 34's centre is (-1350, 375), region 37's (1350, 375).
    const QString situation =
        writeTemp(QStringLiteral("why.situation.xml"),
                  "<situation><ball x=\"-1350\" y=\"375\"/>\n"
                  " <own><robot id=\"3\" region=\"34\"/><robot id=\"5\" region=\"37\"/></own>\n"
                  " <opponent><robot id=\"3\" x=\"0\" y=\"420\"/><robot id=\"1\" region=\"58\"/>\n"
                  "  <robot id=\"2\" region=\"59\"/></opponent>\n"
                  "</situation>\n");
    const Run r = coach({QStringLiteral("applicable"), pb, situation, QStringLiteral("--explain"),
                         QStringLiteral("--json")});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject o = r.json();
    QCOMPARE(o.value(QStringLiteral("applicable")).toArray().size(), 1);
    const QByteArray expected =
        R"([{"plan":"blocked","variants":[)"
        R"({"condition":3,"kind":"passlinefree","text":"the pass line A\u2192B is blocked by opponent 3","variant":1},)"
        R"({"condition":1,"kind":"ballcarrier","text":"the ball carrier is not in region 1","variant":2}]},)"
        R"({"plan":"crowded","variants":[)"
        R"({"condition":2,"kind":"opponents","text":"at most 1 opponent in 58-60, 2 there","variant":1}]}])";
    QCOMPARE(QJsonDocument(o.value(QStringLiteral("explanations")).toArray())
                 .toJson(QJsonDocument::Compact),
             QJsonDocument::fromJson(expected).toJson(QJsonDocument::Compact));

    // The text form: the same, one line per variant, after the usual output.
    const Run plain = coach({QStringLiteral("applicable"), pb, situation});
    const Run text =
        coach({QStringLiteral("applicable"), pb, situation, QStringLiteral("--explain")});
    QCOMPARE(text.code, 0);
    QVERIFY(text.out.startsWith(plain.out));
    QCOMPARE(text.out.mid(plain.out.size()),
             QByteArray("not applicable: 2 plan(s)\n"
                        "  blocked variant 1: condition 3 (passlinefree): the pass line "
                        "A\xe2\x86\x92"
                        "B is blocked by opponent 3\n"
                        "  blocked variant 2: condition 1 (ballcarrier): the ball carrier is not "
                        "in region 1\n"
                        "  crowded variant 1: condition 2 (opponents): at most 1 opponent in "
                        "58-60, 2 there\n"));
    // Without --explain nothing is added.
    QVERIFY(!plain.out.contains("not applicable"));
    const Run json = coach({QStringLiteral("applicable"), pb, situation, QStringLiteral("--json")});
    QVERIFY(!json.json().contains(QStringLiteral("explanations")));
}

void TestCli::applicableInASetPiece()
{
    // The bundled free kick: the set play applies; the running-play plans
    // say why not, in both forms, with no condition to point at.
    const QString setPlays = source(QStringLiteral("planbases/ssl-setplays.planbase.xml"));
    const QString offense = source(QStringLiteral("planbases/ssl-offense.planbase.xml"));
    const QString freeKick =
        source(QStringLiteral("planbases/situations/setplays/free-kick-edge-of-box.situation.xml"));
    const Run r = coach({QStringLiteral("applicable"), setPlays, freeKick});
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY2(r.out.contains("applicable: 1 plan(s)\n  free-kick-edge-of-box  variant 1  A=3 B=4\n"),
             r.out.constData());
    const Run text =
        coach({QStringLiteral("applicable"), offense, freeKick, QStringLiteral("--explain")});
    QCOMPARE(text.code, 0);
    QVERIFY(text.out.contains("possibly applicable: 0 plan(s)\napplicable: 0 plan(s)\n"));
    QVERIFY2(
        text.out.contains("  left-wing-cross variant 1: the variant has no gamestate condition, "
                          "so it applies in running play only; the game state is "
                          "direct-free-ours\n"),
        text.out.constData());
    const Run json = coach({QStringLiteral("applicable"), offense, freeKick,
                            QStringLiteral("--explain"), QStringLiteral("--json")});
    const QJsonObject first = json.json()
                                  .value(QStringLiteral("explanations"))
                                  .toArray()
                                  .first()
                                  .toObject()
                                  .value(QStringLiteral("variants"))
                                  .toArray()
                                  .first()
                                  .toObject();
    QVERIFY(first.value(QStringLiteral("condition")).isNull());
    QCOMPARE(first.value(QStringLiteral("kind")).toString(), QStringLiteral("gamestate"));
}

void TestCli::assessFig6Sequence()
{
    const QString memory =
        mDir.filePath(QStringLiteral("fig6.memory.xml")); // does not exist yet: empty memory
    auto probabilities = [&] {
        const Run r = coach({QStringLiteral("assess"), fig6(), fig6Situation(),
                             QStringLiteral("--memory"), memory, QStringLiteral("--json")});
        const QJsonArray plans = r.json().value(QStringLiteral("plans")).toArray();
        return std::pair{plans[0].toObject().value(QStringLiteral("probability")).toDouble(),
                         plans[1].toObject().value(QStringLiteral("probability")).toDouble()};
    };
    auto near = [](double a, double b) { return qAbs(a - b) <= 0.005; };

    const Run first =
        coach({QStringLiteral("assess"), fig6(), fig6Situation(), QStringLiteral("--json")});
    QCOMPARE(first.code, 0);
    const QJsonObject b = first.json().value(QStringLiteral("plans")).toArray()[1].toObject();
    QCOMPARE(
        b.value(QStringLiteral("experts")).toObject().value(QStringLiteral("dribble")).toDouble(),
        1.0);
    QCOMPARE(b.value(QStringLiteral("score")).toDouble(), 0.125);
    auto [a0, b0] = probabilities();
    QVERIFY(near(a0, 1.0 / 3) && near(b0, 2.0 / 3));

    const Run l1 =
        coach({QStringLiteral("learn"), memory, QStringLiteral("--planbase"), fig6(),
               QStringLiteral("--plan"), QStringLiteral("B"), QStringLiteral("--outcome"),
               QStringLiteral("failed"), QStringLiteral("--step"), QStringLiteral("1"),
               QStringLiteral("--action"), QStringLiteral("1")});
    QVERIFY2(l1.code == 0, l1.err.constData());
    auto [a1, b1] = probabilities();
    QVERIFY2(near(a1, 0.43) && near(b1, 0.57), qPrintable(QStringLiteral("%1 %2").arg(a1).arg(b1)));

    const Run l2 =
        coach({QStringLiteral("learn"), memory, QStringLiteral("--planbase"), fig6(),
               QStringLiteral("--plan"), QStringLiteral("A"), QStringLiteral("--outcome"),
               QStringLiteral("success"), QStringLiteral("--json")});
    QVERIFY2(l2.code == 0, l2.err.constData());
    QCOMPARE(l2.json().value(QStringLiteral("changed")).toArray().size(),
             4); // dribble, goalshot, pass, standard/A
    auto [a2, b2] = probabilities();
    QVERIFY2(near(a2, 0.57) && near(b2, 0.43), qPrintable(QStringLiteral("%1 %2").arg(a2).arg(b2)));

    QFile f(memory);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray xml = f.readAll();
    QVERIFY(xml.contains("<coachmemory format=\"1\">"));
    QVERIFY2(xml.contains("key=\"pass\" success=\"1\" failure=\"1\""), xml.constData());
}

void TestCli::assessFactors()
{
    const QString memory =
        writeTemp(QStringLiteral("factors.memory.xml"),
                  "<coachmemory format=\"1\"><expert name=\"standard\">"
                  "<record key=\"A\" success=\"3\" failure=\"1\"/></expert></coachmemory>\n");
    const Run r = coach({QStringLiteral("assess"), fig6(), fig6Situation(),
                         QStringLiteral("--memory"), memory, QStringLiteral("--success-factor"),
                         QStringLiteral("2"), QStringLiteral("--json")});
    QCOMPARE(r.code, 0);
    const QJsonObject a = r.json().value(QStringLiteral("plans")).toArray()[0].toObject();
    QCOMPARE(
        a.value(QStringLiteral("experts")).toObject().value(QStringLiteral("standard")).toDouble(),
        7.0 / 9.0);
}

void TestCli::pickIsSeeded()
{
    const QStringList args{QStringLiteral("pick"), fig6(),
                           fig6Situation(),        QStringLiteral("--seed"),
                           QStringLiteral("7"),    QStringLiteral("--json")};
    const Run a = coach(args);
    const Run b = coach(args);
    QCOMPARE(a.code, 0);
    QCOMPARE(a.out, b.out);
    const QJsonObject o = a.json();
    QVERIFY(o.value(QStringLiteral("plan")).toString() == u"A" ||
            o.value(QStringLiteral("plan")).toString() == u"B");
    QCOMPARE(o.value(QStringLiteral("seed")).toInt(), 7);
    QVERIFY(o.value(QStringLiteral("binding")).toObject().contains(QStringLiteral("B")));
}

void TestCli::pickFrequencies()
{
    int b = 0;
    const int n = 200;
    for (int seed = 0; seed < n; ++seed) {
        const Run r =
            coach({QStringLiteral("pick"), fig6(), fig6Situation(), QStringLiteral("--seed"),
                   QString::number(seed), QStringLiteral("--json")});
        QCOMPARE(r.code, 0);
        b += r.json().value(QStringLiteral("plan")).toString() == u"B";
    }
    // 2/3 expected, standard deviation 0.033: allow 4 of them.
    QVERIFY2(qAbs(double(b) / n - 2.0 / 3) < 0.134, qPrintable(QString::number(b)));
}

void TestCli::noApplicablePlan()
{
    const QString nobody = writeTemp(
        QStringLiteral("loose-ball.situation.xml"),
        "<situation><ball x=\"0\" y=\"0\"/><own><robot id=\"1\" x=\"2000\" y=\"0\"/></own>"
        "<opponent/></situation>\n");
    const Run pick = coach({QStringLiteral("pick"), fig6(), nobody, QStringLiteral("--json")});
    QCOMPARE(pick.code, 0);
    QVERIFY(pick.json().contains(QStringLiteral("plan")));
    QVERIFY(pick.json().value(QStringLiteral("plan")).isNull());
    const Run app = coach({QStringLiteral("applicable"), fig6(), nobody, QStringLiteral("--json")});
    QCOMPARE(app.code, 0);
    QVERIFY(app.json().value(QStringLiteral("ballcarrier")).isNull());
    QVERIFY(app.json().value(QStringLiteral("applicable")).toArray().isEmpty());
    const Run assess = coach({QStringLiteral("assess"), fig6(), nobody, QStringLiteral("--json")});
    QVERIFY(assess.json().value(QStringLiteral("plans")).toArray().isEmpty());
}

void TestCli::learnLeavesMemoryOnError()
{
    const QByteArray original =
        "<coachmemory format=\"1\">\n  <expert name=\"pass\">\n"
        "    <record key=\"pass\" success=\"4\" failure=\"2\"/>\n  </expert>\n</coachmemory>\n";
    const QString memory = writeTemp(QStringLiteral("keep.memory.xml"), original);
    const QString pb = fig6();
    auto learn = [&](QStringList extra) {
        return coach(
            QStringList{QStringLiteral("learn"), memory, QStringLiteral("--planbase"), pb} + extra);
    };
    QCOMPARE(learn({QStringLiteral("--plan"), QStringLiteral("Z"), QStringLiteral("--outcome"),
                    QStringLiteral("success")})
                 .code,
             1);
    QCOMPARE(learn({QStringLiteral("--plan"), QStringLiteral("A"), QStringLiteral("--outcome"),
                    QStringLiteral("failed"), QStringLiteral("--step"), QStringLiteral("9")})
                 .code,
             1);
    QCOMPARE(learn({QStringLiteral("--plan"), QStringLiteral("A"), QStringLiteral("--outcome"),
                    QStringLiteral("failed"), QStringLiteral("--step"), QStringLiteral("1"),
                    QStringLiteral("--action"), QStringLiteral("2")})
                 .code,
             1);
    QCOMPARE(learn({QStringLiteral("--plan"), QStringLiteral("A"), QStringLiteral("--outcome"),
                    QStringLiteral("won")})
                 .code,
             2);
    QCOMPARE(learn({QStringLiteral("--plan"), QStringLiteral("A"), QStringLiteral("--outcome"),
                    QStringLiteral("aborted")})
                 .code,
             2);
    QCOMPARE(learn({QStringLiteral("--outcome"), QStringLiteral("success")}).code, 2);
    QFile f(memory);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), original);
    f.close();
    const Run ok =
        learn({QStringLiteral("--plan"), QStringLiteral("A"), QStringLiteral("--outcome"),
               QStringLiteral("aborted"), QStringLiteral("--step"), QStringLiteral("2")});
    QVERIFY2(ok.code == 0, ok.err.constData());
    QVERIFY(ok.out.contains("pass/pass: 4/2 -> 5/2"));
    QVERIFY(ok.out.contains("standard/A: 0/0 -> 0/1"));
}

void TestCli::corruptMemoryIsAnError()
{
    const QByteArray garbage =
        "<coachmemory format=\"1\"><expert name=\"pass\"><record key=\"pass\" success=\"-3\"/>";
    const QString memory = writeTemp(QStringLiteral("corrupt.memory.xml"), garbage);
    const Run assess = coach(
        {QStringLiteral("assess"), fig6(), fig6Situation(), QStringLiteral("--memory"), memory});
    QCOMPARE(assess.code, 1);
    QVERIFY2(assess.err.contains("corrupt.memory.xml:1:"), assess.err.constData());
    const Run learn = coach({QStringLiteral("learn"), memory, QStringLiteral("--planbase"), fig6(),
                             QStringLiteral("--plan"), QStringLiteral("A"),
                             QStringLiteral("--outcome"), QStringLiteral("success")});
    QCOMPARE(learn.code, 1);
    QFile f(memory);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), garbage); // never silently reset
}

void TestCli::bench()
{
    const Run r =
        coach({QStringLiteral("bench"), fig6(), fig6Situation(), QStringLiteral("--iterations"),
               QStringLiteral("200"), QStringLiteral("--json")});
    QCOMPARE(r.code, 0);
    const QJsonObject o = r.json();
    QCOMPARE(o.value(QStringLiteral("iterations")).toInt(), 200);
    QCOMPARE(o.value(QStringLiteral("plans")).toInt(), 2);
    QCOMPARE(o.value(QStringLiteral("possibly_applicable")).toInt(), 2);
    QCOMPARE(o.value(QStringLiteral("applicable")).toInt(), 2);
    QCOMPARE(o.value(QStringLiteral("picks")).toInt(), 200);
    for (const char *key : {"median_us", "mean_us", "p99_us", "explain_us", "map_us"})
        QVERIFY2(o.value(QLatin1String(key)).toDouble() > 0, key);
    QCOMPARE(o.value(QStringLiteral("explained")).toInt(), 0); // both plans are applicable
    // Timings to 3 decimals at most, no float noise (0.8679400000000018).
    const QRegularExpression noisy(QStringLiteral("[0-9]\\.[0-9]{4,}"));
    QVERIFY2(!noisy.match(QString::fromUtf8(r.out)).hasMatch(), r.out.constData());
    QCOMPARE(coach({QStringLiteral("bench"), fig6(), fig6Situation(),
                    QStringLiteral("--iterations"), QStringLiteral("0")})
                 .code,
             2);
}

// The adversarial family from sc-planbasegen: proven not applicable with
// the default budget; with a tiny one the plans are given up and listed in
// `bench` and `assess --json`.
void TestCli::budgetReported()
{
    const QString pb = mDir.filePath(QStringLiteral("adversarial.planbase.xml"));
    const QString situation = mDir.filePath(QStringLiteral("adversarial.situation.xml"));
    QProcess gen;
    gen.start(QStringLiteral(PLANBASEGEN_BINARY),
              {QStringLiteral("--adversarial"), QStringLiteral("8"), QStringLiteral("--plans"),
               QStringLiteral("3"), QStringLiteral("--output"), pb, QStringLiteral("--situation"),
               situation});
    QVERIFY(gen.waitForFinished(60000));
    QCOMPARE(gen.exitCode(), 0);
    auto bench = [&](const QStringList &extra) {
        return coach(QStringList{QStringLiteral("bench"), pb, situation,
                                 QStringLiteral("--iterations"), QStringLiteral("3")} +
                     extra);
    };
    const QJsonObject proven = bench({QStringLiteral("--json")}).json();
    QCOMPARE(proven.value(QStringLiteral("possibly_applicable")).toInt(), 3);
    QCOMPARE(proven.value(QStringLiteral("applicable")).toInt(), 0);
    QCOMPARE(proven.value(QStringLiteral("check_nodes")).toInt(), 0);
    QCOMPARE(proven.value(QStringLiteral("budget_exhausted")).toInt(), 0);
    QCOMPARE(proven.value(QStringLiteral("node_budget")).toInt(), 2000);

    const Run tiny =
        bench({QStringLiteral("--node-budget"), QStringLiteral("10"), QStringLiteral("--json")});
    QCOMPARE(tiny.code, 0);
    QCOMPARE(tiny.json().value(QStringLiteral("budget_exhausted")).toInt(), 3);
    QCOMPARE(tiny.json().value(QStringLiteral("budget_exhausted_plans")).toArray().size(), 3);
    const Run text = bench({QStringLiteral("--node-budget"), QStringLiteral("10")});
    QVERIFY2(text.out.contains("exhausted by 3 plan(s)"), text.out.constData());
    QVERIFY(text.out.contains("adversarial-8-00001"));

    const Run assess =
        coach({QStringLiteral("assess"), pb, situation, QStringLiteral("--node-budget"),
               QStringLiteral("10"), QStringLiteral("--json")});
    QCOMPARE(assess.code, 0);
    const QJsonArray exhausted = assess.json().value(QStringLiteral("budget_exhausted")).toArray();
    QCOMPARE(exhausted.size(), 3);
    QCOMPARE(exhausted.at(0).toString(), QStringLiteral("adversarial-8-00001"));
    const Run plain = coach({QStringLiteral("assess"), pb, situation, QStringLiteral("--json")});
    QVERIFY(plain.json().value(QStringLiteral("budget_exhausted")).isArray());
    QVERIFY(plain.json().value(QStringLiteral("budget_exhausted")).toArray().isEmpty());
}

void TestCli::simulate()
{
    const QString pb = source(QStringLiteral("planbases/ssl-offense.planbase.xml"));
    const QString situation =
        source(QStringLiteral("planbases/situations/left-wing-attack.situation.xml"));
    const QString opponent = source(QStringLiteral("planbases/opponents/weak-keeper.opponent.xml"));
    auto simulate = [&](const QString &policy) {
        return coach({QStringLiteral("simulate"), pb, situation, QStringLiteral("--opponent"),
                      opponent, QStringLiteral("--policy"), policy, QStringLiteral("--episodes"),
                      QStringLiteral("1000"), QStringLiteral("--seed"), QStringLiteral("4"),
                      QStringLiteral("--json")});
    };
    const Run oracle = simulate(QStringLiteral("oracle"));
    QCOMPARE(oracle.code, 0);
    const QJsonObject o = oracle.json();
    QCOMPARE(o.value(QStringLiteral("episodes")).toInt(), 1000);
    QCOMPARE(o.value(QStringLiteral("policy")).toString(), QStringLiteral("oracle"));
    QCOMPARE(o.value(QStringLiteral("windows")).toArray().size(), 5);
    const double best = o.value(QStringLiteral("oracle_rate")).toDouble();
    QVERIFY(best > 0 && best <= 1);
    QVERIFY(qAbs(o.value(QStringLiteral("success_rate")).toDouble() - best) < 0.05);
    const Run uniform = simulate(QStringLiteral("uniform"));
    QVERIFY(uniform.json().value(QStringLiteral("success_rate")).toDouble() < best);
    QCOMPARE(simulate(QStringLiteral("coach")).out,
             simulate(QStringLiteral("coach")).out); // seeded
    QCOMPARE(simulate(QStringLiteral("greedy")).code, 2);
    QCOMPARE(coach({QStringLiteral("simulate"), pb, situation}).code, 2); // --opponent is required
}

// The text table of `coach simulate`: every column as wide as its widest
// cell, so each column starts and ends at the same place on every line.
void TestCli::simulateTableIsAligned()
{
    const Run r = coach(
        {QStringLiteral("simulate"), source(QStringLiteral("planbases/ssl-offense.planbase.xml")),
         source(QStringLiteral("planbases/situations/left-wing-attack.situation.xml")),
         QStringLiteral("--opponent"),
         source(QStringLiteral("planbases/opponents/weak-keeper.opponent.xml")),
         QStringLiteral("--episodes"), QStringLiteral("200")});
    QCOMPARE(r.code, 0);
    const QStringList lines = QString::fromUtf8(r.out).split(u'\n');
    const qsizetype head = lines.indexOf(
        QRegularExpression(QStringLiteral("plan +true probability +chosen +successes")));
    QVERIFY2(head >= 0, r.out.constData());
    QStringList table;
    for (qsizetype i = head; i < lines.size() && !lines[i].isEmpty(); ++i)
        table << lines[i];
    QVERIFY2(table.size() >= 3, r.out.constData()); // the planbase has plans of different names
    QSet<qsizetype> nameWidths;
    for (const QString &line : table) {
        QCOMPARE(line.size(), table.first().size());
        // Each numeric column ends where its header ends.
        for (const char *header : {"probability", "chosen", "successes"}) {
            const qsizetype end =
                table.first().indexOf(QLatin1String(header)) + qsizetype(qstrlen(header));
            QVERIFY2(line.at(end - 1) != u' ', qPrintable(line));
            QVERIFY2(end == line.size() || line.at(end) == u' ', qPrintable(line));
        }
        nameWidths.insert(line.section(u' ', 0, 0).size());
    }
    QVERIFY(nameWidths.size() > 1); // names of different lengths, padded to one column
}

// A command's usage lines leave out none of the options its list shows.
void TestCli::usageLinesListEveryOption()
{
    const QRegularExpression option(QStringLiteral("^  (?:-h, )?(--[a-z-]+)"),
                                    QRegularExpression::MultilineOption);
    QList<const char *> commands{"validate", "applicable", "assess", "pick",
                                 "learn",    "bench",      "map",    "simulate"};
    if (SC_TEST_SSL)
        commands << "replay"
                 << "live";
    if (SC_TEST_SIM)
        commands << "play";
    for (const char *cmd : commands) {
        const QString help =
            QString::fromUtf8(coach({QLatin1String(cmd), QStringLiteral("--help")}).out);
        const QString usage = help.section(QStringLiteral("\n\n"), 0, 0);
        for (auto m = option.globalMatch(help); m.hasNext();) {
            const QString name = m.next().captured(1);
            if (name != QLatin1String("--help"))
                QVERIFY2(
                    usage.contains(name + u' ') || usage.contains(name + u']'),
                    qPrintable(
                        QStringLiteral("%1: %2 not in %3").arg(QLatin1String(cmd), name, usage)));
        }
    }
}

// docs/cli.md, "Exit status": 1 for a value wrong given what a file holds,
// as FILE:LINE:COLUMN: error: TEXT; 2 for one wrong on its face, with the
// usage line.
void TestCli::exitStatusRule_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("err");
    const QString pb = fig6();
    const QString mem = mDir.filePath(QStringLiteral("rule.memory.xml"));
    const QString png = mDir.filePath(QStringLiteral("rule.png"));
    const QString at = QRegularExpression::escape(pb) + QStringLiteral(":1:1: error: ");
    const auto l = [](std::initializer_list<const char *> words) {
        QStringList out;
        for (const char *w : words)
            out << QString::fromUtf8(w);
        return out;
    };
    QTest::newRow("learn: step out of range")
        << (QStringList{QStringLiteral("learn"), mem, QStringLiteral("--planbase"), pb} +
            l({"--plan", "A", "--outcome", "failed", "--step", "9"}))
        << 1 << QString(QStringLiteral("^") + at + QStringLiteral("step 9 is out of range"));
    QTest::newRow("learn: no such plan")
        << (QStringList{QStringLiteral("learn"), mem, QStringLiteral("--planbase"), pb} +
            l({"--plan", "Z", "--outcome", "success"}))
        << 1 << QString(QStringLiteral("^") + at + QStringLiteral("no plan named 'Z'"));
    QTest::newRow("render: no such plan")
        << (QStringList{QStringLiteral("render"), pb} + l({"--plan", "Z", "--output"}) << png) << 1
        << QString(QStringLiteral("^") + at + QStringLiteral("no plan named 'Z'"));
    QTest::newRow("render: step out of range")
        << (QStringList{QStringLiteral("render"), pb} +
                l({"--plan", "A", "--step", "9", "--output"})
            << png)
        << 1 << QString(QStringLiteral("^") + at + QStringLiteral("step 9 is out of range"));
    QTest::newRow("render: size below the minimum")
        << (QStringList{QStringLiteral("render"), pb} +
                l({"--plan", "A", "--size", "10x10", "--output"})
            << png)
        << 2 << QStringLiteral("--size takes WxH.*\nUsage: coach render ");
    QTest::newRow("bench: no iterations")
        << (QStringList{QStringLiteral("bench"), pb, fig6Situation()} + l({"--iterations", "0"}))
        << 2 << QStringLiteral("\nUsage: coach bench ");

    // Every command: one usage error (exit 2, the usage line) and one
    // input error (exit 1, FILE:LINE:COLUMN: error: TEXT).
    const QString broken = writeTemp(QStringLiteral("rule-broken.planbase.xml"),
                                     "<?xml version=\"1.0\"?>\n<planbase>\n  <plan name=\"A\">\n");
    const QString inBroken = QStringLiteral("^") + QRegularExpression::escape(broken) +
                             QStringLiteral(":\\d+:\\d+: error: ");
    const QString situation = fig6Situation();
    const QString opponent = source(QStringLiteral("planbases/opponents/weak-keeper.opponent.xml"));
    const auto usage = [](const char *cmd) {
        return QStringLiteral("\nUsage: coach %1 ").arg(QLatin1String(cmd));
    };
    QTest::newRow("validate: no planbase") << l({"validate"}) << 2 << usage("validate");
    QTest::newRow("validate: broken planbase") << (l({"validate"}) << broken) << 1 << inBroken;
    QTest::newRow("applicable: unknown option")
        << (l({"applicable"}) << pb << situation << QStringLiteral("--bogus")) << 2
        << usage("applicable");
    QTest::newRow("applicable: broken planbase")
        << (l({"applicable"}) << broken << situation) << 1 << inBroken;
    QTest::newRow("assess: negative factor")
        << (l({"assess"}) << pb << situation << QStringLiteral("--success-factor")
                          << QStringLiteral("-1"))
        << 2 << usage("assess");
    QTest::newRow("assess: broken planbase")
        << (l({"assess"}) << broken << situation) << 1 << inBroken;
    QTest::newRow("pick: bad seed")
        << (l({"pick"}) << pb << situation << QStringLiteral("--seed") << QStringLiteral("x")) << 2
        << usage("pick");
    QTest::newRow("pick: broken planbase") << (l({"pick"}) << broken << situation) << 1 << inBroken;
    QTest::newRow("learn: bad outcome")
        << (QStringList{QStringLiteral("learn"), mem, QStringLiteral("--planbase"), pb} +
            l({"--plan", "A", "--outcome", "won"}))
        << 2 << usage("learn");
    QTest::newRow("learn: broken planbase")
        << (QStringList{QStringLiteral("learn"), mem, QStringLiteral("--planbase"), broken} +
            l({"--plan", "A", "--outcome", "success"}))
        << 1 << inBroken;
    QTest::newRow("map: size below the minimum")
        << (l({"map"}) << pb << situation << QStringLiteral("--size") << QStringLiteral("10x10")
                       << QStringLiteral("--output") << png)
        << 2 << usage("map");
    QTest::newRow("map: broken planbase") << (l({"map"}) << broken << situation) << 1 << inBroken;
    QTest::newRow("simulate: no opponent")
        << (l({"simulate"}) << pb << situation) << 2 << usage("simulate");
    QTest::newRow("simulate: broken planbase")
        << (l({"simulate"}) << broken << situation << QStringLiteral("--opponent") << opponent) << 1
        << inBroken;
    QTest::newRow("bench: broken planbase")
        << (l({"bench"}) << broken << situation) << 1 << inBroken;
    QTest::newRow("render: no output")
        << (l({"render"}) << pb << QStringLiteral("--plan") << QStringLiteral("A")) << 2
        << usage("render");
    QTest::newRow("render: broken planbase")
        << (l({"render"}) << broken << QStringLiteral("--plan") << QStringLiteral("A")
                          << QStringLiteral("--output") << png)
        << 1 << inBroken;
    if (!SC_TEST_SSL)
        return;
    const QString notALog = writeTemp(QStringLiteral("rule-not-a.log"), "not an SSL log\n");
    const QString inLog =
        QStringLiteral("^") + QRegularExpression::escape(notALog) + QStringLiteral(":1:1: error: ");
    QTest::newRow("replay: team green")
        << (l({"replay"}) << notALog << QStringLiteral("--team") << QStringLiteral("green")
                          << QStringLiteral("--planbase") << pb)
        << 2 << usage("replay");
    QTest::newRow("replay: not a log")
        << (l({"replay"}) << notALog << QStringLiteral("--team") << QStringLiteral("blue")
                          << QStringLiteral("--planbase") << pb)
        << 1 << inLog;
    QTest::newRow("replay: broken planbase")
        << (l({"replay"}) << notALog << QStringLiteral("--team") << QStringLiteral("blue")
                          << QStringLiteral("--planbase") << broken)
        << 1 << inBroken;
    QTest::newRow("replay: --send one address")
        << (l({"replay"}) << notALog << QStringLiteral("--send") << QStringLiteral("127.0.0.1:1"))
        << 2 << usage("replay");
    QTest::newRow("replay: --send and --json")
        << (l({"replay"}) << notALog << QStringLiteral("--send")
                          << QStringLiteral("127.0.0.1:1,127.0.0.1:2") << QStringLiteral("--json"))
        << 2 << usage("replay");
    QTest::newRow("replay: --speed 0")
        << (l({"replay"}) << notALog << QStringLiteral("--send")
                          << QStringLiteral("127.0.0.1:1,127.0.0.1:2") << QStringLiteral("--speed")
                          << QStringLiteral("0"))
        << 2 << usage("replay");
    QTest::newRow("replay: --speed without --send")
        << (l({"replay"}) << notALog << QStringLiteral("--team") << QStringLiteral("blue")
                          << QStringLiteral("--planbase") << pb << QStringLiteral("--speed")
                          << QStringLiteral("2"))
        << 2 << usage("replay");
    QTest::newRow("replay: --send a file that is no log")
        << (l({"replay"}) << notALog << QStringLiteral("--send")
                          << QStringLiteral("127.0.0.1:1,127.0.0.1:2"))
        << 1 << inLog;
    QTest::newRow("live: team green")
        << (l({"live", "--team", "green", "--planbase"}) << pb) << 2 << usage("live");
    QTest::newRow("live: broken planbase")
        << (l({"live", "--team", "blue", "--planbase"}) << broken) << 1 << inBroken;
}

void TestCli::exitStatusRule()
{
    QFETCH(QStringList, args);
    QFETCH(int, code);
    QFETCH(QString, err);
    const Run r = coach(args);
    QCOMPARE(r.code, code);
    QVERIFY2(QRegularExpression(err).match(QString::fromUtf8(r.err)).hasMatch(), r.err.constData());
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
