// SPDX-License-Identifier: GPL-3.0-or-later
// Every validity rule of the formats, one small broken file each in
// tests/data/invalid/, with the exact diagnostics it must give: written in
// the file as `<!-- expect: LINE:COLUMN: TEXT -->` lines, or, for a file
// that cannot hold a comment, in FILE.expected as `LINE:COLUMN: TEXT` lines.
// Then the validator on the model, as the editor calls it.
#include "engine/io/memoryio.h"
#include "engine/io/planbasereader.h"
#include "engine/io/planbasevalidator.h"
#include "engine/io/situationio.h"
#include "engine/model/opponentprofile.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTest>

Q_DECLARE_METATYPE(sc::Planbase)
Q_DECLARE_METATYPE(sc::ElementPath)

using namespace sc;

namespace {

QString invalidDir()
{
    return QStringLiteral(SC_TEST_DATA_DIR "/invalid");
}

/// Reads @p data with the reader its file name calls for; returns the
/// diagnostics and whether a document came back.
std::pair<Diagnostics, bool> readAny(const QByteArray &data, const QString &fileName)
{
    if (fileName.endsWith(u".situation.xml")) {
        auto r = readSituation(data, fileName);
        return {r.diagnostics, r.value.has_value()};
    }
    if (fileName.endsWith(u".memory.xml")) {
        auto r = readMemory(data, fileName);
        return {r.diagnostics, r.value.has_value()};
    }
    if (fileName.endsWith(u".opponent.xml")) {
        auto r = readOpponent(data, fileName);
        return {r.diagnostics, r.value.has_value()};
    }
    auto r = readPlanbase(data, fileName);
    return {r.diagnostics, r.value.has_value()};
}

QStringList expectations(const QString &path, const QByteArray &data)
{
    QStringList out;
    QFile sidecar(path + QStringLiteral(".expected"));
    if (sidecar.open(QIODevice::ReadOnly)) {
        const QStringList lines = QString::fromUtf8(sidecar.readAll()).split(u'\n');
        for (const QString &line : lines)
            if (!line.trimmed().isEmpty())
                out << line.trimmed();
        return out;
    }
    static const QRegularExpression expect(QStringLiteral("<!-- expect: (.*?) -->"));
    for (auto it = expect.globalMatch(QString::fromUtf8(data)); it.hasNext();)
        out << it.next().captured(1);
    return out;
}

// A valid plan to break in the validator tests: the example of docs/formats.md.
Plan wingPass()
{
    Plan plan;
    plan.name = QStringLiteral("wing-pass");
    Variant v;
    v.conditions = {BallCarrierCondition{QStringLiteral("A"), *RegionSet::parse(u"23 24 33")},
                    PlayerCondition{QStringLiteral("B"), *RegionSet::parse(u"36 37 46 47")},
                    PassLineFreeCondition{QStringLiteral("A"), QStringLiteral("B")}};
    plan.variants = {v};
    Step first;
    first.actions = {DribbleAction{QStringLiteral("A"), 34}, MoveAction{QStringLiteral("B"), 47}};
    Step second;
    second.conditions = {BallCarrierCondition{QStringLiteral("A"), RegionSet::single(34)}};
    second.actions = {PassAction{QStringLiteral("A"), QStringLiteral("B")}};
    plan.steps = {first, second};
    return plan;
}

QString describe(const std::vector<ValidationIssue> &issues)
{
    QStringList lines;
    for (const ValidationIssue &issue : issues)
        lines << issue.message;
    return lines.join(u'\n');
}

Planbase planbaseOf(std::vector<Plan> plans)
{
    Planbase pb;
    pb.plans = std::move(plans);
    return pb;
}

} // namespace

class TestValidation : public QObject
{
    Q_OBJECT
private slots:
    void invalidFiles_data();
    void invalidFiles();
    void everyRuleHasAFile();

    void validModelHasNoIssues();
    void issuesNameTheirElement_data();
    void issuesNameTheirElement();
    void roleBoundInEveryVariantIsUsable();
    void roleBoundByAnEarlierStepIsUsable();
    void reassigningARoleOnlyRechecksIt();
    void validatePlanChecksOnePlan();
    void reportedRulesStillRead_data();
    void reportedRulesStillRead();
};

void TestValidation::reportedRulesStillRead_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("readable"); // with the rules reported, not enforced
    QTest::newRow("a plan without a ball carrier yet") << "no-ballcarrier.planbase.xml" << true;
    QTest::newRow("a pass to the passer") << "pass-to-self.planbase.xml" << true;
    QTest::newRow("two plans of one name") << "duplicate-plan-name.planbase.xml" << true;
    QTest::newRow("not XML") << "not-well-formed.planbase.xml" << false;
    QTest::newRow("a region 81") << "region-out-of-range.planbase.xml" << false;
}

void TestValidation::reportedRulesStillRead()
{
    // What the editor opens (PlanbaseRules::Report): a file whose plans
    // break a rule of validatePlanbase() reads, each rule a warning with the
    // error's text; a file the format itself rejects stays unreadable.
    QFETCH(QString, file);
    QFETCH(bool, readable);
    QFile f(invalidDir() + u'/' + file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray data = f.readAll();
    const PlanbaseReadResult strict = readPlanbase(data, file);
    QVERIFY(!strict.value);
    const PlanbaseReadResult lenient = readPlanbase(data, file, PlanbaseRules::Report);
    QCOMPARE(lenient.value.has_value(), readable);
    if (!readable) {
        QCOMPARE(lenient.diagnostics, strict.diagnostics);
        return;
    }
    QCOMPARE(lenient.diagnostics.size(), strict.diagnostics.size());
    for (std::size_t i = 0; i < strict.diagnostics.size(); ++i) {
        Diagnostic asWarning = strict.diagnostics[i];
        asWarning.severity = Diagnostic::Severity::Warning;
        QCOMPARE(lenient.diagnostics[i], asWarning);
    }
}

void TestValidation::invalidFiles_data()
{
    QTest::addColumn<QString>("path");
    const QDir dir(invalidDir());
    const QStringList files = dir.entryList({QStringLiteral("*.xml")}, QDir::Files, QDir::Name);
    QVERIFY2(files.size() >= 25, "tests/data/invalid/ should hold a file per rule");
    for (const QString &f : files)
        QTest::newRow(qPrintable(f)) << dir.filePath(f);
}

void TestValidation::invalidFiles()
{
    QFETCH(QString, path);
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray data = file.readAll();
    const QString name = QFileInfo(path).fileName();

    QStringList expected;
    for (const QString &e : expectations(path, data)) {
        const qsizetype colon = e.indexOf(u':', e.indexOf(u':') + 1);
        QVERIFY2(colon > 0, qPrintable(e));
        expected
            << QStringLiteral("%1:%2: error:%3").arg(name, e.first(colon), e.sliced(colon + 1));
    }
    QVERIFY2(!expected.isEmpty(), "no <!-- expect: ... --> line and no .expected file");

    const auto [diagnostics, loaded] = readAny(data, name);
    QStringList actual;
    for (const Diagnostic &d : diagnostics)
        actual << d.toString();
    QCOMPARE(actual, expected);
    QVERIFY2(!loaded, "an invalid document must not be returned");
}

void TestValidation::everyRuleHasAFile()
{
    // The rule list of the brief, by file: a rename must not lose one.
    const char *const rules[] = {
        // reading
        "not-well-formed", "wrong-root", "unknown-element", "unknown-attribute",
        "missing-attribute", "bad-number", "region-out-of-range", "bad-region-run",
        "format-version", "stray-text", "doctype", "empty", "invalid-utf8", "unsupported-encoding",
        "bad-count", "bad-field", "bad-target", "extra-content", "undeclared-entity",
        "repeated-element", "several-problems",
        // semantics
        "no-ballcarrier", "two-ballcarriers", "no-variant", "no-step", "first-step-conditions",
        "later-step-without-conditions", "step-without-actions", "duplicate-plan-name",
        "empty-plan-name", "unbound-role-in-variant", "unbound-role-in-step-condition",
        "unbound-role-in-action", "role-bound-in-one-variant", "pass-to-self",
        "passlinefree-to-self", "target-out-of-range", "min-greater-than-max", "negative-distance",
        "empty-role",
        // game states (set plays)
        "unknown-game-state", "empty-game-state", "two-game-states", "game-state-in-step",
        // tags and notes
        "empty-tags", "duplicate-tag", "long-tag", "empty-note", "repeated-note", "long-note"};
    for (const char *rule : rules) {
        const QString path =
            QStringLiteral("%1/%2.planbase.xml").arg(invalidDir(), QLatin1StringView(rule));
        QVERIFY2(QFile::exists(path), qPrintable(path));
    }
    for (const char *other :
         {"duplicate-robot-id.situation.xml", "robot-position.situation.xml",
          "unknown-ballcarrier.situation.xml", "format-version.memory.xml",
          "missing-format.memory.xml", "bad-record.memory.xml", "bad-rule.opponent.xml",
          "unknown-game-state.situation.xml", "two-game-states.situation.xml"})
        QVERIFY2(QFile::exists(invalidDir() + u'/' + QLatin1StringView(other)), other);
}

void TestValidation::validModelHasNoIssues()
{
    const auto issues = validatePlanbase(planbaseOf({wingPass()}));
    QVERIFY2(issues.empty(), qPrintable(describe(issues)));
}

void TestValidation::issuesNameTheirElement_data()
{
    QTest::addColumn<Planbase>("planbase");
    QTest::addColumn<ElementPath>("path");
    QTest::addColumn<QString>("message");

    Plan p = wingPass();
    std::get<PassAction>(p.steps[1].actions[0]).to = QStringLiteral("C");
    QTest::newRow("pass to unbound role")
        << planbaseOf({p}) << ElementPath::ofAction(0, 1, 0)
        << QStringLiteral("plan 'wing-pass', step 2: pass to role 'C', which no variant or "
                          "earlier step binds");

    p = wingPass();
    std::get<DribbleAction>(p.steps[0].actions[0]).to = 0;
    QTest::newRow("dribble outside the field")
        << planbaseOf({p}) << ElementPath::ofAction(0, 0, 0)
        << QStringLiteral("plan 'wing-pass', step 1: dribble to region 0, which is outside 1-80");

    p = wingPass();
    std::get<PlayerCondition>(p.variants[0].conditions[1]).regions = RegionSet();
    QTest::newRow("player without regions")
        << planbaseOf({p}) << ElementPath::ofVariantCondition(0, 0, 1)
        << QStringLiteral("plan 'wing-pass', variant 1: player 'B' has no regions");

    p = wingPass();
    OpponentsCondition count;
    count.regions = RegionSet::single(40);
    count.min = -2;
    p.steps[1].conditions.push_back(count);
    QTest::newRow("negative min") << planbaseOf({p}) << ElementPath::ofStepCondition(0, 1, 1)
                                  << QStringLiteral(
                                         "plan 'wing-pass', step 2: opponents min -2 is negative");

    p = wingPass();
    p.name.clear();
    QTest::newRow("unnamed plan") << planbaseOf({wingPass(), p}) << ElementPath::ofPlan(1)
                                  << QStringLiteral("plan 2 has no name");

    p = wingPass();
    p.variants[0].conditions[0] = PlayerCondition{QStringLiteral("A"), RegionSet::single(23)};
    QTest::newRow("variant without ballcarrier")
        << planbaseOf({p}) << ElementPath::ofVariant(0, 0)
        << QStringLiteral("plan 'wing-pass', variant 1 has no ballcarrier condition (a variant "
                          "needs exactly one)");

    // A model the editor could make; a document cannot say it (the reader).
    p = wingPass();
    p.variants[0].conditions.push_back(GameStateCondition{});
    QTest::newRow("gamestate without states")
        << planbaseOf({p})
        << ElementPath::ofVariantCondition(0, 0, int(p.variants[0].conditions.size()) - 1)
        << QStringLiteral("plan 'wing-pass', variant 1: gamestate names no game state");

    // The Inspector splits tags at white space; a model may still hold one.
    p = wingPass();
    p.tags = {QStringLiteral("two words")};
    QTest::newRow("tag with a space")
        << planbaseOf({p}) << ElementPath::ofPlan(0)
        << QStringLiteral("plan 'wing-pass': tag 'two words' is empty or holds white space "
                          "(tags are single words, separated by spaces)");
}

void TestValidation::issuesNameTheirElement()
{
    QFETCH(Planbase, planbase);
    QFETCH(ElementPath, path);
    QFETCH(QString, message);
    const std::vector<ValidationIssue> issues = validatePlanbase(planbase);
    QVERIFY2(issues.size() == 1, qPrintable(describe(issues)));
    QCOMPARE(issues[0].message, message);
    QVERIFY(issues[0].path == path);
}

void TestValidation::roleBoundInEveryVariantIsUsable()
{
    Plan p = wingPass();
    Variant second;
    second.conditions = {BallCarrierCondition{QStringLiteral("A"), RegionSet::single(13)},
                         PlayerCondition{QStringLiteral("B"), RegionSet::single(15)}};
    p.variants.push_back(second);
    auto valid = validatePlanbase(planbaseOf({p}));
    QVERIFY2(valid.empty(), qPrintable(describe(valid)));

    // Without B in the second variant, step 1's move and step 2's pass lose it.
    p.variants[1].conditions.pop_back();
    const auto issues = validatePlanbase(planbaseOf({p}));
    QCOMPARE(issues.size(), size_t(2));
    QCOMPARE(issues[0].message,
             QStringLiteral("plan 'wing-pass', step 1: move role 'B', which "
                            "variant 2 does not bind (nor does an earlier step)"));
    QVERIFY(issues[0].path == ElementPath::ofAction(0, 0, 1));
}

void TestValidation::roleBoundByAnEarlierStepIsUsable()
{
    Plan p = wingPass();
    // Step 2 binds C; step 3 may pass to C, step 2 itself may use it too.
    p.steps[1].conditions.push_back(PlayerCondition{QStringLiteral("C"), RegionSet::single(48)});
    p.steps[1].conditions.push_back(FreeCondition{QStringLiteral("C")});
    Step third;
    third.conditions = {BallCarrierCondition{QStringLiteral("B"), RegionSet::single(47)}};
    third.actions = {PassAction{QStringLiteral("B"), QStringLiteral("C")}};
    p.steps.push_back(third);
    const auto valid = validatePlanbase(planbaseOf({p}));
    QVERIFY2(valid.empty(), qPrintable(describe(valid)));

    // A role first bound by step 3 is not usable in step 2.
    p.steps[1].actions.push_back(GoalshotAction{QStringLiteral("D")});
    p.steps[2].conditions.push_back(PlayerCondition{QStringLiteral("D"), RegionSet::single(49)});
    const auto issues = validatePlanbase(planbaseOf({p}));
    QCOMPARE(issues.size(), size_t(1));
    QVERIFY(issues[0].path == ElementPath::ofAction(0, 1, 1));
}

void TestValidation::reassigningARoleOnlyRechecksIt()
{
    Plan p = wingPass();
    p.variants[0].conditions.push_back(PlayerCondition{QStringLiteral("A"), RegionSet::single(23)});
    p.steps[1].conditions.push_back(PlayerCondition{QStringLiteral("B"), RegionSet::single(47)});
    const auto issues = validatePlanbase(planbaseOf({p}));
    QVERIFY2(issues.empty(), qPrintable(describe(issues)));
}

void TestValidation::validatePlanChecksOnePlan()
{
    Plan broken = wingPass();
    broken.steps.clear();
    const Planbase pb = planbaseOf({wingPass(), broken});
    QCOMPARE(validatePlan(pb, 0).size(), size_t(0));
    QCOMPARE(validatePlan(pb, 1).size(), size_t(1));
    QCOMPARE(validatePlan(pb, 7).size(), size_t(0));
    // Both are named wing-pass: only the planbase-wide check sees that.
    QCOMPARE(validatePlanNames(pb).size(), size_t(1));
    QCOMPARE(validatePlanbase(pb).size(), size_t(2));
}

QTEST_GUILESS_MAIN(TestValidation)
#include "tst_validation.moc"
