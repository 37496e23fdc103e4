// SPDX-License-Identifier: GPL-3.0-or-later
// sc::TeamCoach, the loop a team embeds (docs/embedding.md): open, decide,
// report, save; the same numbers as the Coach underneath.
#include "engine/io/memoryio.h"
#include "engine/io/memorystore.h"
#include "engine/io/situationio.h"
#include "engine/selection/teamcoach.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace sc;

namespace {

QString source(const char *relative)
{
    return QStringLiteral(SC_SOURCE_DIR "/") + QString::fromLatin1(relative);
}

const char *const kFig6 = "planbases/paper-fig6.planbase.xml";

Situation fig6Situation()
{
    return *readSituationFile(source("planbases/situations/paper-fig6.situation.xml")).value;
}

CoachMemory memoryIn(const QString &path)
{
    return *readMemoryFile(path).value;
}

} // namespace

class TestTeamCoach : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(mDir.isValid()); }
    void openReportsEveryProblem();
    void decidesAsTheCoachDraws();
    void reportLearnsAndRefusesBadOutcomes();
    void saveMergesWithOtherWriters();
    void decidesAndLearnsByTheCoachsOptions();

private:
    QTemporaryDir mDir;
};

void TestTeamCoach::openReportsEveryProblem()
{
    const QString bad = QStringLiteral(SC_TEST_DATA_DIR "/invalid/no-variant.planbase.xml");
    const QString badMemory = QStringLiteral(SC_TEST_DATA_DIR "/invalid/bad-record.memory.xml");
    QStringList errors;
    QVERIFY(!TeamCoach::open(bad, badMemory, &errors));
    QVERIFY(errors.size() >= 2);
    QVERIFY2(errors.first().startsWith(bad + u':') && errors.first().contains(u": error: "),
             qPrintable(errors.join(u'\n')));
    QVERIFY2(errors.last().startsWith(badMemory + u':'), qPrintable(errors.join(u'\n')));
    errors.clear();
    // A missing memory is an empty one.
    QVERIFY(TeamCoach::open(source(kFig6), mDir.filePath(QStringLiteral("none.xml")), &errors));
    QVERIFY(errors.isEmpty());
}

void TestTeamCoach::decidesAsTheCoachDraws()
{
    const auto team =
        TeamCoach::open(source(kFig6), mDir.filePath(QStringLiteral("d.xml")), nullptr, 5);
    QVERIFY(team);
    const Situation situation = fig6Situation();
    const World world = team->coach().prepare(situation);
    const std::vector<PlanAssessment> assessed =
        team->coach().assess(team->coach().applicable(world));
    QCOMPARE(assessed.size(), std::size_t(2));
    Rng rng(5);
    for (int i = 0; i < 20; ++i) {
        const Decision d = team->decide(situation);
        const PlanAssessment &a = assessed[std::size_t(Coach::draw(assessed, rng))];
        QCOMPARE(d.plan, a.applicable.plan);
        QCOMPARE(d.planName, team->planbase().plans[std::size_t(d.plan)].name);
        QCOMPARE(d.variant, a.applicable.variant);
        QCOMPARE(d.binding, team->coach().bindingOf(a.applicable, world));
        QCOMPARE(d.probability, a.probability);
    }
    // Nobody holds the ball: no plan.
    Situation loose = situation;
    loose.ballCarrierId.reset();
    loose.ball = Vec2(0, 2900);
    QVERIFY(!team->decide(loose).hasPlan());
}

void TestTeamCoach::reportLearnsAndRefusesBadOutcomes()
{
    const auto team =
        TeamCoach::open(source(kFig6), mDir.filePath(QStringLiteral("r.xml")), nullptr, 1);
    const Decision d = team->decide(fig6Situation());
    QVERIFY(d.hasPlan());
    QVERIFY(team->report(d, Outcome::failed(9, 1)).contains(u"out of range"));
    QVERIFY(!team->report(Decision{}, Outcome::success()).isEmpty());
    QCOMPARE(team->pendingOutcomes(), 0);
    QVERIFY(team->coach().memory().isEmpty());
    QCOMPARE(team->report(d, Outcome::success()), QString());
    QCOMPARE(team->pendingOutcomes(), 1);
    QCOMPARE(team->coach().memory().record(QStringLiteral("standard"), d.planName).success, 1);
}

void TestTeamCoach::saveMergesWithOtherWriters()
{
    const QString path = mDir.filePath(QStringLiteral("shared.memory.xml"));
    const auto a = TeamCoach::open(source(kFig6), path, nullptr, 1);
    const auto b = TeamCoach::open(source(kFig6), path, nullptr, 2);
    const Decision da = a->decide(fig6Situation());
    const Decision db = b->decide(fig6Situation());
    QCOMPARE(a->report(da, Outcome::success()), QString());
    QCOMPARE(b->report(db, Outcome::success()), QString());
    QCOMPARE(b->report(db, Outcome::success()), QString());
    QVERIFY(a->saveMemory());
    QVERIFY(b->saveMemory());
    QCOMPARE(b->pendingOutcomes(), 0);
    const CoachMemory saved = memoryIn(path);
    const auto standard = [&saved](const QString &plan) {
        return saved.record(QStringLiteral("standard"), plan).success;
    };
    QCOMPARE(standard(da.planName) + (da.planName == db.planName ? 0 : standard(db.planName)), 3);
    // b now assesses with a's outcome too; saving again adds nothing.
    QCOMPARE(b->coach().memory(), saved);
    QVERIFY(b->saveMemory());
    QCOMPARE(memoryIn(path), saved);
    // A save that cannot write keeps the outcomes for the next one.
    const auto c =
        TeamCoach::open(source(kFig6), mDir.filePath(QStringLiteral("no/dir/m.xml")), nullptr, 3);
    QCOMPARE(c->report(c->decide(fig6Situation()), Outcome::success()), QString());
    QString error;
    QVERIFY(!c->saveMemory(&error));
    QVERIFY(!error.isEmpty());
    QCOMPARE(c->pendingOutcomes(), 1);
}

void TestTeamCoach::decidesAndLearnsByTheCoachsOptions()
{
    // The embedding gets the same Coach as `coach live --selection
    // greedy-mode --context`: the best score every time (the paper's draw
    // takes plan A a third of the time in Fig. 6), and the outcome learned
    // into the context records, which the saved file keeps.
    const QString memory = mDir.filePath(QStringLiteral("options.memory.xml"));
    auto team = TeamCoach::open(source(kFig6), memory, nullptr, 7);
    QVERIFY(team);
    CoachOptions options;
    options.selection = SelectionRule::GreedyMode;
    options.context = true;
    team->setOptions(options);
    Decision d;
    for (int i = 0; i < 30; ++i) {
        d = team->decide(fig6Situation());
        QCOMPARE(d.planName, QStringLiteral("B"));
    }
    QVERIFY(team->report(d, Outcome::failed(1, 1)).isEmpty());
    QVERIFY(team->saveMemory());
    const CoachMemory saved = memoryIn(memory);
    double contexts = 0;
    const auto passes = saved.tables().value(QStringLiteral("pass"));
    for (auto r = passes.cbegin(); r != passes.cend(); ++r)
        if (r.key().startsWith(QStringLiteral("pass@")))
            contexts += r.value().failure;
    QCOMPARE(contexts, 1.0);
    QCOMPARE(saved.record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{0, 1}));
}

QTEST_GUILESS_MAIN(TestTeamCoach)
#include "tst_teamcoach.moc"
