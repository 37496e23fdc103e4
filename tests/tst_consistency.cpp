// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/coach.h"
#include "engine/consistency.h"
#include "testplans.h"

#include <QTest>

using namespace sc;
using namespace sc::test;

class TestConsistency : public QObject
{
    Q_OBJECT
private slots:
    void conditionsOrderedByClass();
    void fig3Backtracking();
    void fig3PrunedNeedsNoBacktrack();
    void allDifferent();
    void dependentFailureBacktracks();
    void independentConditions_data();
    void independentConditions();
    void freeRadius();
    void preBoundRolesAreRechecked();
    void stepBindsNewRole();
    void worstCasePrunes();
    void pruningAgreesWithPlainSearch();
    void moreRolesThanRobotsFailsAtOnce();
};

namespace {

ConditionSet compileVariant(const std::vector<Condition> &conditions, CompiledPlan *plan = nullptr)
{
    Plan p{QStringLiteral("p"), {}, {Variant{conditions}}, {Step{{}, {goalshot("A")}}}};
    CompiledPlan cp = CompiledPlan::compile(p);
    if (plan)
        *plan = cp;
    return cp.variants.front();
}

World worldOf(std::vector<Robot> own, std::vector<Robot> opp, int ballCarrierId)
{
    Situation s;
    s.own = std::move(own);
    s.opponents = std::move(opp);
    s.ballCarrierId = ballCarrierId;
    return World::fromSituation(s, Field{});
}

bool run(const ConditionSet &set, const World &w, std::vector<int> &robots, bool prune,
         CheckStats *stats = nullptr)
{
    return ConsistencyChecker({prune}).check(set, w, robots, stats);
}

} // namespace

void TestConsistency::conditionsOrderedByClass()
{
    const ConditionSet set =
        compileVariant({opponents("1-10"), passLineFree("A", "B"), player("B", "5"), freeRole("A"),
                        ballcarrier("A", "4")});
    QCOMPARE(set.assignmentEnd, 2);
    QCOMPARE(set.dependentEnd, 4);
    QCOMPARE(set.conditions[0].kind, CompiledCondition::Kind::Player);
    QCOMPARE(set.conditions[1].kind, CompiledCondition::Kind::BallCarrier);
    QCOMPARE(set.conditions[2].kind, CompiledCondition::Kind::PassLineFree);
    QCOMPARE(set.conditions[3].kind, CompiledCondition::Kind::Free);
    QCOMPARE(set.conditions[4].kind, CompiledCondition::Kind::Opponents);
    QCOMPARE(set.conditions[0].source, 2); // document positions are kept
}

// Paper Fig. 3: player one may stand on positions 1 and 2, player two only
// on position 1. Trying position 1 for player one first leaves player two
// nothing: the search backtracks and ends with one -> 2, two -> 1.
void TestConsistency::fig3Backtracking()
{
    CompiledPlan cp;
    const ConditionSet set =
        compileVariant({ballcarrier("C", "50"), player("one", "1 2"), player("two", "1")}, &cp);
    const World w = worldOf({robotIn(7, 1), robotIn(8, 2), robotIn(9, 50)}, {}, 9);
    std::vector<int> robots(cp.roles.size(), -1);
    CheckStats stats;
    QVERIFY(run(set, w, robots, false, &stats));
    QCOMPARE(w.ownIds[robots[cp.roleIndex(u"one")]], 8);
    QCOMPARE(w.ownIds[robots[cp.roleIndex(u"two")]], 7);
    // C, one -> 7 (dead end), one -> 8, two -> 7.
    QCOMPARE(stats.nodes, 4u);
}

void TestConsistency::fig3PrunedNeedsNoBacktrack()
{
    CompiledPlan cp;
    const ConditionSet set =
        compileVariant({ballcarrier("C", "50"), player("one", "1 2"), player("two", "1")}, &cp);
    const World w = worldOf({robotIn(7, 1), robotIn(8, 2), robotIn(9, 50)}, {}, 9);
    std::vector<int> robots(cp.roles.size(), -1);
    CheckStats stats;
    QVERIFY(run(set, w, robots, true, &stats));
    QCOMPARE(w.ownIds[robots[cp.roleIndex(u"one")]], 8);
    QCOMPARE(w.ownIds[robots[cp.roleIndex(u"two")]], 7);
    QCOMPARE(stats.nodes, 3u); // most constrained first: no dead end
}

void TestConsistency::allDifferent()
{
    CompiledPlan cp;
    const ConditionSet set =
        compileVariant({ballcarrier("A", "1"), player("B", "1 2"), player("C", "2")}, &cp);
    // Only two robots: A takes the carrier, B and C both need the one in region 2.
    const World w = worldOf({robotIn(1, 1), robotIn(2, 2)}, {}, 1);
    for (bool prune : {false, true}) {
        std::vector<int> robots(cp.roles.size(), -1);
        QVERIFY(!run(set, w, robots, prune));
        QVERIFY(std::all_of(robots.begin(), robots.end(), [](int r) { return r == -1; }));
    }
}

void TestConsistency::dependentFailureBacktracks()
{
    // Two candidate receivers; an opponent blocks the line to the first.
    CompiledPlan cp;
    const ConditionSet set =
        compileVariant({ballcarrier("A", "41"), player("B", "44 53"), passLineFree("A", "B")}, &cp);
    const Field f;
    const Vec2 a = f.regionCenter(41), b1 = f.regionCenter(44);
    const World w = worldOf({robotIn(0, 41), robotIn(1, 44), robotIn(2, 53)},
                            {robotAt(5, (a.x() + b1.x()) / 2, a.y() + 150)}, 0);
    for (bool prune : {false, true}) {
        std::vector<int> robots(cp.roles.size(), -1);
        CheckStats stats;
        QVERIFY(run(set, w, robots, prune, &stats));
        QCOMPARE(w.ownIds[robots[cp.roleIndex(u"B")]], 2);
        QVERIFY(stats.checks >= 2);
    }
    // With clearance 100 the opponent 150 mm off the line no longer blocks it.
    const ConditionSet narrow = compileVariant(
        {ballcarrier("A", "41"), player("B", "44 53"), passLineFree("A", "B", 100)}, &cp);
    std::vector<int> robots(cp.roles.size(), -1);
    QVERIFY(run(narrow, w, robots, true));
    QCOMPARE(w.ownIds[robots[cp.roleIndex(u"B")]], 1);
}

void TestConsistency::independentConditions_data()
{
    QTest::addColumn<int>("min");
    QTest::addColumn<int>("max");
    QTest::addColumn<bool>("holds");
    // Two opponents stand in 8-10.
    QTest::newRow("unbounded") << 0 << -1 << true;
    QTest::newRow("at most one") << 0 << 1 << false;
    QTest::newRow("exactly two") << 2 << 2 << true;
    QTest::newRow("at least three") << 3 << -1 << false;
}

void TestConsistency::independentConditions()
{
    QFETCH(int, min);
    QFETCH(int, max);
    QFETCH(bool, holds);
    CompiledPlan cp;
    const ConditionSet set = compileVariant(
        {ballcarrier("A", "1"), opponents("8-10", min, max), teammates("1", 1, 1)}, &cp);
    const World w = worldOf({robotIn(0, 1)}, {robotIn(0, 8), robotIn(1, 10), robotIn(2, 30)}, 0);
    for (bool prune : {false, true}) {
        std::vector<int> robots(cp.roles.size(), -1);
        QCOMPARE(run(set, w, robots, prune), holds);
    }
}

void TestConsistency::freeRadius()
{
    CompiledPlan cp;
    const ConditionSet set = compileVariant({ballcarrier("A", "1-80"), freeRole("A", 300)}, &cp);
    const World near = worldOf({robotAt(0, 0, 0)}, {robotAt(1, 250, 0)}, 0);
    const World far = worldOf({robotAt(0, 0, 0)}, {robotAt(1, 350, 0)}, 0);
    std::vector<int> robots(cp.roles.size(), -1);
    QVERIFY(!run(set, near, robots, true));
    QVERIFY(run(set, far, robots, true));
}

void TestConsistency::preBoundRolesAreRechecked()
{
    CompiledPlan cp;
    const ConditionSet set = compileVariant({ballcarrier("A", "5"), player("B", "6")}, &cp);
    const World w = worldOf({robotIn(0, 5), robotIn(1, 6), robotIn(2, 6)}, {}, 0);
    std::vector<int> robots(cp.roles.size(), -1);
    robots[cp.roleIndex(u"B")] = 2; // B was bound to robot 2 earlier in the plan
    QVERIFY(run(set, w, robots, true));
    QCOMPARE(robots[cp.roleIndex(u"B")], 2);
    robots[cp.roleIndex(u"B")] = 0; // a robot that is not in region 6
    robots[cp.roleIndex(u"A")] = -1;
    QVERIFY(!run(set, w, robots, true));
}

void TestConsistency::stepBindsNewRole()
{
    CompiledPlan cp;
    compileVariant({ballcarrier("A", "5")}, &cp);
    Plan p{QStringLiteral("p"),
           {},
           {Variant{{ballcarrier("A", "5")}}},
           {Step{{}, {dribble("A", 6)}},
            Step{{ballcarrier("A", "6"), player("C", "7")}, {pass("A", "C")}}}};
    cp = CompiledPlan::compile(p);
    const World w = worldOf({robotIn(0, 6), robotIn(1, 7)}, {}, 0);
    std::vector<int> robots(cp.roles.size(), -1);
    robots[cp.roleIndex(u"A")] = 0;
    QVERIFY(run(cp.steps[1], w, robots, true));
    QCOMPARE(robots[cp.roleIndex(u"C")], 1);
    QCOMPARE(cp.stepBallCarrierParts[1].conditions.size(), std::size_t(1));
}

// The benchmark's worst case: 8 roles, 11 own robots, every region
// overlapping, and a pass line that can never be free.
void TestConsistency::worstCasePrunes()
{
    std::vector<Condition> conds{ballcarrier("R0", "1-80")};
    const char *names[] = {"R1", "R2", "R3", "R4", "R5", "R6", "R7"};
    for (const char *n : names)
        conds.push_back(player(n, "1-80"));
    conds.push_back(passLineFree("R6", "R7", 5000)); // clearance wider than the field
    CompiledPlan cp;
    const ConditionSet set = compileVariant(conds, &cp);
    std::vector<Robot> own;
    for (int i = 0; i < 11; ++i)
        own.push_back(robotAt(i, -4000 + 800 * i, 0));
    const World w = worldOf(own, {robotAt(0, 0, 2500)}, 0);
    std::vector<int> robots(cp.roles.size(), -1);
    CheckStats pruned;
    QVERIFY(!run(set, w, robots, true, &pruned));
    QCOMPARE(pruned.nodes, 0u); // arc consistency empties the candidates before any assignment
    // The plain search has to try every ordered choice of R1..R6 first.
    CheckStats plain;
    QVERIFY(!run(set, w, robots, false, &plain));
    QVERIFY2(plain.nodes > 100000, qPrintable(QString::number(plain.nodes)));
}

// Random situations: the pruned and the plain search must agree on which
// variants are consistent, and every binding found must satisfy its variant.
void TestConsistency::pruningAgreesWithPlainSearch()
{
    CompiledPlan cp;
    const ConditionSet set = compileVariant(
        {ballcarrier("A", "31-38 41-48"), player("B", "33-39 43-49"), player("C", "21-29 51-59"),
         passLineFree("A", "B", 300), passLineFree("B", "C", 300), freeRole("C", 400),
         opponents("9 10 19 20", 0, 3)},
        &cp);
    std::uint64_t seed = 12345;
    auto rnd = [&seed](double lo, double hi) {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return lo + (hi - lo) * double(seed >> 11) * 0x1.0p-53;
    };
    int consistent = 0;
    for (int trial = 0; trial < 400; ++trial) {
        std::vector<Robot> own, opp;
        for (int i = 0; i < 8; ++i)
            own.push_back(robotAt(i, rnd(-4500, 4500), rnd(-3000, 3000)));
        for (int i = 0; i < 8; ++i)
            opp.push_back(robotAt(i, rnd(-4500, 4500), rnd(-3000, 3000)));
        const World w = worldOf(own, opp, 0);
        std::vector<int> a(cp.roles.size(), -1), b(cp.roles.size(), -1);
        const bool plain = run(set, w, a, false);
        const bool pruned = run(set, w, b, true);
        QCOMPARE(pruned, plain);
        if (!pruned)
            continue;
        ++consistent;
        // The pruned binding satisfies every condition, checked directly.
        const int A = b[cp.roleIndex(u"A")], B = b[cp.roleIndex(u"B")], C = b[cp.roleIndex(u"C")];
        QCOMPARE(A, w.ballCarrier);
        QVERIFY(A != B && B != C && A != C);
        QVERIFY(regions("33-39 43-49").contains(w.ownRegions[B]));
        QVERIFY(ConsistencyChecker::passLineFree(w, A, B, 300 * 300));
        QVERIFY(ConsistencyChecker::passLineFree(w, B, C, 300 * 300));
        QVERIFY(ConsistencyChecker::robotFree(w, C, 400 * 400));
    }
    QVERIFY2(consistent > 5, qPrintable(QString::number(consistent)));
}

// A hostile planbase: twelve roles that all fit anywhere, eleven robots.
// The search alone would try 11! orders before giving up; the matching
// check sees it at once.
void TestConsistency::moreRolesThanRobotsFailsAtOnce()
{
    std::vector<Condition> conds{ballcarrier("R0", "1-80")};
    QList<QByteArray> names;
    for (int r = 1; r < 12; ++r)
        names << "R" + QByteArray::number(r);
    for (const QByteArray &n : names)
        conds.push_back(player(n.constData(), "1-80"));
    CompiledPlan cp;
    const ConditionSet set = compileVariant(conds, &cp);
    std::vector<Robot> own;
    for (int i = 0; i < 11; ++i)
        own.push_back(robotAt(i, -4000 + 800 * i, 0));
    const World w = worldOf(own, {}, 0);
    std::vector<int> robots(cp.roles.size(), -1);
    CheckStats stats;
    QVERIFY(!run(set, w, robots, true, &stats));
    QCOMPARE(stats.nodes, 0u);
    // One role fewer fits exactly, without a single dead end.
    conds.pop_back();
    const ConditionSet fits = compileVariant(conds, &cp);
    robots.assign(cp.roles.size(), -1);
    CheckStats ok;
    QVERIFY(run(fits, w, robots, true, &ok));
    QCOMPARE(ok.nodes, 11u);
}

QTEST_GUILESS_MAIN(TestConsistency)
#include "tst_consistency.moc"
