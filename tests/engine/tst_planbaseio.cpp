// SPDX-License-Identifier: GPL-3.0-or-later
// Reading and writing the engine's documents: round trips (model -> write
// -> read gives an equal model, and writing again the same bytes), the
// canonical text, every bundled planbase, situation and opponent, and the
// coach memory's missing-file rule; the mirrored plan's name.
#include "engine/io/memoryio.h"
#include "engine/io/planbasereader.h"
#include "engine/io/planbasevalidator.h"
#include "engine/io/planbasewriter.h"
#include "engine/io/savefile.h"
#include "engine/io/situationio.h"
#include "engine/model/opponentprofile.h"
#include "engine/model/planmirror.h"
#include "engine/model/planname.h"
#include "engine/selection/expert.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

Q_DECLARE_METATYPE(sc::Planbase)

using namespace sc;

namespace {

QString diagnosticsText(const Diagnostics &diagnostics)
{
    QStringList lines;
    for (const Diagnostic &d : diagnostics)
        lines << d.toString();
    return lines.join(u'\n');
}

RegionSet regions(QStringView text)
{
    return *RegionSet::parse(text);
}

Plan wingPass()
{
    Plan plan;
    plan.name = QStringLiteral("wing-pass");
    plan.description = QStringLiteral("optional");
    Variant v;
    OpponentsCondition opponents;
    opponents.regions = regions(u"38 39 48 49");
    opponents.max = 1;
    v.conditions = {BallCarrierCondition{QStringLiteral("A"), regions(u"23 24 33")},
                    PlayerCondition{QStringLiteral("B"), regions(u"36 37 46 47")},
                    PassLineFreeCondition{QStringLiteral("A"), QStringLiteral("B")}, opponents};
    plan.variants = {v};
    Step first;
    first.actions = {DribbleAction{QStringLiteral("A"), 34}, MoveAction{QStringLiteral("B"), 47}};
    Step second;
    second.conditions = {BallCarrierCondition{QStringLiteral("A"), RegionSet::single(34)},
                         PlayerCondition{QStringLiteral("B"), RegionSet::single(47)}};
    second.actions = {PassAction{QStringLiteral("A"), QStringLiteral("B")}};
    Step third;
    third.conditions = {BallCarrierCondition{QStringLiteral("B"), regions(u"47 48")}};
    third.actions = {GoalshotAction{QStringLiteral("B")}};
    plan.steps = {first, second, third};
    return plan;
}

/// The example planbase of docs/formats.md ("Complete example"), as a model.
Planbase contractExample()
{
    Planbase pb;
    pb.name = QStringLiteral("Offense");
    pb.description = QStringLiteral("optional text");
    pb.plans = {wingPass()}; // its <field> is the default: nullopt
    return pb;
}

/// Every condition and action, with values other than the defaults.
Planbase everyElement()
{
    Planbase pb;
    pb.name = QStringLiteral("Everything");
    Field field;
    field.length = 12000;
    field.width = 9000;
    field.goalWidth = 1200;
    field.goalDepth = 180.5;
    field.defenseDepth = 1800;
    field.defenseWidth = 3600;
    field.centerRadius = 0.25;
    pb.field = field;
    Plan plan = wingPass();
    plan.name = QStringLiteral("all");
    plan.description.clear();
    plan.tags = {QStringLiteral("corner"), QStringLiteral("left"), QStringLiteral("2026")};
    plan.steps[1].note = QStringLiteral("B waits for the ball");
    TeammatesCondition teammates;
    teammates.regions = regions(u"1-10 71-80");
    teammates.max = 0;
    OpponentsCondition opponents;
    opponents.regions = RegionSet::all();
    opponents.min = 3;
    plan.variants[0].conditions.push_back(
        PassLineFreeCondition{QStringLiteral("B"), QStringLiteral("A"), 150.75});
    plan.variants[0].conditions.push_back(FreeCondition{QStringLiteral("A"), 0});
    plan.variants[0].conditions.push_back(FreeCondition{QStringLiteral("B")});
    plan.variants[0].conditions.push_back(teammates);
    plan.variants[0].conditions.push_back(opponents);
    Variant second;
    second.conditions = {
        PlayerCondition{QStringLiteral("B"), RegionSet::single(80)},
        BallCarrierCondition{QStringLiteral("A"), RegionSet::single(1)},
        GameStateCondition{*GameStates::parse(u"kickoff-ours direct-free-theirs")}};
    plan.variants.push_back(second);
    plan.steps[2].conditions.push_back(PlayerCondition{QStringLiteral("C"), regions(u"9,10,19")});
    plan.steps[2].actions.insert(plan.steps[2].actions.begin(),
                                 PassAction{QStringLiteral("B"), QStringLiteral("C")});
    plan.steps[2].actions.push_back(MoveAction{QStringLiteral("A"), 80});
    pb.plans = {plan, wingPass()};
    return pb;
}

/// Text that XML must escape or could lose: quotes, markup characters,
/// line ends (a carriage return reads back as a line feed unless escaped),
/// tabs, surrounding white space, characters beyond the BMP.
Planbase awkwardText()
{
    Planbase pb;
    pb.name = QStringLiteral("Flügel \"&\" <Ecken> 'quoted'");
    pb.description = QStringLiteral("  line one\r\nline two\rline three\n\ttabbed ]]> & <end>  ");
    Plan plan = wingPass();
    plan.name = QString::fromUtf8("pass \xe2\x9a\xbd \xf0\x9d\x84\x9e & <more>");
    plan.description = QStringLiteral("\n  indented\n");
    plan.tags = {QString::fromUtf8("\xc3\xa9quipe"), QStringLiteral("<&\"'>")};
    plan.steps[0].note = QStringLiteral("  two\r\nlines & <markup> ]]>  ");
    pb.plans = {plan};
    return pb;
}

void checkRoundTrip(const Planbase &model)
{
    const QByteArray written = writePlanbase(model);
    const PlanbaseReadResult read = readPlanbase(written, QStringLiteral("written"));
    QVERIFY2(read.value,
             qPrintable(diagnosticsText(read.diagnostics) + u'\n' + QString::fromUtf8(written)));
    QVERIFY2(*read.value == model, written.constData());
    QCOMPARE(writePlanbase(*read.value), written);
}

QStringList filesIn(const QString &dir, const QString &pattern)
{
    QStringList out;
    const QDir d(QStringLiteral(SC_SOURCE_DIR "/") + dir);
    for (const QString &name : d.entryList({pattern}, QDir::Files, QDir::Name))
        out << d.filePath(name);
    return out;
}

void addFileRows(const QString &dir, const QString &pattern)
{
    QTest::addColumn<QString>("path");
    const QStringList files = filesIn(dir, pattern);
    for (const QString &path : files)
        QTest::newRow(qPrintable(QFileInfo(path).fileName())) << path;
    if (files.isEmpty())
        QTest::newRow("none bundled") << QString();
}

QByteArray readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class TestPlanbaseIo : public QObject
{
    Q_OBJECT
private slots:
    void roundTrip_data();
    void roundTrip();
    void canonicalText();
    void defaultFieldIsLeftOut();
    void readsTheContractExample();
    void bundledPlanbases_data();
    void bundledPlanbases();
    void bundledSituations_data();
    void bundledSituations();
    void bundledOpponents_data();
    void bundledOpponents();
    void situationRoundTrip();
    void situationGameState();
    void gameStateListIsWrittenInOrder();
    void situationRobotsByRegionUseItsField();
    void memoryRoundTrip();
    void missingMemoryIsEmpty();
    void corruptMemoryIsAnError_data();
    void corruptMemoryIsAnError();
    void countsSaturateAtTheBound();
    void opponentRoundTrip();
    void opponentDefence();
    void opponentWithoutDefenceWritesNone();
    void opponentSuccessFor();
    void bigPlanbase();
    void saveReplacesAtomically();
    void mirroredPlanName_data();
    void mirroredPlanName();
    void mirroredPlan();
};

void TestPlanbaseIo::roundTrip_data()
{
    QTest::addColumn<Planbase>("model");
    QTest::newRow("contract example") << contractExample();
    QTest::newRow("every element, no defaults") << everyElement();
    QTest::newRow("awkward text") << awkwardText();
    QTest::newRow("empty planbase") << Planbase{};
    Planbase narrow = contractExample();
    narrow.field = Field{};
    narrow.field->width = 5000;
    QTest::newRow("field of another width") << narrow;
}

void TestPlanbaseIo::roundTrip()
{
    QFETCH(Planbase, model);
    checkRoundTrip(model);
}

void TestPlanbaseIo::canonicalText()
{
    Planbase pb;
    pb.name = QStringLiteral("Tiny");
    pb.description = QStringLiteral("Two plans & more");
    Field field;
    field.goalWidth = 1200;
    pb.field = field;
    Plan p;
    p.name = QStringLiteral("p");
    p.tags = {QStringLiteral("wing"), QStringLiteral("set-piece")};
    TeammatesCondition teammates;
    teammates.regions = regions(u"13 11 12");
    teammates.min = 2;
    teammates.max = 4;
    OpponentsCondition opponents;
    opponents.regions = RegionSet::single(38);
    Variant v;
    v.conditions = {BallCarrierCondition{QStringLiteral("A"), regions(u"70, 69 68 58 59 60")},
                    PlayerCondition{QStringLiteral("B"), regions(u"2 1")},
                    PassLineFreeCondition{QStringLiteral("A"), QStringLiteral("B"), 250.5},
                    FreeCondition{QStringLiteral("B"), 500.0},
                    opponents,
                    teammates};
    p.variants = {v};
    Step first;
    first.actions = {DribbleAction{QStringLiteral("A"), 59}};
    Step second;
    second.conditions = {BallCarrierCondition{QStringLiteral("A"), RegionSet::single(59)}};
    second.actions = {PassAction{QStringLiteral("A"), QStringLiteral("B")}};
    second.note = QStringLiteral("B calls for it");
    p.steps = {first, second};
    pb.plans = {p};

    const QByteArray expected = R"(<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tiny" format="1">
  <description>Two plans &amp; more</description>
  <field length="9000" width="6000" goal-width="1200"/>
  <plan name="p" tags="wing set-piece">
    <variant>
      <ballcarrier role="A" regions="58-60 68-70"/>
      <player role="B" regions="1 2"/>
      <passlinefree from="A" to="B" clearance="250.5"/>
      <free role="B"/>
      <opponents regions="38"/>
      <teammates regions="11-13" min="2" max="4"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="59"/>
      </actions>
    </step>
    <step>
      <note>B calls for it</note>
      <conditions>
        <ballcarrier role="A" regions="59"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
  </plan>
</planbase>
)";
    QCOMPARE(writePlanbase(pb), expected);
}

void TestPlanbaseIo::defaultFieldIsLeftOut()
{
    Planbase pb = contractExample();
    pb.field = Field{};
    const QByteArray written = writePlanbase(pb);
    QVERIFY(!written.contains("<field"));
    pb.field->centerRadius = 600;
    QVERIFY(
        writePlanbase(pb).contains(R"(<field length="9000" width="6000" center-radius="600"/>)"));

    Situation s;
    s.field = Field{};
    QVERIFY(!writeSituation(s).contains("<field"));
    const SituationReadResult read = readSituation(
        "<situation><field length=\"9000\" width=\"6000\"/></situation>", QStringLiteral("s"));
    QVERIFY(read.value && !read.value->field);
}

void TestPlanbaseIo::readsTheContractExample()
{
    const QByteArray text = R"(<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Offense" format="1">
  <description>optional text</description>
  <field length="9000" width="6000"/>              <!-- optional -->
  <plan name="wing-pass">                           <!-- name unique in the planbase -->
    <description>optional</description>
    <variant>                                       <!-- one or more -->
      <ballcarrier role="A" regions="23 24 33"/>
      <player role="B" regions="36 37 46 47"/>
      <passlinefree from="A" to="B"/>
      <opponents regions="38 39 48 49" max="1"/>
    </variant>
    <step>                                          <!-- step 1: actions only -->
      <actions>
        <dribble role="A" to="34"/>
        <move role="B" to="47"/>
      </actions>
    </step>
    <step>                                          <!-- steps 2..n -->
      <conditions>
        <ballcarrier role="A" regions="34"/>
        <player role="B" regions="47"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions><ballcarrier role="B" regions="47 48"/></conditions>
      <actions><goalshot role="B"/></actions>
    </step>
  </plan>
</planbase>
)";
    const PlanbaseReadResult read = readPlanbase(text, QStringLiteral("contract.planbase.xml"));
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    QVERIFY(read.diagnostics.empty());
    QVERIFY(*read.value == contractExample());
}

void TestPlanbaseIo::bundledPlanbases_data()
{
    addFileRows(QStringLiteral("planbases"), QStringLiteral("*.planbase.xml"));
}

void TestPlanbaseIo::bundledPlanbases()
{
    QFETCH(QString, path);
    if (path.isEmpty())
        QSKIP("no planbase is bundled yet");
    const PlanbaseReadResult read = readPlanbaseFile(path);
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    QVERIFY2(!read.value->plans.empty(), "a bundled planbase should have plans");
    checkRoundTrip(*read.value);
}

void TestPlanbaseIo::bundledSituations_data()
{
    addFileRows(QStringLiteral("planbases/situations"), QStringLiteral("*.situation.xml"));
    for (const QString &path : filesIn(QStringLiteral("planbases/situations/setplays"),
                                       QStringLiteral("*.situation.xml")))
        QTest::newRow(qPrintable(QStringLiteral("setplays/") + QFileInfo(path).fileName())) << path;
}

void TestPlanbaseIo::bundledSituations()
{
    QFETCH(QString, path);
    if (path.isEmpty())
        QSKIP("no situation is bundled yet");
    const SituationReadResult read = readSituationFile(path);
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    const QByteArray written = writeSituation(*read.value);
    const SituationReadResult again = readSituation(written, QStringLiteral("written"));
    QVERIFY2(again.value, qPrintable(diagnosticsText(again.diagnostics)));
    QVERIFY(*again.value == *read.value);
    QCOMPARE(writeSituation(*again.value), written);
}

void TestPlanbaseIo::bundledOpponents_data()
{
    addFileRows(QStringLiteral("planbases/opponents"), QStringLiteral("*.opponent.xml"));
}

void TestPlanbaseIo::bundledOpponents()
{
    QFETCH(QString, path);
    if (path.isEmpty())
        QSKIP("no opponent is bundled yet");
    const OpponentReadResult read = readOpponentFile(path);
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    const QByteArray written = writeOpponent(*read.value);
    const OpponentReadResult again = readOpponent(written, QStringLiteral("written"));
    QVERIFY2(again.value, qPrintable(diagnosticsText(again.diagnostics)));
    QVERIFY(*again.value == *read.value);
    QCOMPARE(writeOpponent(*again.value), written);
    // Each bundled opponent plays a defence in the simulator, with a keeper.
    QVERIFY(read.value->defence);
    QVERIFY(!read.value->defence->rules.empty());
    QCOMPARE(read.value->defence->rules.front().behaviour.role, OpponentProfile::Role::Keeper);
}

void TestPlanbaseIo::situationRoundTrip()
{
    Situation s;
    Field field;
    field.length = 12000;
    field.width = 9000;
    s.field = field;
    s.ball = Vec2(-1200.25, 650);
    s.own = {Robot{0, Vec2(-4300.5, 0), 0}, Robot{3, field.regionCenter(34), 34},
             Robot{7, Vec2(1e-3, -2999), 0}};
    s.opponents = {Robot{0, Vec2(4300, 0), 0}, Robot{1, field.regionCenter(80), 80}};
    s.ballCarrierId = 3;

    const QByteArray written = writeSituation(s);
    QVERIFY(written.contains(R"(<robot id="3" region="34"/>)"));
    QVERIFY(written.contains(R"(<robot id="0" x="-4300.5" y="0"/>)"));
    QVERIFY(written.contains(R"(<ballcarrier id="3"/>)"));
    const SituationReadResult read = readSituation(written, QStringLiteral("written"));
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    QVERIFY2(*read.value == s, written.constData());
    QCOMPARE(writeSituation(*read.value), written);

    const SituationReadResult empty =
        readSituation(writeSituation(Situation{}), QStringLiteral("e"));
    QVERIFY(empty.value && *empty.value == Situation{});
}

void TestPlanbaseIo::situationGameState()
{
    // Running play is the default and is left out, so that every situation
    // written before set plays existed reads and writes the same.
    Situation s;
    s.ball = Vec2(0, 0);
    QVERIFY(!writeSituation(s).contains("gamestate"));
    s.gameState = GameState::DirectFreeOurs;
    const QByteArray written = writeSituation(s);
    QVERIFY2(written.contains(R"(<situation gamestate="direct-free-ours">)"), written.constData());
    const SituationReadResult read = readSituation(written, QStringLiteral("written"));
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    QCOMPARE(read.value->gameState, GameState::DirectFreeOurs);
    QVERIFY(*read.value == s);
    for (int i = 0; i < kGameStateCount; ++i) {
        s.gameState = GameState(i);
        const SituationReadResult again = readSituation(writeSituation(s), QStringLiteral("w"));
        QVERIFY(again.value && again.value->gameState == GameState(i));
        QCOMPARE(parseGameState(gameStateName(GameState(i))), std::optional(GameState(i)));
    }
}

void TestPlanbaseIo::gameStateListIsWrittenInOrder()
{
    // A set of states: any order and separator in, enum order out.
    const QByteArray in = R"(<planbase format="1"><plan name="p"><variant>
        <gamestate is="penalty-ours,direct-free-ours  kickoff-ours"/>
        <ballcarrier role="A" regions="45"/></variant>
        <step><actions><goalshot role="A"/></actions></step></plan></planbase>)";
    const PlanbaseReadResult read = readPlanbase(in, QStringLiteral("in"));
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    const auto &g = std::get<GameStateCondition>(read.value->plans[0].variants[0].conditions[0]);
    QVERIFY(g.states.contains(GameState::KickoffOurs) &&
            g.states.contains(GameState::PenaltyOurs) &&
            g.states.contains(GameState::DirectFreeOurs) && !g.states.contains(GameState::Running));
    QVERIFY(writePlanbase(*read.value)
                .contains(R"(<gamestate is="kickoff-ours direct-free-ours penalty-ours"/>)"));
}

void TestPlanbaseIo::situationRobotsByRegionUseItsField()
{
    // The field comes after the robots; a robot given by region still
    // stands at the centre of its region on that field.
    const QByteArray text = R"(<situation>
  <own><robot id="1" region="1"/></own>
  <field length="10000" width="8000"/>
</situation>
)";
    const SituationReadResult read = readSituation(text, QStringLiteral("s"));
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    QCOMPARE(read.value->own.size(), size_t(1));
    QCOMPARE(read.value->own[0].position.x(), -4500.0);
    QCOMPARE(read.value->own[0].position.y(), 3500.0);
    QCOMPARE(read.value->own[0].givenRegion, 1);
}

void TestPlanbaseIo::memoryRoundTrip()
{
    CoachMemory memory;
    memory.recordRef(QStringLiteral("standard"), QStringLiteral("wing-pass")) = {0, 1};
    memory.recordRef(QStringLiteral("pass"), QStringLiteral("pass")) = {1, 1};
    memory.recordRef(QStringLiteral("dribble"), QStringLiteral("dribble")) = {123456789012, 0};
    memory.recordRef(QStringLiteral("standard"), QStringLiteral("a \"quoted\" <plan>")) = {5, 7};
    const QByteArray written = writeMemory(memory);
    QVERIFY(written.startsWith(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<coachmemory format=\"1\">\n"));
    // Sorted: dribble, pass, standard.
    QVERIFY(written.indexOf("\"dribble\"") < written.indexOf("\"pass\""));
    QVERIFY(written.indexOf("\"pass\"") < written.indexOf("\"standard\""));
    const MemoryReadResult read = readMemory(written, QStringLiteral("m"));
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    QVERIFY(*read.value == memory);
    QCOMPARE(writeMemory(*read.value), written);

    const MemoryReadResult empty = readMemory(writeMemory(CoachMemory{}), QStringLiteral("m"));
    QVERIFY(empty.value && empty.value->isEmpty());
}

void TestPlanbaseIo::missingMemoryIsEmpty()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const MemoryReadResult read = readMemoryFile(dir.filePath(QStringLiteral("never.memory.xml")));
    QVERIFY(read.value);
    QVERIFY(read.value->isEmpty());
    QVERIFY(read.diagnostics.empty());
}

void TestPlanbaseIo::corruptMemoryIsAnError_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("message");
    QTest::newRow("empty") << QByteArray() << QStringLiteral("the file is empty");
    QTest::newRow("truncated") << QByteArray("<coachmemory format=\"1\">\n  <expert name=\"pass\">")
                               << QStringLiteral("not well-formed XML: premature end of document");
    QTest::newRow("wrong format")
        << QByteArray("<coachmemory format=\"7\"/>")
        << QStringLiteral("unsupported format '7' (this version reads formats 1 and 2)");
    QTest::newRow("fractional count")
        << QByteArray("<coachmemory format=\"1\"><expert name=\"pass\"><record key=\"pass\" "
                      "success=\"0.5\" failure=\"1\"/></expert></coachmemory>")
        << QStringLiteral("attribute 'success' on <record>: expected a whole number from 0 to "
                          "1000000000000000, got '0.5'");
    // Counts are bounded (Record::kMaxCount = 10^15): one past the bound, and
    // a count near 2^63 that one more learn would overflow, are refused.
    QTest::newRow("count past the bound")
        << QByteArray("<coachmemory format=\"1\"><expert name=\"pass\"><record key=\"pass\" "
                      "success=\"1\" failure=\"1000000000000001\"/></expert></coachmemory>")
        << QStringLiteral("attribute 'failure' on <record>: expected a whole number from 0 to "
                          "1000000000000000, got '1000000000000001'");
    QTest::newRow("count near 2^63")
        << QByteArray("<coachmemory format=\"1\"><expert name=\"pass\"><record key=\"pass\" "
                      "success=\"9223372036854775807\" failure=\"1\"/></expert></coachmemory>")
        << QStringLiteral("attribute 'success' on <record>: expected a whole number from 0 to "
                          "1000000000000000, got '9223372036854775807'");
    QTest::newRow("count past 2^63")
        << QByteArray("<coachmemory format=\"1\"><expert name=\"pass\"><record key=\"pass\" "
                      "success=\"99999999999999999999\" failure=\"1\"/></expert></coachmemory>")
        << QStringLiteral("attribute 'success' on <record>: expected a whole number from 0 to "
                          "1000000000000000, got '99999999999999999999'");
    QTest::newRow("a planbase") << QByteArray("<planbase/>")
                                << QStringLiteral(
                                       "the root element is <planbase>; expected <coachmemory>");
}

void TestPlanbaseIo::corruptMemoryIsAnError()
{
    QFETCH(QByteArray, content);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("coach.memory.xml"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(content);
    file.close();
    const MemoryReadResult read = readMemoryFile(path);
    QVERIFY(!read.value);
    QCOMPARE(read.diagnostics.size(), size_t(1));
    QCOMPARE(read.diagnostics[0].file, path);
    QCOMPARE(read.diagnostics[0].message, message);
    QVERIFY(read.diagnostics[0].line >= 1 && read.diagnostics[0].column >= 1);
}

// A count at the bound is read, and learning keeps it there: the memory
// stays readable and no count ever decreases.
void TestPlanbaseIo::countsSaturateAtTheBound()
{
    const QByteArray atBound =
        "<coachmemory format=\"1\"><expert name=\"standard\"><record key=\"p\" "
        "success=\"1000000000000000\" failure=\"999999999999999\"/></expert></coachmemory>";
    MemoryReadResult read = readMemory(atBound, QStringLiteral("m"));
    QVERIFY(read.value);
    QCOMPARE(read.value->record(QStringLiteral("standard"), QStringLiteral("p")).success,
             Record::kMaxCount);
    const Plan plan{QStringLiteral("p"), {}, {}, {Step{{}, {GoalshotAction{QStringLiteral("A")}}}}};
    const auto experts = makeStandardExperts();
    for (int i = 0; i < 3; ++i) {
        learnOutcome(experts, plan, Outcome{Outcome::Kind::Success}, *read.value);
        learnOutcome(experts, plan, Outcome{Outcome::Kind::Aborted, 1}, *read.value);
    }
    const Record r = read.value->record(QStringLiteral("standard"), QStringLiteral("p"));
    QCOMPARE(r.success, Record::kMaxCount);
    QCOMPARE(r.failure, Record::kMaxCount); // 10^15 - 1, then stopped at the bound
    const MemoryReadResult again = readMemory(writeMemory(*read.value), QStringLiteral("m"));
    QVERIFY(again.value);
    QCOMPARE(*again.value, *read.value);
}

void TestPlanbaseIo::opponentRoundTrip()
{
    OpponentProfile profile;
    profile.name = QStringLiteral("tight-marking");
    profile.rules = {{ActionKind::Pass, regions(u"58-60 68-70"), 0.6},
                     {ActionKind::Pass, std::nullopt, 0.3},
                     {ActionKind::Dribble, std::nullopt, 0.8},
                     {ActionKind::Goalshot, RegionSet::single(10), 0}};
    const QByteArray written = writeOpponent(profile);
    QVERIFY(written.contains(R"(<rule kind="pass" regions="58-60 68-70" success="0.6"/>)"));
    QVERIFY(written.contains(R"(<rule kind="goalshot" regions="10" success="0"/>)"));
    const OpponentReadResult read = readOpponent(written, QStringLiteral("o"));
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    QVERIFY(*read.value == profile);
    QCOMPARE(writeOpponent(*read.value), written);
}

void TestPlanbaseIo::opponentDefence()
{
    // Every element and attribute, out of canonical order and with a count of 1 spelt out.
    const QByteArray text = R"(<opponent name="d">
  <defence>
    <others behaviour="press" reaction="0.1"/>
    <assign behaviour="zone" regions="27-29 37" speed="1800" count="1"/>
    <robot id="3" behaviour="mark" target="5" distance="250" speed="2500" reaction="0.2"/>
    <assign count="2" behaviour="mark"/>
    <robot id="0" behaviour="keeper" distance="60"/>
    <robot id="15" behaviour="stand"/>
  </defence>
  <rule kind="pass" success="0.3"/>
</opponent>)";
    const OpponentReadResult read = readOpponent(text, QStringLiteral("o"));
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    using Role = OpponentProfile::Role;
    QCOMPARE(read.value->rules.size(), std::size_t(1));
    QVERIFY(read.value->defence);
    const OpponentProfile::Defence &d = *read.value->defence;
    QCOMPARE(d.robots.size(), std::size_t(3));
    QCOMPARE(d.robots[0].id, 3);
    QCOMPARE(d.robots[0].behaviour.role, Role::Mark);
    QCOMPARE(d.robots[0].behaviour.target, std::optional<int>(5));
    QCOMPARE(d.robots[0].behaviour.distance, std::optional<double>(250));
    QCOMPARE(d.robots[0].behaviour.speed, std::optional<double>(2500));
    QCOMPARE(d.robots[0].behaviour.reaction, std::optional<double>(0.2));
    QCOMPARE(d.robots[1].behaviour.role, Role::Keeper);
    QCOMPARE(d.robots[1].behaviour.distance, std::optional<double>(60));
    QCOMPARE(d.robots[2].id, 15);
    QCOMPARE(d.robots[2].behaviour.role, Role::Stand);
    QCOMPARE(d.rules.size(), std::size_t(2));
    QCOMPARE(d.rules[0].behaviour.role, Role::Zone);
    QCOMPARE(d.rules[0].behaviour.regions, regions(u"27-29 37"));
    QCOMPARE(d.rules[0].count, 1);
    QCOMPARE(d.rules[1].count, 2);
    QCOMPARE(d.rules[1].behaviour.target, std::nullopt);
    QVERIFY(d.others);
    QCOMPARE(d.others->role, Role::Press);
    QCOMPARE(d.others->reaction, std::optional<double>(0.1));

    const QByteArray written = writeOpponent(*read.value);
    QVERIFY(written.contains(R"(<robot id="3" behaviour="mark" target="5" distance="250" )"
                             R"(speed="2500" reaction="0.2"/>)"));
    QVERIFY(written.contains(R"(<assign behaviour="zone" regions="27-29 37" speed="1800"/>)"));
    QVERIFY(written.contains(R"(<assign count="2" behaviour="mark"/>)"));
    QVERIFY(written.indexOf("<rule") < written.indexOf("<defence>"));
    QVERIFY(written.indexOf("<assign") > written.lastIndexOf("<robot"));
    QVERIFY(written.indexOf("<others") > written.lastIndexOf("<assign"));
    const OpponentReadResult again = readOpponent(written, QStringLiteral("again"));
    QVERIFY2(again.value, qPrintable(diagnosticsText(again.diagnostics)));
    QCOMPARE(*again.value, *read.value);
    QCOMPARE(writeOpponent(*again.value), written);

    // An empty <defence/> (everyone stands) is kept apart from none.
    const OpponentReadResult empty =
        readOpponent("<opponent><defence/></opponent>", QStringLiteral("e"));
    QVERIFY(empty.value && empty.value->defence);
    QVERIFY(writeOpponent(*empty.value).contains("<defence/>"));
}

void TestPlanbaseIo::opponentWithoutDefenceWritesNone()
{
    const QByteArray text = R"(<opponent name="old"><rule kind="pass" success="0.3"/></opponent>)";
    const OpponentReadResult read = readOpponent(text, QStringLiteral("o"));
    QVERIFY(read.value);
    QVERIFY(!read.value->defence);
    QVERIFY(!writeOpponent(*read.value).contains("defence"));
}

void TestPlanbaseIo::opponentSuccessFor()
{
    const QByteArray text = R"(<opponent name="tight-marking">
  <rule kind="pass" regions="58-60 68-70" success="0.6"/>
  <rule kind="pass" success="0.3"/>
  <rule kind="dribble" success="0.8"/>
  <rule kind="goalshot" success="0.5"/>
</opponent>)";
    const OpponentReadResult read = readOpponent(text, QStringLiteral("o"));
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    const OpponentProfile &p = *read.value;
    QCOMPARE(p.successFor(ActionKind::Pass, 59), 0.6);
    QCOMPARE(p.successFor(ActionKind::Pass, 70), 0.6);
    QCOMPARE(p.successFor(ActionKind::Pass, 61), 0.3);
    QCOMPARE(p.successFor(ActionKind::Dribble, 1), 0.8);
    QCOMPARE(p.successFor(ActionKind::Goalshot, 10), 0.5);
    QCOMPARE(p.successFor(ActionKind::Move, 10), 1.0);
    QCOMPARE(OpponentProfile{}.successFor(ActionKind::Pass, 10), 0.5);
}

void TestPlanbaseIo::bigPlanbase()
{
    // Ten thousand plans: the reader feeds the parser in pieces, so this
    // crosses many piece boundaries; a problem in the last plan must still
    // be reported on its own line and column.
    Planbase pb;
    pb.name = QStringLiteral("Big");
    const Planbase every = everyElement();
    for (int i = 0; i < 10000; ++i) {
        Plan plan = every.plans[i % 2];
        plan.name = QStringLiteral("plan-%1").arg(i);
        plan.description = QStringLiteral("generated plan number %1, caf\u00e9 \u26bd").arg(i);
        pb.plans.push_back(std::move(plan));
    }
    const QByteArray written = writePlanbase(pb);
    QElapsedTimer timer;
    timer.start();
    const PlanbaseReadResult read = readPlanbase(written, QStringLiteral("big"));
    qInfo("read %lld bytes, %d plans in %lld ms", qint64(written.size()), int(pb.plans.size()),
          timer.elapsed());
    QVERIFY2(read.value, qPrintable(diagnosticsText(read.diagnostics)));
    QVERIFY(*read.value == pb);

    std::get<PassAction>(pb.plans.back().steps[1].actions[0]).to = QStringLiteral("Z");
    const QByteArray broken = writePlanbase(pb);
    const qsizetype at = broken.lastIndexOf("<pass from=\"A\" to=\"Z\"/>");
    const qint64 line = broken.first(at).count('\n') + 1;
    const qint64 column = QString::fromUtf8(broken.first(at)).size() -
                          QString::fromUtf8(broken.first(broken.lastIndexOf('\n', at) + 1)).size() +
                          1;
    const PlanbaseReadResult bad = readPlanbase(broken, QStringLiteral("big"));
    QVERIFY(!bad.value);
    QCOMPARE(bad.diagnostics.size(), size_t(1));
    QCOMPARE(bad.diagnostics[0].line, line);
    QCOMPARE(bad.diagnostics[0].column, column);
}

void TestPlanbaseIo::saveReplacesAtomically()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("offense.planbase.xml"));
    QString error;
    QVERIFY2(writeFileAtomically(path, writePlanbase(contractExample()), &error),
             qPrintable(error));
    const PlanbaseReadResult read = readPlanbaseFile(path);
    QVERIFY(read.value && *read.value == contractExample());
    QVERIFY(writeFileAtomically(path, "second", &error));
    QCOMPARE(readAll(path), QByteArray("second"));

    // A save that cannot happen leaves what is there alone.
    const QString missingDir = dir.filePath(QStringLiteral("no/such/dir/x.xml"));
    QVERIFY(!writeFileAtomically(missingDir, "data", &error));
    QVERIFY(error.contains(missingDir));
    QVERIFY(!writeFileAtomically(dir.path(), "data", &error));
    QVERIFY(QFileInfo(dir.path()).isDir());
    QCOMPARE(readAll(path), QByteArray("second"));
}

void TestPlanbaseIo::mirroredPlanName_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("mirrored");
    QTest::newRow("side first") << "left-wing-attack"
                                << "right-wing-attack";
    QTest::newRow("side last") << "corner-right"
                               << "corner-left";
    QTest::newRow("side inside") << "cross-left-post"
                                 << "cross-right-post";
    QTest::newRow("both sides") << "left-to-right"
                                << "right-to-left";
    QTest::newRow("case kept") << "Left wing, RIGHT post"
                               << "Right wing, LEFT post";
    QTest::newRow("underscore and digit") << "wing_left2"
                                          << "wing_right2";
    QTest::newRow("not a side word") << "leftover-bright"
                                     << "leftover-bright (mirrored)";
    QTest::newRow("no side word") << "kickoff"
                                  << "kickoff (mirrored)";
    QTest::newRow("mirrored back") << "kickoff (mirrored)"
                                   << "kickoff";
    QTest::newRow("empty") << ""
                           << " (mirrored)";
}

void TestPlanbaseIo::mirroredPlanName()
{
    QFETCH(QString, name);
    QFETCH(QString, mirrored);
    QCOMPARE(sc::mirroredPlanName(name), mirrored);
    // Mirroring is its own inverse, and so is the name rule.
    QCOMPARE(sc::mirroredPlanName(mirrored), name);
}

void TestPlanbaseIo::mirroredPlan()
{
    // Row r becomes row 7 - r: the left wing's 19 is the right wing's 69.
    QCOMPARE(mirroredRegion(19), 69);
    QCOMPARE(mirroredRegion(1), 71);
    QCOMPARE(mirroredRegion(45), 35);
    QCOMPARE(mirroredRegion(0), 0); // not a region: left alone
    const PlanbaseReadResult read =
        readPlanbaseFile(QStringLiteral(SC_SOURCE_DIR "/planbases/ssl-offense.planbase.xml"));
    QVERIFY(read.value);
    const Plan &left =
        read.value->plans[std::size_t(read.value->indexOfPlan(QStringLiteral("left-wing-cross")))];
    const Plan right = sc::mirroredPlan(left);
    QCOMPARE(right.name, left.name); // names are planname.h's business
    QCOMPARE(*conditionRegions(right.variants[0].conditions[0]),
             mirroredRegions(*conditionRegions(left.variants[0].conditions[0])));
    const auto &dribble = std::get<DribbleAction>(right.steps[0].actions[0]);
    QCOMPARE(dribble.to, mirroredRegion(std::get<DribbleAction>(left.steps[0].actions[0]).to));
    // Twice is the plan itself, and the mirror of a valid plan is valid.
    QCOMPARE(sc::mirroredPlan(right), left);
    Planbase both = *read.value;
    both.plans.push_back(right);
    both.plans.back().name = sc::mirroredPlanName(left.name) + QStringLiteral(" 2");
    QVERIFY(validatePlanbase(both).empty());
}

QTEST_GUILESS_MAIN(TestPlanbaseIo)
#include "tst_planbaseio.moc"
