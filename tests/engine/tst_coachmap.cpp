// SPDX-License-Identifier: GPL-3.0-or-later
// The Coach map (docs/formats.md, "What would the Coach pick here"): region by region, what the
// Coach would pick.
#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "engine/selection/coachmap.h"
#include "testplans.h"

#include <QTest>

using namespace sc;
using namespace sc::test;

class TestCoachMap : public QObject
{
    Q_OBJECT
private slots:
    void equalsAssessOneSituationAtATime_data();
    void equalsAssessOneSituationAtATime();
    void noBallCarrierIsAnError();
    void carrierPlacedByRegionMoves();
    void tieGoesToTheFirstPlan();
};

namespace {

QString source(const char *relative)
{
    return QStringLiteral(SC_SOURCE_DIR "/") + QString::fromLatin1(relative);
}

/// @p s with its ball carrier and the ball at the centre of @p region,
/// the carrier named explicitly: the situation one cell of the map stands for.
Situation movedTo(Situation s, const Field &f, int region)
{
    const int carrier = s.ballCarrierIndex();
    Robot &r = s.own[std::size_t(carrier)];
    r.position = f.regionCenter(region);
    r.givenRegion = 0;
    s.ball = r.position;
    s.ballCarrierId = r.id;
    return s;
}

Coach coachOf(std::vector<Plan> plans)
{
    return Coach(Planbase{QStringLiteral("test"), {}, std::nullopt, std::move(plans)});
}

} // namespace

void TestCoachMap::equalsAssessOneSituationAtATime_data()
{
    QTest::addColumn<QString>("planbase");
    QTest::addColumn<QString>("situation");
    const char *offense[] = {"byline-cutback",   "central-buildup", "counter-attack",
                             "crowded-box",      "edge-of-box",     "left-wing-attack",
                             "right-wing-attack"};
    for (const char *name : offense)
        QTest::newRow(name) << source("planbases/ssl-offense.planbase.xml")
                            << source("planbases/situations/") + QString::fromLatin1(name) +
                                   QStringLiteral(".situation.xml");
    QTest::newRow("paper-fig6") << source("planbases/paper-fig6.planbase.xml")
                                << source("planbases/situations/paper-fig6.situation.xml");
}

void TestCoachMap::equalsAssessOneSituationAtATime()
{
    QFETCH(QString, planbase);
    QFETCH(QString, situation);
    const auto pb = readPlanbaseFile(planbase);
    const auto st = readSituationFile(situation);
    QVERIFY(pb.value && st.value);
    Coach coach(*pb.value);
    // Some memory, so that the probabilities are not all equal.
    for (int p = 0; p < int(coach.planbase().plans.size()); p += 3)
        coach.learn(p, p % 2 ? Outcome::success() : Outcome::failed(1, 1));

    QString error;
    const std::optional<CoachMap> map = computeCoachMap(coach, *st.value, &error);
    QVERIFY2(map, qPrintable(error));
    const Situation &s = *st.value;
    QCOMPARE(map->ballCarrierId, s.own[std::size_t(s.ballCarrierIndex())].id);
    const Field f = s.field.value_or(coach.planbase().effectiveField());
    int withPlans = 0;
    for (int region = 1; region <= kRegionCount; ++region) {
        const CoachMapCell &cell = map->cells[std::size_t(region - 1)];
        QCOMPARE(cell.region, region);
        const auto expected = coach.assess(coach.applicable(coach.prepare(movedTo(s, f, region))));
        QCOMPARE(cell.plans.size(), expected.size());
        int top = -1;
        double best = 0;
        for (std::size_t i = 0; i < expected.size(); ++i) {
            const PlanAssessment &a = cell.plans[i];
            const PlanAssessment &b = expected[i];
            QCOMPARE(a.applicable.plan, b.applicable.plan);
            QCOMPARE(a.applicable.variant, b.applicable.variant);
            QCOMPARE(a.applicable.robotOfRole, b.applicable.robotOfRole);
            QCOMPARE(a.experts, b.experts);
            QCOMPARE(a.probability, b.probability);
            if (top < 0 || b.probability > best) {
                top = b.applicable.plan;
                best = b.probability;
            }
        }
        QCOMPARE(cell.top, top);
        QCOMPARE(cell.probability, best);
        withPlans += top >= 0;
    }
    // Every bundled situation has regions with and without a plan.
    QVERIFY2(withPlans > 0 && withPlans < kRegionCount, qPrintable(QString::number(withPlans)));
}

void TestCoachMap::noBallCarrierIsAnError()
{
    const Coach coach = coachOf({Plan{QStringLiteral("p"),
                                      {},
                                      {Variant{{ballcarrier("A", "1-80")}}},
                                      {Step{{}, {goalshot("A")}}}}});
    Situation s;
    s.own = {robotIn(1, 34)};
    s.ball = Vec2(4000, 2000); // far from robot 1
    QString error;
    QVERIFY(!computeCoachMap(coach, s, &error));
    QVERIFY(error.contains(QStringLiteral("no ball carrier")));
}

// A carrier placed by region="34" keeps that region in the situation; the
// map must still put it in every other region.
void TestCoachMap::carrierPlacedByRegionMoves()
{
    const Coach coach = coachOf({Plan{QStringLiteral("corner"),
                                      {},
                                      {Variant{{ballcarrier("A", "1")}}},
                                      {Step{{}, {goalshot("A")}}}}});
    Situation s;
    s.own = {robotIn(3, 34)};
    s.ballCarrierId = 3;
    QString error;
    const auto map = computeCoachMap(coach, s, &error);
    QVERIFY(map);
    QCOMPARE(map->cells[0].top, 0);
    QCOMPARE(map->cells[0].probability, 1.0);
    QCOMPARE(map->cells[33].top, -1);
    QVERIFY(map->cells[33].plans.empty());
}

void TestCoachMap::tieGoesToTheFirstPlan()
{
    const Variant anywhere{{ballcarrier("A", "1-80")}};
    const Step shot{{}, {goalshot("A")}};
    Coach coach =
        coachOf({Plan{QStringLiteral("x"), {}, {anywhere}, {shot}},
                 Plan{QStringLiteral("y"), {}, {anywhere}, {shot}},
                 Plan{QStringLiteral("z"), {}, {Variant{{ballcarrier("A", "5")}}}, {shot}}});
    coach.learn(2, Outcome::success());
    Situation s;
    s.own = {robotIn(3, 34)};
    s.ballCarrierId = 3;
    QString error;
    const auto map = computeCoachMap(coach, s, &error);
    QVERIFY(map);
    QCOMPARE(map->cells[33].top, 0); // x and y tie at 0.5
    QCOMPARE(map->cells[33].probability, 0.5);
    QCOMPARE(map->cells[4].top, 2); // z learnt a success
    QCOMPARE(map->cells[4].plans.size(), std::size_t(3));
}

QTEST_GUILESS_MAIN(TestCoachMap)
#include "tst_coachmap.moc"
