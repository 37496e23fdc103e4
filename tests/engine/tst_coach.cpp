// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/coach.h"
#include "testplans.h"

#include <QTest>

using namespace sc;
using namespace sc::test;

class TestCoach : public QObject
{
    Q_OBJECT
private slots:
    void regionLookup();
    void applicableInPlanbaseOrder();
    void firstConsistentVariant();
    void fig6Sequence();
    void factors();
    void learningRules_data();
    void learningRules();
    void moveIsRecordedByNoExpert();
    void beta22Distribution();
    void seededDrawIsReproducible();
    void drawFrequenciesMatchProbabilities();
    void rngIsPlatformIndependent();
    void drawAtIsTheDrawsInterval();
    void assessPlanMatchesAssess();
    void betaDensity();
};

namespace {

Situation fig5Situation()
{
    Situation s;
    s.own = {robotIn(1, 35), robotIn(2, 38), robotIn(3, 61)};
    s.opponents = {robotIn(1, 10)};
    s.ball = s.own[0].position;
    return s;
}

std::pair<double, double> probabilities(const Coach &coach)
{
    const World w = coach.prepare(fig5Situation());
    const auto assessed = coach.assess(coach.applicable(w));
    // Q_ASSERT vanishes in Release: a missing plan must fail the comparisons, not crash.
    if (assessed.size() != 2)
        return {-1, -1};
    return {assessed[0].probability, assessed[1].probability};
}

} // namespace

void TestCoach::regionLookup()
{
    Planbase pb = paperFig5();
    Plan c{QStringLiteral("C"),
           {},
           {Variant{{ballcarrier("A", "70")}}, Variant{{ballcarrier("A", "1 2")}}},
           {Step{{}, {goalshot("A")}}}};
    pb.plans.push_back(c);
    const Coach coach(pb);
    Situation s = fig5Situation();
    QCOMPARE(coach.possiblyApplicable(coach.prepare(s)), (std::vector<int>{0, 1}));
    s.own[0] = robotIn(1, 2);
    s.ball = s.own[0].position;
    QCOMPARE(coach.possiblyApplicable(coach.prepare(s)), (std::vector<int>{2}));
    s.ball = Vec2(0, 0); // nobody within 200 mm of the ball
    QVERIFY(coach.possiblyApplicable(coach.prepare(s)).empty());
    QVERIFY(coach.applicable(coach.prepare(s)).empty());
}

void TestCoach::applicableInPlanbaseOrder()
{
    const Coach coach(paperFig5());
    const World w = coach.prepare(fig5Situation());
    const auto plans = coach.applicable(w);
    QCOMPARE(plans.size(), std::size_t(2));
    QCOMPARE(plans[0].plan, 0);
    QCOMPARE(plans[1].plan, 1);
    const Binding b = coach.bindingOf(plans[1], w);
    QCOMPARE(b.value(QStringLiteral("A")), 1);
    QCOMPARE(b.value(QStringLiteral("B")), 2);
    QCOMPARE(b.size(), 2);
}

void TestCoach::firstConsistentVariant()
{
    Planbase pb;
    pb.plans.push_back(
        {QStringLiteral("two-ways"),
         {},
         {Variant{{ballcarrier("A", "35"), player("B", "70")}}, // nobody in 70
          Variant{{ballcarrier("A", "35"), player("B", "38")}}, Variant{{ballcarrier("A", "35")}}},
         {Step{{}, {goalshot("A")}}}});
    const Coach coach(pb);
    const auto plans = coach.applicable(coach.prepare(fig5Situation()));
    QCOMPARE(plans.size(), std::size_t(1));
    QCOMPARE(plans[0].variant, 1);
}

// Paper Fig. 6 (docs/formats.md, "Worked example: the paper's Fig. 6"): 1/3 and 2/3 a priori;
// 0.43/0.57 after B failed at step 1, action 1; 0.57/0.43 after A succeeded.
void TestCoach::fig6Sequence()
{
    Coach coach(paperFig5());
    {
        const World w = coach.prepare(fig5Situation());
        const auto a = coach.assess(coach.applicable(w));
        QCOMPARE(a[0].experts, (std::vector<double>{0.5, 0.5, 0.5, 0.5}));
        QCOMPARE(a[1].experts, (std::vector<double>{1.0, 0.5, 0.5, 0.5}));
        QCOMPARE(a[0].score, 0.0625);
        QCOMPARE(a[1].score, 0.125);
    }
    auto [a0, b0] = probabilities(coach);
    QVERIFY(qAbs(a0 - 1.0 / 3) < 0.005 && qAbs(b0 - 2.0 / 3) < 0.005);

    coach.learn(1, Outcome::failed(1, 1));
    auto [a1, b1] = probabilities(coach);
    QVERIFY2(qAbs(a1 - 0.43) < 0.005, qPrintable(QString::number(a1)));
    QVERIFY2(qAbs(b1 - 0.57) < 0.005, qPrintable(QString::number(b1)));
    QCOMPARE(coach.memory().record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{0, 1}));
    QCOMPARE(coach.memory().record(QStringLiteral("standard"), QStringLiteral("B")),
             (Record{0, 1}));

    coach.learn(0, Outcome::success());
    auto [a2, b2] = probabilities(coach);
    QVERIFY2(qAbs(a2 - 0.57) < 0.005, qPrintable(QString::number(a2)));
    QVERIFY2(qAbs(b2 - 0.43) < 0.005, qPrintable(QString::number(b2)));
    QCOMPARE(coach.memory().record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{1, 1}));
    QCOMPARE(coach.memory().record(QStringLiteral("dribble"), QStringLiteral("dribble")),
             (Record{1, 0}));
    QCOMPARE(coach.memory().record(QStringLiteral("goalshot"), QStringLiteral("goalshot")),
             (Record{1, 0}));
}

void TestCoach::factors()
{
    Coach coach(paperFig5());
    coach.memory().recordRef(QStringLiteral("standard"), QStringLiteral("A")) = {3, 1};
    const World w = coach.prepare(fig5Situation());
    auto standardOfA = [&] { return coach.assess(coach.applicable(w))[0].experts[3]; };
    QCOMPARE(standardOfA(), 4.0 / 6.0);
    coach.setFactors({2, 1}); // (2*3+1)/(2*3+1+2)
    QCOMPARE(standardOfA(), 7.0 / 9.0);
    coach.setFactors({1, 3}); // (3+1)/(3+3+2)
    QCOMPARE(standardOfA(), 0.5);
}

void TestCoach::learningRules_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("step");
    QTest::addColumn<int>("action");
    QTest::addColumn<Record>("dribble");
    QTest::addColumn<Record>("pass");
    QTest::addColumn<Record>("goalshot");
    QTest::addColumn<Record>("standard");
    using K = Outcome::Kind;
    // Plan A: step 1 dribble, step 2 pass, step 3 goalshot.
    QTest::newRow("success") << int(K::Success) << 0 << 0 << Record{1, 0} << Record{1, 0}
                             << Record{1, 0} << Record{1, 0};
    QTest::newRow("goal opportunity at 2") << int(K::GoalOpportunity) << 2 << 0 << Record{1, 0}
                                           << Record{1, 0} << Record{} << Record{1, 0};
    QTest::newRow("failed at 2.1")
        << int(K::Failed) << 2 << 1 << Record{1, 0} << Record{0, 1} << Record{} << Record{0, 1};
    QTest::newRow("failed at 1.1")
        << int(K::Failed) << 1 << 1 << Record{0, 1} << Record{} << Record{} << Record{0, 1};
    QTest::newRow("aborted after 1")
        << int(K::Aborted) << 1 << 0 << Record{1, 0} << Record{} << Record{} << Record{0, 1};
    QTest::newRow("aborted after 3") << int(K::Aborted) << 3 << 0 << Record{1, 0} << Record{1, 0}
                                     << Record{1, 0} << Record{0, 1};
}

void TestCoach::learningRules()
{
    QFETCH(int, kind);
    QFETCH(int, step);
    QFETCH(int, action);
    QFETCH(Record, dribble);
    QFETCH(Record, pass);
    QFETCH(Record, goalshot);
    QFETCH(Record, standard);
    Coach coach(paperFig5());
    const Outcome o{Outcome::Kind(kind), step, action};
    QVERIFY(o.problemWith(coach.planbase().plans[0]).isEmpty());
    coach.learn(0, o);
    const CoachMemory &m = coach.memory();
    QCOMPARE(m.record(QStringLiteral("dribble"), QStringLiteral("dribble")), dribble);
    QCOMPARE(m.record(QStringLiteral("pass"), QStringLiteral("pass")), pass);
    QCOMPARE(m.record(QStringLiteral("goalshot"), QStringLiteral("goalshot")), goalshot);
    QCOMPARE(m.record(QStringLiteral("standard"), QStringLiteral("A")), standard);
}

void TestCoach::moveIsRecordedByNoExpert()
{
    Planbase pb;
    pb.plans.push_back({QStringLiteral("m"),
                        {},
                        {Variant{{ballcarrier("A", "35"), player("B", "38")}}},
                        {Step{{}, {move("B", 39), dribble("A", 36)}},
                         Step{{ballcarrier("A", "36")}, {goalshot("A")}}}});
    Coach coach(pb);
    coach.learn(0, Outcome::failed(1, 1)); // the move "failed": no expert records it
    QCOMPARE(coach.memory().record(QStringLiteral("dribble"), QStringLiteral("dribble")), Record{});
    QVERIFY(!coach.memory().tables().contains(QStringLiteral("move")));
    QCOMPARE(coach.memory().record(QStringLiteral("standard"), QStringLiteral("m")),
             (Record{0, 1}));
    QVERIFY(!Outcome::failed(1, 3).problemWith(pb.plans[0]).isEmpty());
    QVERIFY(!Outcome::failed(3, 1).problemWith(pb.plans[0]).isEmpty());
}

void TestCoach::beta22Distribution()
{
    const Beta22 prior(Record{0, 0});
    QCOMPARE(prior.mode(), 0.5);
    QCOMPARE(prior.mean(), 0.5);
    // Beta(2,2): cdf(x) = 3x² - 2x³; the 5% quantile solves 3x²-2x³ = 0.05.
    QVERIFY(qAbs(prior.cdf(0.3) - (3 * 0.09 - 2 * 0.027)) < 1e-12);
    const auto [lo, hi] = prior.credibleInterval(0.9);
    QVERIFY(qAbs(3 * lo * lo - 2 * lo * lo * lo - 0.05) < 1e-9);
    QVERIFY(qAbs(lo + hi - 1) < 1e-9); // symmetric
    const Beta22 skewed(Record{8, 2});
    QCOMPARE(skewed.mode(), 9.0 / 12.0);
    QCOMPARE(skewed.mean(), 10.0 / 14.0);
    const auto [l2, h2] = skewed.credibleInterval(0.9);
    QVERIFY(l2 < skewed.mode() && skewed.mode() < h2);
    QVERIFY(qAbs(skewed.cdf(h2) - skewed.cdf(l2) - 0.9) < 1e-9);
    // Factors weigh the counts: 2 * 3 successes behave like 6.
    QCOMPARE(Beta22(Record{3, 1}, {2, 1}).mode(), Beta22(Record{6, 1}).mode());
}

void TestCoach::seededDrawIsReproducible()
{
    const Coach coach(paperFig5());
    const auto a = coach.assess(coach.applicable(coach.prepare(fig5Situation())));
    QList<int> first, again;
    for (std::uint64_t seed = 0; seed < 64; ++seed) {
        Rng r1(seed), r2(seed);
        first << Coach::draw(a, r1);
        again << Coach::draw(a, r2);
    }
    QCOMPARE(first, again);
    QVERIFY(first.contains(0) && first.contains(1));
    QCOMPARE(Coach::draw({}, *std::make_unique<Rng>(1)), -1);
}

void TestCoach::drawFrequenciesMatchProbabilities()
{
    const Coach coach(paperFig5());
    const auto a = coach.assess(coach.applicable(coach.prepare(fig5Situation())));
    const int n = 30000;
    int b = 0;
    for (int seed = 0; seed < n; ++seed) {
        Rng rng{std::uint64_t(seed)};
        b += Coach::draw(a, rng) == 1;
    }
    // 2/3 expected; 5 standard deviations is 0.0136.
    const double share = double(b) / n;
    QVERIFY2(qAbs(share - 2.0 / 3) < 0.0136, qPrintable(QString::number(share)));
}

void TestCoach::rngIsPlatformIndependent()
{
    // Fixed outputs of xoshiro256** seeded by SplitMix64(0): the picks of
    // `coach pick --seed` must never change between builds.
    Rng r(0);
    QCOMPARE(r.next(), 0x99ec5f36cb75f2b4ull);
    QCOMPARE(r.next(), 0xbf6e1f784956452aull);
    Rng u(42);
    const double x = u.uniform();
    QVERIFY(x >= 0 && x < 1);
}

void TestCoach::drawAtIsTheDrawsInterval()
{
    Coach coach(paperFig5());
    const auto assessed = coach.assess(coach.applicable(coach.prepare(fig5Situation())));
    QCOMPARE(assessed.size(), std::size_t(2)); // A 1/3, B 2/3
    QCOMPARE(Coach::drawAt(assessed, 0.0), 0);
    QCOMPARE(Coach::drawAt(assessed, 0.3333), 0);
    QCOMPARE(Coach::drawAt(assessed, 0.3334), 1);
    QCOMPARE(Coach::drawAt(assessed, 0.9999), 1);
    QCOMPARE(Coach::drawAt({}, 0.5), -1);
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
        Rng a(seed), b(seed);
        QCOMPARE(Coach::draw(assessed, a), Coach::drawAt(assessed, b.uniform()));
    }
}

void TestCoach::assessPlanMatchesAssess()
{
    Coach coach(paperFig5());
    coach.learn(1, Outcome::failed(1, 1));
    const auto assessed = coach.assess(coach.applicable(coach.prepare(fig5Situation())));
    for (const PlanAssessment &a : assessed)
        QCOMPARE(coach.assessPlan(coach.planbase().plans[std::size_t(a.applicable.plan)]),
                 a.experts);
    // A plan being drawn: not in the planbase, not even valid.
    Plan drawn;
    drawn.name = QStringLiteral("B");
    drawn.steps.resize(1);
    drawn.steps[0].actions = {PassAction{QStringLiteral("A"), QStringLiteral("Z")},
                              PassAction{QStringLiteral("A"), QStringLiteral("Z")}};
    const std::vector<double> v = coach.assessPlan(drawn);
    QCOMPARE(v.size(), std::size_t(4));
    QCOMPARE(v[0], 1.0);                                 // no dribble
    QVERIFY(qAbs(v[1] - (1.0 / 3) * (1.0 / 3)) < 1e-12); // two passes at 1/3
    QVERIFY(qAbs(v[3] - 1.0 / 3) < 1e-12);               // plan B's record
}

void TestCoach::betaDensity()
{
    const Beta22 beta(Record{3, 1});
    // Beta(5, 3): integrates to 1, peaks at the mode, vanishes at the ends.
    double integral = 0;
    constexpr int n = 20000;
    for (int i = 0; i < n; ++i)
        integral += beta.density((i + 0.5) / n) / n;
    QVERIFY(qAbs(integral - 1) < 1e-6);
    QVERIFY(beta.density(beta.mode()) > beta.density(beta.mode() - 0.05));
    QVERIFY(beta.density(beta.mode()) > beta.density(beta.mode() + 0.05));
    QCOMPARE(beta.density(0), 0.0);
    QCOMPARE(beta.density(1), 0.0);
}

QTEST_GUILESS_MAIN(TestCoach)
#include "tst_coach.moc"
