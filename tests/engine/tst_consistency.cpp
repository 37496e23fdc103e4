// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/applicability/consistency.h"
#include "engine/selection/coach.h"
#include "testplans.h"

#include <QTest>

#include <algorithm>
#include <cmath>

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
    void adversarialPairsFailAtOnce_data();
    void adversarialPairsFailAtOnce();
    void adversarialAgreesWithBruteForce();
    void budgetBoundsTheSearch();
    void coachReportsExhaustedPlans();
    void gameStateCondition_data();
    void gameStateCondition();
    void noGameStateMeansRunningOnly();
    void lookupIndexesGameStates();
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

/// The adversarial family of sc-planbasegen --adversarial: @p roles roles,
/// 2 * roles - 5 robots on a circle in pairs with an opponent between the two
/// of each pair, a pass line between R0 and R1 and between every two
/// players. Every two roles fit; no binding does (too few pairs). With
/// @p freePair the opponent of that pair is left out, which makes room.
struct Adversarial
{
    CompiledPlan plan;
    ConditionSet set;
    World world;
};

Adversarial adversarial(int roles, int freePair = -1)
{
    std::vector<Condition> conds{ballcarrier("R0", "1-80")};
    std::vector<QByteArray> names;
    for (int r = 0; r < roles; ++r)
        names.push_back("R" + QByteArray::number(r));
    for (int r = 1; r < roles; ++r)
        conds.push_back(player(names[r].constData(), "1-80"));
    conds.push_back(passLineFree("R0", "R1", 50));
    for (int a = 1; a < roles; ++a)
        for (int b = a + 1; b < roles; ++b)
            conds.push_back(passLineFree(names[a].constData(), names[b].constData(), 50));
    Adversarial adv;
    adv.set = compileVariant(conds, &adv.plan);
    const int robots = 2 * roles - 5;
    std::vector<Robot> own, opp;
    for (int i = 0; i < robots; ++i) {
        const double a = 2 * 3.14159265358979323846 * i / robots;
        own.push_back(robotAt(i, 2500 * std::cos(a), 2500 * std::sin(a)));
    }
    for (int i = 0; i + 1 < robots; i += 2)
        if (i / 2 != freePair)
            opp.push_back(robotAt(i / 2, (own[i].position.x() + own[i + 1].position.x()) / 2,
                                  (own[i].position.y() + own[i + 1].position.y()) / 2));
    adv.world = worldOf(own, opp, 0);
    return adv;
}

/// Every map of the set's roles (R0, R1, ...: the first in the role table;
/// the step's role A is not bound by the variant) to distinct robots.
bool bruteForce(const Adversarial &adv, std::vector<int> &robotOfRole, int role = 0)
{
    const int roles = int(adv.plan.roles.size()) - 1;
    if (role == roles) {
        for (const CompiledCondition &c : adv.set.conditions)
            if (c.kind == CompiledCondition::Kind::PassLineFree &&
                !ConsistencyChecker::passLineFree(adv.world, robotOfRole[c.roleA],
                                                  robotOfRole[c.roleB], c.distance2))
                return false;
        return robotOfRole[0] == adv.world.ballCarrier;
    }
    for (int r = 0; r < int(adv.world.ownIds.size()); ++r) {
        if (std::find(robotOfRole.begin(), robotOfRole.begin() + role, r) !=
            robotOfRole.begin() + role)
            continue;
        robotOfRole[role] = r;
        if (bruteForce(adv, robotOfRole, role + 1))
            return true;
    }
    robotOfRole[role] = -1;
    return false;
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
    // The plain search has to try every ordered choice of R1..R6 first
    // (without a budget: with one it gives up early, see budgetBoundsTheSearch).
    CheckStats plain;
    QVERIFY(!ConsistencyChecker({false, 0}).check(set, w, robots, &plain));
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
    Rng rng(12345);
    auto rnd = [&rng](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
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

    // Four roles pairwise joined by pass lines: the clique bound is at work.
    CompiledPlan cq;
    const ConditionSet clique = compileVariant(
        {ballcarrier("A", "1-80"), player("B", "1-80"), player("C", "1-80"), player("D", "1-80"),
         passLineFree("A", "B", 250), passLineFree("A", "C", 250), passLineFree("A", "D", 250),
         passLineFree("B", "C", 250), passLineFree("B", "D", 250), passLineFree("C", "D", 250)},
        &cq);
    int cliqueConsistent = 0;
    for (int trial = 0; trial < 400; ++trial) {
        std::vector<Robot> own, opp;
        for (int i = 0; i < 7; ++i)
            own.push_back(robotAt(i, rnd(-2500, 2500), rnd(-2000, 2000)));
        for (int i = 0; i < 10; ++i)
            opp.push_back(robotAt(i, rnd(-2500, 2500), rnd(-2000, 2000)));
        const World w = worldOf(own, opp, 0);
        std::vector<int> a(cq.roles.size(), -1), b(cq.roles.size(), -1);
        const bool plain = run(clique, w, a, false);
        QCOMPARE(run(clique, w, b, true), plain);
        cliqueConsistent += plain;
        if (plain)
            for (const CompiledCondition &c : clique.conditions)
                if (c.kind == CompiledCondition::Kind::PassLineFree)
                    QVERIFY(
                        ConsistencyChecker::passLineFree(w, b[c.roleA], b[c.roleB], c.distance2));
    }
    QVERIFY2(cliqueConsistent > 5 && cliqueConsistent < 395,
             qPrintable(QString::number(cliqueConsistent)));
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

void TestConsistency::adversarialPairsFailAtOnce_data()
{
    QTest::addColumn<int>("roles");
    QTest::newRow("8 roles, 11 robots") << 8;
    QTest::newRow("10 roles, 15 robots") << 10;
    QTest::newRow("12 roles, 19 robots") << 12;
}

// Pass lines blocked only inside pairs of robots: arc consistency and the
// matching see nothing; the clique bound proves it before any assignment.
// (The search of the issue took 18,835 nodes for 8 roles, 4.2 million for
// 10 and did not finish for 12.)
void TestConsistency::adversarialPairsFailAtOnce()
{
    QFETCH(int, roles);
    const Adversarial adv = adversarial(roles);
    QCOMPARE(int(adv.world.ownIds.size()), 2 * roles - 5);
    std::vector<int> robots(adv.plan.roles.size(), -1);
    CheckStats stats;
    QVERIFY(!ConsistencyChecker({true, 0}).check(adv.set, adv.world, robots, &stats));
    QCOMPARE(stats.nodes, 0u);
    QCOMPARE(stats.budgetExhausted, 0u);
    // Any two of the players do fit: the pair-wise view sees no problem.
    // Robots 2 and 3 are a pair: blocked; 1 and 2, or 3 and 4, are not.
    QVERIFY(!ConsistencyChecker::passLineFree(adv.world, 2, 3, 50 * 50));
    QVERIFY(ConsistencyChecker::passLineFree(adv.world, 1, 2, 50 * 50));
    QVERIFY(ConsistencyChecker::passLineFree(adv.world, 3, 4, 50 * 50));
    // With the default budget the check also ends proven, not given up.
    CheckStats bounded;
    QVERIFY(!ConsistencyChecker().check(adv.set, adv.world, robots, &bounded));
    QCOMPARE(bounded.budgetExhausted, 0u);
}

// Small members of the family, with and without room: the pruned check, the
// plain one and a brute-force enumeration agree, and bindings hold.
void TestConsistency::adversarialAgreesWithBruteForce()
{
    for (int roles : {5, 6}) {
        for (int freePair = -1; freePair < roles - 3; ++freePair) {
            const Adversarial adv = adversarial(roles, freePair);
            std::vector<int> brute(adv.plan.roles.size(), -1);
            const bool exists = bruteForce(adv, brute);
            std::vector<int> pruned(adv.plan.roles.size(), -1), plain(pruned);
            QCOMPARE(ConsistencyChecker({true, 0}).check(adv.set, adv.world, pruned), exists);
            QCOMPARE(ConsistencyChecker({false, 0}).check(adv.set, adv.world, plain), exists);
            // Robot 0 carries the ball and robot 1 may not be R1: freeing any
            // other pair gives the players one group more, which is enough.
            QCOMPARE(exists, freePair >= 1);
            if (!exists)
                continue;
            QCOMPARE(pruned[0], adv.world.ballCarrier);
            for (const CompiledCondition &c : adv.set.conditions)
                if (c.kind == CompiledCondition::Kind::PassLineFree)
                    QVERIFY(ConsistencyChecker::passLineFree(adv.world, pruned[c.roleA],
                                                             pruned[c.roleB], c.distance2));
        }
    }
}

// A budget ends a search that would go on: the plain search of the
// adversarial family stops after the budget's nodes and says so.
void TestConsistency::budgetBoundsTheSearch()
{
    const Adversarial adv = adversarial(8);
    std::vector<int> robots(adv.plan.roles.size(), -1);
    CheckStats unbounded;
    QVERIFY(!ConsistencyChecker({false, 0}).check(adv.set, adv.world, robots, &unbounded));
    QVERIFY2(unbounded.nodes > 5000, qPrintable(QString::number(unbounded.nodes)));
    QCOMPARE(unbounded.budgetExhausted, 0u);
    CheckStats bounded;
    QVERIFY(!ConsistencyChecker({false, 1000}).check(adv.set, adv.world, robots, &bounded));
    QCOMPARE(bounded.budgetExhausted, 1u);
    QVERIFY2(bounded.nodes <= 1000, qPrintable(QString::number(bounded.nodes)));
    QVERIFY(std::all_of(robots.begin(), robots.end(), [](int r) { return r < 0; }));
    // checkBounded shares one budget between calls and says how it ended.
    std::uint64_t budget = 10;
    QCOMPARE(ConsistencyChecker({false, 10}).checkBounded(adv.set, adv.world, robots, budget),
             CheckResult::BudgetExhausted);
    QCOMPARE(budget, 0u);
    // A small binding costs little: Fig. 3 fits in a budget of 5 nodes.
    const ConditionSet fig3 =
        compileVariant({ballcarrier("C", "50"), player("one", "1 2"), player("two", "1")});
    const World w = worldOf({robotIn(7, 1), robotIn(8, 2), robotIn(9, 50)}, {}, 9);
    std::vector<int> fig3Robots(3, -1);
    QVERIFY(ConsistencyChecker({true, 5}).check(fig3, w, fig3Robots));
}

// The Coach gives each plan one budget per cycle: a plan that runs out is
// not applicable for this cycle and is listed; the others are unaffected.
void TestConsistency::coachReportsExhaustedPlans()
{
    Planbase pb;
    Plan easy{QStringLiteral("easy"),
              {},
              {Variant{{ballcarrier("A", "1-80")}}},
              {Step{{}, {goalshot("A")}}}};
    std::vector<Condition> conds{ballcarrier("R0", "1-80")};
    for (int r = 1; r < 8; ++r)
        conds.push_back(player(("R" + QByteArray::number(r)).constData(), "1-80"));
    conds.push_back(passLineFree("R0", "R1", 50));
    for (int a = 1; a < 8; ++a)
        for (int b = a + 1; b < 8; ++b)
            conds.push_back(passLineFree(("R" + QByteArray::number(a)).constData(),
                                         ("R" + QByteArray::number(b)).constData(), 50));
    Plan hard{
        QStringLiteral("hard"), {}, {Variant{conds}, Variant{conds}}, {Step{{}, {goalshot("R0")}}}};
    pb.plans = {easy, hard, easy};
    pb.plans[2].name = QStringLiteral("easy-too");
    const World w = adversarial(8).world;
    CheckStats stats;
    const auto plain = Coach(pb, {false, 500}).applicable(w, &stats);
    QCOMPARE(plain.size(), std::size_t(2));
    QCOMPARE(plain[0].plan, 0);
    QCOMPARE(plain[1].plan, 2);
    QCOMPARE(stats.budgetExhausted, 1u); // once for the plan, not per variant
    QCOMPARE(stats.exhaustedPlans, std::vector<int>{1});
    QVERIFY2(stats.nodes <= 500, qPrintable(QString::number(stats.nodes)));
    // The default check proves it, within the default budget.
    CheckStats pruned;
    QCOMPARE(Coach(pb).applicable(w, &pruned).size(), std::size_t(2));
    QVERIFY(pruned.exhaustedPlans.empty());
}

void TestConsistency::gameStateCondition_data()
{
    QTest::addColumn<QString>("states");
    QTest::addColumn<int>("state");
    QTest::addColumn<bool>("holds");
    QTest::newRow("its state") << "direct-free-ours" << int(GameState::DirectFreeOurs) << true;
    QTest::newRow("running play") << "direct-free-ours" << int(GameState::Running) << false;
    QTest::newRow("their free kick")
        << "direct-free-ours" << int(GameState::DirectFreeTheirs) << false;
    QTest::newRow("one of a list")
        << "kickoff-ours indirect-free-ours" << int(GameState::IndirectFreeOurs) << true;
    QTest::newRow("running named") << "running penalty-ours" << int(GameState::Running) << true;
}

void TestConsistency::gameStateCondition()
{
    // An Independent condition: it holds or not whatever the binding, in
    // both searches, wherever it stands in the variant.
    QFETCH(QString, states);
    QFETCH(int, state);
    QFETCH(bool, holds);
    const Condition g = GameStateCondition{*GameStates::parse(states)};
    World w = worldOf({robotIn(0, 38), robotIn(1, 49)}, {}, 0);
    w.gameState = GameState(state);
    for (const auto &conditions :
         {std::vector<Condition>{g, ballcarrier("A", "38"), player("B", "49")},
          std::vector<Condition>{ballcarrier("A", "38"), player("B", "49"), g}}) {
        CompiledPlan cp;
        const ConditionSet set = compileVariant(conditions, &cp);
        QVERIFY(!set.runningOnly);
        QCOMPARE(set.conditions.back().kind, CompiledCondition::Kind::GameState);
        for (bool prune : {false, true}) {
            std::vector<int> robots(cp.roles.size(), -1);
            QCOMPARE(run(set, w, robots, prune), holds);
        }
    }
}

void TestConsistency::noGameStateMeansRunningOnly()
{
    // Every plan written before set plays: it applies in running play, as
    // it always did, and in no set piece.
    CompiledPlan cp;
    const ConditionSet set = compileVariant({ballcarrier("A", "38")}, &cp);
    QVERIFY(set.runningOnly);
    QCOMPARE(cp.gameStates, GameStates::running());
    World w = worldOf({robotIn(0, 38)}, {}, 0);
    for (int s = 0; s < kGameStateCount; ++s) {
        w.gameState = GameState(s);
        for (bool prune : {false, true}) {
            std::vector<int> robots(cp.roles.size(), -1);
            QCOMPARE(run(set, w, robots, prune), s == int(GameState::Running));
        }
    }
    // Steps follow the play whatever the state.
    QVERIFY(!cp.steps.front().runningOnly);
}

void TestConsistency::lookupIndexesGameStates()
{
    // The ball carrier's region finds set plays as it finds the others, and
    // the game state keeps the plans of other states out of the lookup.
    Planbase pb;
    pb.plans = {Plan{QStringLiteral("open"),
                     {},
                     {Variant{{ballcarrier("A", "38")}}},
                     {Step{{}, {goalshot("A")}}}},
                Plan{QStringLiteral("free-kick"),
                     {},
                     {Variant{{gameState("direct-free-ours"), ballcarrier("A", "38 39")}}},
                     {Step{{}, {goalshot("A")}}}},
                Plan{QStringLiteral("both"),
                     {},
                     {Variant{{ballcarrier("A", "38")}},
                      Variant{{ballcarrier("A", "38"), gameState("kickoff-ours")}}},
                     {Step{{}, {goalshot("A")}}}}};
    const Coach coach(pb);
    World w = worldOf({robotIn(0, 38)}, {}, 0);
    QCOMPARE(coach.possiblyApplicable(w), (std::vector<int>{0, 2}));
    QCOMPARE(coach.applicable(w).size(), std::size_t(2));
    w.gameState = GameState::DirectFreeOurs;
    QCOMPARE(coach.possiblyApplicable(w), std::vector<int>{1});
    QCOMPARE(coach.applicable(w).front().plan, 1);
    w.gameState = GameState::KickoffOurs;
    QCOMPARE(coach.possiblyApplicable(w), std::vector<int>{2});
    const auto kickoff = coach.applicable(w);
    QCOMPARE(kickoff.size(), std::size_t(1));
    QCOMPARE(kickoff.front().variant, 1);
    w.gameState = GameState::PenaltyOurs;
    QVERIFY(coach.possiblyApplicable(w).empty());
}

QTEST_GUILESS_MAIN(TestConsistency)
#include "tst_consistency.moc"
