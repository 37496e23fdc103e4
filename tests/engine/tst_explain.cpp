// SPDX-License-Identifier: GPL-3.0-or-later
// Why a plan is not applicable (docs/formats.md, "Why a plan is not applicable"): the first
// condition k such that conditions 1..k have no consistent binding, and its words.
#include "engine/applicability/explanation.h"
#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "engine/model/wrapping.h"
#include "testplans.h"

#include <QTest>

#include <QDir>

#include <set>

using namespace sc;
using namespace sc::test;

class TestExplain : public QObject
{
    Q_OBJECT
private slots:
    void failures_data();
    void failures();
    void consistentVariantHasNoCondition();
    void documentOrderAndFreeRoles();
    void notApplicableInPlanbaseOrder();
    void agreesWithBruteForce();
    void runningOnlyInASetPiece();
    void bundledSetPlays_data();
    void bundledSetPlays();
};

namespace {

Plan planOf(const char *name, std::vector<Variant> variants)
{
    return {QString::fromLatin1(name), {}, std::move(variants), {Step{{}, {goalshot("A")}}}};
}

Coach coachOf(std::vector<Plan> plans)
{
    return Coach(Planbase{QStringLiteral("test"), {}, std::nullopt, std::move(plans)});
}

Situation situationOf(std::vector<Robot> own, std::vector<Robot> opp, std::optional<int> carrier)
{
    Situation s;
    s.own = std::move(own);
    s.opponents = std::move(opp);
    s.ballCarrierId = carrier;
    return s;
}

Situation inState(Situation s, GameState state)
{
    s.gameState = state;
    return s;
}

Robot between(int id, int regionA, int regionB, double t = 0.5, double dy = 0)
{
    const Field f;
    const Vec2 p = f.regionCenter(regionA) * (1 - t) + f.regionCenter(regionB) * t;
    return robotAt(id, p.x(), p.y() + dy);
}

} // namespace

void TestExplain::failures_data()
{
    QTest::addColumn<std::vector<Condition>>("conditions");
    QTest::addColumn<Situation>("situation");
    QTest::addColumn<int>("condition");
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("text");

    const std::vector<Robot> carrierAnd37{robotIn(3, 34), robotIn(5, 37)};
    QTest::newRow("ballcarrier elsewhere")
        << std::vector<Condition>{ballcarrier("A", "23 24 33"), player("B", "37")}
        << situationOf(carrierAnd37, {}, 3) << 0 << "ballcarrier"
        << "the ball carrier is not in regions 23 24 33";
    QTest::newRow("ballcarrier one region")
        << std::vector<Condition>{ballcarrier("A", "35")} << situationOf(carrierAnd37, {}, 3) << 0
        << "ballcarrier"
        << "the ball carrier is not in region 35";
    QTest::newRow("no ball carrier")
        << std::vector<Condition>{ballcarrier("A", "34"), player("B", "37")}
        << situationOf(carrierAnd37, {}, std::nullopt) << 0 << "ballcarrier"
        << "no own robot holds the ball";
    QTest::newRow("player nowhere")
        << std::vector<Condition>{ballcarrier("A", "34"), player("B", "45 46")}
        << situationOf(carrierAnd37, {}, 3) << 1 << "player"
        << "no robot for role B in regions 45 46";
    QTest::newRow("player all-different")
        << std::vector<Condition>{ballcarrier("A", "34"), player("B", "33 34")}
        << situationOf(carrierAnd37, {}, 3) << 1 << "player"
        << "role B would need the same robot as role A";
    QTest::newRow("ballcarrier all-different")
        << std::vector<Condition>{player("B", "34"), ballcarrier("A", "34")}
        << situationOf(carrierAnd37, {}, 3) << 1 << "ballcarrier"
        << "role A would need the same robot as role B";
    QTest::newRow("pass line blocked by one")
        << std::vector<Condition>{ballcarrier("A", "34"), player("B", "37"), passLineFree("A", "B"),
                                  opponents("1-80", 0, 0)}
        << situationOf(carrierAnd37, {between(3, 34, 37, 0.5, 100)}, 3) << 2 << "passlinefree"
        << "the pass line A\u2192B is blocked by opponent 3";
    QTest::newRow("pass line blocked by two")
        << std::vector<Condition>{ballcarrier("A", "34"), player("B", "37"), passLineFree("A", "B")}
        << situationOf(carrierAnd37, {between(7, 34, 37, 0.3), between(2, 34, 37, 0.6)}, 3) << 2
        << "passlinefree"
        << "the pass line A\u2192B is blocked by opponents 2 and 7";
    // Two receivers, each line blocked by another opponent: no one opponent to name.
    QTest::newRow("pass lines blocked apart")
        << std::vector<Condition>{ballcarrier("A", "34"), player("B", "37 57"),
                                  passLineFree("A", "B")}
        << situationOf({robotIn(3, 34), robotIn(5, 37), robotIn(6, 57)},
                       {between(1, 34, 37), between(2, 34, 57)}, 3)
        << 2 << "passlinefree"
        << "the pass line A\u2192B is blocked";
    QTest::newRow("not free") << std::vector<Condition>{ballcarrier("A", "34"), player("B", "37"),
                                                        freeRole("B")}
                              << situationOf(carrierAnd37, {between(4, 37, 38, 0.3)}, 3) << 2
                              << "free"
                              << "role B is not free: opponent 4 within 500 mm";
    QTest::newRow("opponents at most")
        << std::vector<Condition>{ballcarrier("A", "34"), opponents("58-60", 0, 1)}
        << situationOf(carrierAnd37, {robotIn(1, 58), robotIn(2, 60)}, 3) << 1 << "opponents"
        << "at most 1 opponent in 58-60, 2 there";
    QTest::newRow("opponents none")
        << std::vector<Condition>{ballcarrier("A", "34"), opponents("58", 0, 0)}
        << situationOf(carrierAnd37, {robotIn(1, 58)}, 3) << 1 << "opponents"
        << "no opponent in 58, 1 there";
    QTest::newRow("opponents at least")
        << std::vector<Condition>{ballcarrier("A", "34"), opponents("58-60", 2)}
        << situationOf(carrierAnd37, {robotIn(1, 58), robotIn(2, 70)}, 3) << 1 << "opponents"
        << "at least 2 opponents in 58-60, 1 there";
    QTest::newRow("teammates at least")
        << std::vector<Condition>{ballcarrier("A", "34"), teammates("45-47", 2)}
        << situationOf({robotIn(3, 34), robotIn(5, 46)}, {}, 3) << 1 << "teammates"
        << "at least 2 teammates in 45-47, 1 there";
    QTest::newRow("teammates at most")
        << std::vector<Condition>{ballcarrier("A", "34"), teammates("34 37", 0, 1)}
        << situationOf(carrierAnd37, {}, 3) << 1 << "teammates"
        << "at most 1 teammate in 34 37, 2 there";
    QTest::newRow("gamestate in running play")
        << std::vector<Condition>{ballcarrier("A", "34"), gameState("direct-free-ours")}
        << situationOf(carrierAnd37, {}, 3) << 1 << "gamestate"
        << "the game state is running, not direct-free-ours";
    QTest::newRow("gamestate not in the list")
        << std::vector<Condition>{gameState("kickoff-ours penalty-ours"), ballcarrier("A", "34")}
        << inState(situationOf(carrierAnd37, {}, 3), GameState::KickoffTheirs) << 0 << "gamestate"
        << "the game state is kickoff-theirs, not one of kickoff-ours, penalty-ours";
    QTest::newRow("set play, ballcarrier elsewhere")
        << std::vector<Condition>{gameState("direct-free-ours"), ballcarrier("A", "35")}
        << inState(situationOf(carrierAnd37, {}, 3), GameState::DirectFreeOurs) << 1
        << "ballcarrier"
        << "the ball carrier is not in region 35";
}

void TestExplain::failures()
{
    QFETCH(std::vector<Condition>, conditions);
    QFETCH(Situation, situation);
    const Coach coach = coachOf({planOf("p", {Variant{conditions}})});
    const World world = coach.prepare(situation);
    const PlanExplanation e = explainPlan(coach, 0, world);
    QCOMPARE(e.plan, 0);
    QCOMPARE(e.variants.size(), std::size_t(1));
    QCOMPARE(e.variants[0].variant, 0);
    QTEST(e.variants[0].condition, "condition");
    QTEST(e.variants[0].kind, "kind");
    QTEST(e.variants[0].text, "text");
}

void TestExplain::consistentVariantHasNoCondition()
{
    const Coach coach = coachOf({planOf(
        "p", {Variant{{ballcarrier("A", "34"), player("B", "45")}},
              Variant{{ballcarrier("A", "34"), player("B", "37"), passLineFree("A", "B")}}})});
    const World world = coach.prepare(situationOf({robotIn(3, 34), robotIn(5, 37)}, {}, 3));
    const PlanExplanation e = explainPlan(coach, 0, world);
    QCOMPARE(e.variants.size(), std::size_t(2));
    QCOMPARE(e.variants[0].condition, 1);
    QCOMPARE(e.variants[1].variant, 1);
    QCOMPARE(e.variants[1].condition, -1);
    QVERIFY(e.variants[1].kind.isEmpty());
    QVERIFY(e.variants[1].text.isEmpty());
}

// A pass line written before the roles' Assignment conditions: its roles
// range over every own robot until the prefix binds them.
void TestExplain::documentOrderAndFreeRoles()
{
    const Coach coach = coachOf({planOf(
        "p", {Variant{{passLineFree("A", "B"), ballcarrier("A", "34"), player("B", "37")}}})});
    // The carrier has a free line to robot 6 but not to robot 5 in 37.
    const World world = coach.prepare(
        situationOf({robotIn(3, 34), robotIn(5, 37), robotIn(6, 14)}, {between(1, 34, 37)}, 3));
    const VariantExplanation e = explainPlan(coach, 0, world).variants[0];
    QCOMPARE(e.condition, 2);
    QCOMPARE(e.kind, QStringLiteral("player"));
    QCOMPARE(e.text, QStringLiteral("no robot for role B in region 37 also meets conditions 1-2"));

    // Without robot 6, no two robots have a free line: condition 1 fails alone.
    const World two =
        coach.prepare(situationOf({robotIn(3, 34), robotIn(5, 37)}, {between(1, 34, 37)}, 3));
    const VariantExplanation f = explainPlan(coach, 0, two).variants[0];
    QCOMPARE(f.condition, 0);
    QCOMPARE(f.kind, QStringLiteral("passlinefree"));
    QCOMPARE(f.text, QStringLiteral("the pass line A\u2192B is blocked by opponent 1"));

    // Robots 5 and 6 have a free line, the carrier has none: it cannot be A.
    const World blocked =
        coach.prepare(situationOf({robotIn(3, 34), robotIn(5, 37), robotIn(6, 14)},
                                  {between(1, 34, 37), between(2, 34, 14)}, 3));
    const VariantExplanation g = explainPlan(coach, 0, blocked).variants[0];
    QCOMPARE(g.condition, 1);
    QCOMPARE(g.kind, QStringLiteral("ballcarrier"));
    QCOMPARE(g.text,
             QStringLiteral("the ball carrier, robot 3, cannot be role A and meet condition 1"));
}

void TestExplain::notApplicableInPlanbaseOrder()
{
    const Coach coach =
        coachOf({planOf("far", {Variant{{ballcarrier("A", "1")}}}),
                 planOf("fits", {Variant{{ballcarrier("A", "34")}}}),
                 planOf("alone", {Variant{{ballcarrier("A", "34"), player("B", "80")}},
                                  Variant{{ballcarrier("A", "2")}}})});
    const World world = coach.prepare(situationOf({robotIn(3, 34)}, {}, 3));
    const auto applicable = coach.applicable(world);
    QCOMPARE(applicable.size(), std::size_t(1));
    const auto e = explainNotApplicable(coach, world, applicable);
    QCOMPARE(e.size(), std::size_t(2));
    QCOMPARE(e[0].plan, 0);
    QCOMPARE(e[0].variants[0].text, QStringLiteral("the ball carrier is not in region 1"));
    QCOMPARE(e[1].plan, 2);
    QCOMPARE(e[1].variants.size(), std::size_t(2));
    QCOMPARE(e[1].variants[0].text, QStringLiteral("no robot for role B in region 80"));
    QCOMPARE(e[1].variants[1].condition, 0);
}

namespace {

/// The rule of docs/formats.md, "Why a plan is not applicable" by exhaustive enumeration,
/// independent of the ConsistencyChecker: every injective map of the prefix's roles to robots.
class BruteForce
{
public:
    BruteForce(const std::vector<Condition> &conditions, const Situation &s)
        : mConditions(conditions), mSituation(s), mCarrier(s.ballCarrierIndex())
    {
    }

    int firstFailing() const
    {
        for (int k = 0; k < int(mConditions.size()); ++k)
            if (!prefixHolds(k + 1))
                return k;
        return -1;
    }

private:
    bool prefixHolds(int count) const
    {
        std::vector<QString> roles;
        for (int i = 0; i < count; ++i)
            for (const QString &r : conditionRoles(mConditions[std::size_t(i)]))
                if (std::find(roles.begin(), roles.end(), r) == roles.end())
                    roles.push_back(r);
        std::vector<int> robots(roles.size(), -1);
        return extend(roles, robots, 0, count);
    }

    bool extend(const std::vector<QString> &roles, std::vector<int> &robots, std::size_t depth,
                int count) const
    {
        if (depth == roles.size()) {
            for (int i = 0; i < count; ++i)
                if (!holds(mConditions[std::size_t(i)], roles, robots))
                    return false;
            return true;
        }
        for (int r = 0; r < int(mSituation.own.size()); ++r) {
            if (std::find(robots.begin(), robots.begin() + long(depth), r) !=
                robots.begin() + long(depth))
                continue;
            robots[depth] = r;
            if (extend(roles, robots, depth + 1, count))
                return true;
        }
        robots[depth] = -1;
        return false;
    }

    Vec2 ownAt(const std::vector<QString> &roles, const std::vector<int> &robots,
               const QString &role) const
    {
        const auto i = std::find(roles.begin(), roles.end(), role) - roles.begin();
        return mSituation.own[std::size_t(robots[std::size_t(i)])].position;
    }

    int robotOf(const std::vector<QString> &roles, const std::vector<int> &robots,
                const QString &role) const
    {
        return robots[std::size_t(std::find(roles.begin(), roles.end(), role) - roles.begin())];
    }

    int count(const CountCondition &c, const std::vector<Robot> &team) const
    {
        int n = 0;
        for (const Robot &r : team)
            n += c.regions.contains(Field().regionAt(r.position));
        return n;
    }

    bool holds(const Condition &c, const std::vector<QString> &roles,
               const std::vector<int> &robots) const
    {
        const Field f;
        if (const auto *b = std::get_if<BallCarrierCondition>(&c)) {
            const int r = robotOf(roles, robots, b->role);
            return r == mCarrier && b->regions.contains(f.regionAt(mSituation.own[r].position));
        }
        if (const auto *p = std::get_if<PlayerCondition>(&c))
            return p->regions.contains(f.regionAt(ownAt(roles, robots, p->role)));
        if (const auto *l = std::get_if<PassLineFreeCondition>(&c)) {
            const Vec2 a = ownAt(roles, robots, l->from), b = ownAt(roles, robots, l->to);
            for (const Robot &o : mSituation.opponents)
                if (squaredDistanceToSegment(o.position, a, b) <= l->clearance * l->clearance)
                    return false;
            return true;
        }
        if (const auto *fr = std::get_if<FreeCondition>(&c)) {
            const Vec2 p = ownAt(roles, robots, fr->role);
            for (const Robot &o : mSituation.opponents)
                if ((o.position - p).norm() <= fr->radius)
                    return false;
            return true;
        }
        if (const auto *o = std::get_if<OpponentsCondition>(&c))
            return o->contains(count(*o, mSituation.opponents));
        return std::get<TeammatesCondition>(c).contains(
            count(std::get<TeammatesCondition>(c), mSituation.own));
    }

    const std::vector<Condition> &mConditions;
    const Situation &mSituation;
    int mCarrier;
};

struct Random
{
    std::uint64_t state;
    SC_WRAPS_AROUND std::uint64_t next()
    {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return state >> 33;
    }
    int below(int n) { return int(next() % std::uint64_t(n)); }
    double between(double lo, double hi) { return lo + (hi - lo) * double(next() % 10000) / 1e4; }
};

/// A 3x3 block of regions, so that robots, regions and lines meet often.
constexpr int kBlock[] = {34, 35, 36, 44, 45, 46, 54, 55, 56};

RegionSet randomRegions(Random &rnd)
{
    RegionSet set;
    const int n = 1 + rnd.below(4);
    for (int i = 0; i < n; ++i)
        set.insert(kBlock[rnd.below(9)]);
    return set;
}

/// A valid variant: one ballcarrier, every Dependent role bound by an
/// Assignment somewhere in the variant, in random document order.
std::vector<Condition> randomVariant(Random &rnd)
{
    const char *names[] = {"A", "B", "C"};
    const int roles = 1 + rnd.below(3);
    std::vector<Condition> out{BallCarrierCondition{QStringLiteral("A"), randomRegions(rnd)}};
    for (int r = 1; r < roles; ++r)
        out.push_back(PlayerCondition{QString::fromLatin1(names[r]), randomRegions(rnd)});
    const int extra = rnd.below(4);
    for (int i = 0; i < extra; ++i) {
        const QString a = QString::fromLatin1(names[rnd.below(roles)]);
        const QString b = QString::fromLatin1(names[rnd.below(roles)]);
        switch (rnd.below(5)) {
        case 0:
            if (a != b)
                out.push_back(PassLineFreeCondition{a, b, 150 + 100.0 * rnd.below(3)});
            break;
        case 1:
            out.push_back(FreeCondition{a, 300 + 200.0 * rnd.below(3)});
            break;
        case 2:
            out.push_back(OpponentsCondition{{randomRegions(rnd), 0, rnd.below(3)}});
            break;
        case 3:
            out.push_back(TeammatesCondition{{randomRegions(rnd), rnd.below(3)}});
            break;
        default:
            out.push_back(PlayerCondition{a, randomRegions(rnd)});
        }
    }
    for (std::size_t i = out.size(); i > 1; --i)
        std::swap(out[i - 1], out[std::size_t(rnd.below(int(i)))]);
    return out;
}

Situation randomSituation(Random &rnd)
{
    const Field f;
    auto place = [&](int id) {
        const Vec2 c = f.regionCenter(kBlock[rnd.below(9)]);
        return robotAt(id, c.x() + rnd.between(-400, 400), c.y() + rnd.between(-330, 330));
    };
    Situation s;
    const int own = 1 + rnd.below(5);
    for (int i = 0; i < own; ++i)
        s.own.push_back(place(i));
    const int opp = rnd.below(5);
    for (int i = 0; i < opp; ++i)
        s.opponents.push_back(place(10 + i));
    if (rnd.below(10) > 0)
        s.ballCarrierId = s.own[std::size_t(rnd.below(own))].id;
    return s;
}

} // namespace

void TestExplain::agreesWithBruteForce()
{
    Random rnd{2026};
    std::set<QString> kinds;
    int consistent = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const std::vector<Condition> conditions = randomVariant(rnd);
        const Situation s = randomSituation(rnd);
        const Coach coach = coachOf({planOf("p", {Variant{conditions}})});
        const VariantExplanation e = explainPlan(coach, 0, coach.prepare(s)).variants[0];
        const int expected = BruteForce(conditions, s).firstFailing();
        QCOMPARE(e.condition, expected);
        if (expected < 0) {
            ++consistent;
            continue;
        }
        QCOMPARE(e.kind, conditionElementName(conditions[std::size_t(expected)]));
        QVERIFY(!e.text.isEmpty());
        kinds.insert(e.kind);
    }
    // The sample reaches every kind of failure and some successes.
    QCOMPARE(kinds.size(), std::size_t(6));
    QVERIFY2(consistent > 50, qPrintable(QString::number(consistent)));
}

void TestExplain::runningOnlyInASetPiece()
{
    // No condition of the variant fails: the implicit rule does, and says so.
    const Coach coach = coachOf({planOf("p", {Variant{{ballcarrier("A", "34")}}})});
    const Situation open = situationOf({robotIn(3, 34)}, {}, 3);
    QVERIFY(explainPlan(coach, 0, coach.prepare(open)).variants[0].isConsistent());
    const PlanExplanation e =
        explainPlan(coach, 0, coach.prepare(inState(open, GameState::DirectFreeOurs)));
    const VariantExplanation &v = e.variants[0];
    QVERIFY(v.runningOnly);
    QVERIFY(!v.isConsistent());
    QCOMPARE(v.condition, -1);
    QCOMPARE(v.kind, QStringLiteral("gamestate"));
    QCOMPARE(v.text, QStringLiteral("the variant has no gamestate condition, so it applies in "
                                    "running play only; the game state is direct-free-ours"));
}

void TestExplain::bundledSetPlays_data()
{
    QTest::addColumn<QString>("path");
    const QDir dir(QStringLiteral(SC_SOURCE_DIR "/planbases/situations/setplays"));
    const QStringList files = dir.entryList({QStringLiteral("*.situation.xml")});
    QVERIFY(files.size() >= 3);
    for (const QString &f : files)
        QTest::newRow(qPrintable(f)) << dir.filePath(f);
}

void TestExplain::bundledSetPlays()
{
    // Each bundled set play applies in its situation's state, and neither it
    // nor any other set play in running play; the running-play planbase has
    // nothing for a set piece.
    QFETCH(QString, path);
    const QString planbases = QStringLiteral(SC_SOURCE_DIR "/planbases/");
    const auto setPlays = readPlanbaseFile(planbases + QStringLiteral("ssl-setplays.planbase.xml"));
    const auto offense = readPlanbaseFile(planbases + QStringLiteral("ssl-offense.planbase.xml"));
    const auto read = readSituationFile(path);
    QVERIFY(setPlays.value && offense.value && read.value);
    QVERIFY(read.value->gameState != GameState::Running);
    const Coach coach(*setPlays.value);
    const auto applicable = coach.applicable(coach.prepare(*read.value));
    QCOMPARE(applicable.size(), std::size_t(1));
    QVERIFY(coach.possiblyApplicable(coach.prepare(*read.value)).size() == 1);

    const World running = coach.prepare(inState(*read.value, GameState::Running));
    QVERIFY(coach.applicable(running).empty());
    const auto why = explainNotApplicable(coach, running, {});
    QVERIFY(std::any_of(why.begin(), why.end(), [&](const PlanExplanation &e) {
        return e.plan == applicable.front().plan && e.variants[0].kind == u"gamestate" &&
               e.variants[0].condition == 0;
    }));

    const Coach open(*offense.value);
    const World world = open.prepare(*read.value);
    QVERIFY(open.possiblyApplicable(world).empty());
    for (const PlanExplanation &e : explainNotApplicable(open, world, {}))
        for (const VariantExplanation &v : e.variants)
            QVERIFY(v.runningOnly);
}

QTEST_GUILESS_MAIN(TestExplain)
#include "tst_explain.moc"
