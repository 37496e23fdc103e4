// SPDX-License-Identifier: GPL-3.0-or-later
// Properties of the engine on random planbases, situations and outcome
// sequences, checked against an independent brute-force reading of
// docs/formats.md ("2. Planbase", "5. Assessment and learning"): what the Coach calls applicable is
// possibly applicable, consistent and the first consistent variant; every binding satisfies its
// variant; the pruned and the plain search agree with the brute force; probabilities sum to 1;
// documents survive write -> read -> write byte for byte; learning never takes a count back.
#include "engine/io/memoryio.h"
#include "engine/io/planbasereader.h"
#include "engine/io/planbasevalidator.h"
#include "engine/io/planbasewriter.h"
#include "engine/io/situationio.h"
#include "engine/selection/coach.h"
#include "testplans.h"

#include <QTest>

#include <algorithm>
#include <numeric>

using namespace sc;

class TestProperties : public QObject
{
    Q_OBJECT
private slots:
    void applicableIsConsistentAndFirst();
    void bindingsSatisfyTheirVariant();
    void probabilitiesSumToOne();
    void documentsRoundTripByteForByte();
    void learningNeverDecreasesACount();
};

namespace {

constexpr int kWorlds = 400;

int pick(Rng &rng, int lo, int hi) // inclusive
{
    return lo + int(rng.next() % std::uint64_t(hi - lo + 1));
}

double uniformIn(Rng &rng, double lo, double hi)
{
    return lo + (hi - lo) * rng.uniform();
}

/// A block of rows x columns of regions, or now and then the whole field.
RegionSet randomRegions(Rng &rng)
{
    if (pick(rng, 0, 9) == 0)
        return RegionSet::all();
    const int rows = pick(rng, 1, 4), cols = pick(rng, 1, 5);
    const int row = pick(rng, 0, kRows - rows), col = pick(rng, 0, kColumns - cols);
    RegionSet s;
    for (int r = row; r < row + rows; ++r)
        for (int c = col; c < col + cols; ++c)
            s.insert(r * kColumns + c + 1);
    return s;
}

/// Robots spread over the field, crowded enough that pass lines and free
/// radii both hold and fail; the ball at an own robot most of the time.
Situation randomSituation(Rng &rng)
{
    const Field f;
    Situation s;
    const int own = pick(rng, 1, 7), opponents = pick(rng, 0, 8);
    auto place = [&](int id) {
        return Robot{id,
                     Vec2(uniformIn(rng, -f.length / 2, f.length / 2),
                          uniformIn(rng, -f.width / 2, f.width / 2)),
                     0};
    };
    for (int i = 0; i < own; ++i)
        s.own.push_back(place(i + 1));
    for (int i = 0; i < opponents; ++i)
        s.opponents.push_back(place(i + 1));
    if (pick(rng, 0, 5) != 0)
        s.ball = s.own[std::size_t(pick(rng, 0, own - 1))].position + Vec2(40, -30);
    return s;
}

/// A variant with a ball carrier A, up to three players and a few
/// Dependent and Independent conditions on the roles it binds. Half of the
/// ball carrier blocks hold @p carrierRegion so that plans get past the lookup.
Variant randomVariant(Rng &rng, int carrierRegion, int players)
{
    static const char *names[] = {"A", "B", "C", "D"};
    Variant v;
    RegionSet carrier = randomRegions(rng);
    if (carrierRegion > 0 && pick(rng, 0, 1))
        carrier.insert(carrierRegion);
    v.conditions.push_back(BallCarrierCondition{QStringLiteral("A"), carrier});
    for (int p = 1; p <= players; ++p)
        v.conditions.push_back(PlayerCondition{QString::fromLatin1(names[p]), randomRegions(rng)});
    const int extra = pick(rng, 0, 4);
    for (int i = 0; i < extra; ++i) {
        const QString a = QString::fromLatin1(names[pick(rng, 0, players)]);
        const QString b = QString::fromLatin1(names[pick(rng, 0, players)]);
        switch (pick(rng, 0, 3)) {
        case 0:
            if (a != b)
                v.conditions.push_back(PassLineFreeCondition{a, b, double(pick(rng, 50, 900))});
            break;
        case 1:
            v.conditions.push_back(FreeCondition{a, double(pick(rng, 100, 1500))});
            break;
        case 2:
            v.conditions.push_back(OpponentsCondition{{randomRegions(rng), 0, pick(rng, 0, 3)}});
            break;
        default:
            v.conditions.push_back(TeammatesCondition{{randomRegions(rng), pick(rng, 0, 2), -1}});
        }
    }
    // Shuffle: the engine orders by class itself, the brute force needs no order.
    for (std::size_t i = v.conditions.size(); i > 1; --i)
        std::swap(v.conditions[i - 1], v.conditions[rng.next() % i]);
    return v;
}

Planbase randomPlanbase(Rng &rng, int carrierRegion)
{
    Planbase pb;
    pb.name = QStringLiteral("random");
    const int plans = pick(rng, 1, 6);
    for (int p = 0; p < plans; ++p) {
        Plan plan;
        plan.name = QStringLiteral("plan-%1").arg(p + 1);
        const int players = pick(rng, 0, 3);
        const int variants = pick(rng, 1, 3);
        for (int v = 0; v < variants; ++v)
            plan.variants.push_back(randomVariant(rng, carrierRegion, players));
        if (players > 0 && pick(rng, 0, 1)) {
            plan.steps.push_back({{}, {PassAction{QStringLiteral("A"), QStringLiteral("B")}}});
            plan.steps.push_back({{BallCarrierCondition{QStringLiteral("B"), randomRegions(rng)}},
                                  {GoalshotAction{QStringLiteral("B")}}});
        } else {
            plan.steps.push_back(
                {{}, {DribbleAction{QStringLiteral("A"), pick(rng, 1, kRegionCount)}}});
            plan.steps.push_back({{BallCarrierCondition{QStringLiteral("A"), randomRegions(rng)}},
                                  {GoalshotAction{QStringLiteral("A")}}});
        }
        pb.plans.push_back(plan);
    }
    return pb;
}

// --- docs/formats.md read literally, with no search cleverness at all. ---

double distance2ToSegment(const Vec2 &p, const Vec2 &a, const Vec2 &b)
{
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).squaredNorm();
}

int countIn(const std::vector<int> &regions, const RegionSet &set)
{
    return int(
        std::count_if(regions.begin(), regions.end(), [&](int r) { return set.contains(r); }));
}

/// Whether @p c holds when each role stands on robot robotOf(role).
template <typename RobotOf> bool holds(const Condition &c, const World &w, RobotOf robotOf)
{
    auto clear = [&](const Vec2 &a, const Vec2 &b, double d) {
        return std::all_of(w.opponentPositions.begin(), w.opponentPositions.end(),
                           [&](const Vec2 &o) { return distance2ToSegment(o, a, b) > d * d; });
    };
    if (auto *bc = std::get_if<BallCarrierCondition>(&c)) {
        const int r = robotOf(bc->role);
        return r >= 0 && r == w.ballCarrier && bc->regions.contains(w.ownRegions[r]);
    }
    if (auto *p = std::get_if<PlayerCondition>(&c)) {
        const int r = robotOf(p->role);
        return r >= 0 && p->regions.contains(w.ownRegions[r]);
    }
    if (auto *pl = std::get_if<PassLineFreeCondition>(&c))
        return clear(w.ownPositions[robotOf(pl->from)], w.ownPositions[robotOf(pl->to)],
                     pl->clearance);
    if (auto *f = std::get_if<FreeCondition>(&c)) {
        const Vec2 &p = w.ownPositions[robotOf(f->role)];
        return clear(p, p, f->radius);
    }
    if (auto *o = std::get_if<OpponentsCondition>(&c))
        return o->contains(countIn(w.opponentRegions, o->regions));
    const auto &t = std::get<TeammatesCondition>(c);
    return t.contains(countIn(w.ownRegions, t.regions));
}

/// Every injective role -> robot map, tried one by one: is there one that
/// satisfies all of the variant's conditions?
bool bruteForceConsistent(const Variant &v, const World &w)
{
    std::vector<QString> roles;
    for (const Condition &c : v.conditions) {
        const QString r = assignedRole(c);
        if (!r.isEmpty() && std::find(roles.begin(), roles.end(), r) == roles.end())
            roles.push_back(r);
    }
    const int n = int(w.ownIds.size());
    if (int(roles.size()) > n)
        return false;
    std::vector<int> robots(static_cast<std::size_t>(n));
    std::iota(robots.begin(), robots.end(), 0);
    // All k-permutations of n: permute all, take the first k, skip repeats by
    // reversing the tail (the standard trick for next k-permutation).
    const std::size_t k = roles.size();
    do {
        auto robotOf = [&](const QString &role) {
            const auto it = std::find(roles.begin(), roles.end(), role);
            return robots[std::size_t(it - roles.begin())];
        };
        if (std::all_of(v.conditions.begin(), v.conditions.end(),
                        [&](const Condition &c) { return holds(c, w, robotOf); }))
            return true;
        std::reverse(robots.begin() + std::ptrdiff_t(k), robots.end());
    } while (std::next_permutation(robots.begin(), robots.end()));
    return false;
}

int firstConsistentVariant(const Plan &plan, const World &w)
{
    for (std::size_t v = 0; v < plan.variants.size(); ++v)
        if (bruteForceConsistent(plan.variants[v], w))
            return int(v);
    return -1;
}

struct Trial
{
    Planbase planbase;
    Situation situation;
};

/// The random worlds every property runs on; all of them valid documents.
std::vector<Trial> trials(std::uint64_t seed)
{
    Rng rng(seed);
    std::vector<Trial> out;
    const Field f;
    while (int(out.size()) < kWorlds) {
        Trial t;
        t.situation = randomSituation(rng);
        const int carrier = t.situation.ballCarrierIndex();
        const int region =
            carrier >= 0 ? f.regionAt(t.situation.own[std::size_t(carrier)].position) : 0;
        t.planbase = randomPlanbase(rng, region);
        if (validatePlanbase(t.planbase).empty())
            out.push_back(std::move(t));
    }
    return out;
}

CheckOptions unbounded(bool prune)
{
    CheckOptions o;
    o.prune = prune;
    o.nodeBudget = 0;
    return o;
}

} // namespace

void TestProperties::applicableIsConsistentAndFirst()
{
    int applicableSeen = 0, refutedSeen = 0;
    for (const Trial &t : trials(1)) {
        const Coach pruned(t.planbase, unbounded(true));
        const Coach plain(t.planbase, unbounded(false));
        const Coach bounded(t.planbase);
        const World w = pruned.prepare(t.situation);
        const std::vector<int> &possible = pruned.possiblyApplicable(w);
        const auto a = pruned.applicable(w), b = plain.applicable(w);
        CheckStats stats;
        const auto c = bounded.applicable(w, &stats);
        QCOMPARE(stats.exhaustedPlans.size(), std::size_t(0)); // small worlds never run out
        std::vector<ApplicablePlan> expected;
        for (int p = 0; p < int(t.planbase.plans.size()); ++p)
            if (const int v = firstConsistentVariant(t.planbase.plans[std::size_t(p)], w); v >= 0)
                expected.push_back({p, v, {}, nullptr});
        for (const auto *got : {&a, &b, &c}) {
            QCOMPARE(got->size(), expected.size());
            for (std::size_t i = 0; i < expected.size(); ++i) {
                QCOMPARE((*got)[i].plan, expected[i].plan);
                QCOMPARE((*got)[i].variant, expected[i].variant);
                QVERIFY(std::binary_search(possible.begin(), possible.end(), (*got)[i].plan));
            }
        }
        applicableSeen += int(expected.size());
        refutedSeen += int(possible.size() - expected.size());
    }
    // The generator must produce both outcomes often, or the property says little.
    QVERIFY2(applicableSeen > 100 && refutedSeen > 100,
             qPrintable(
                 QStringLiteral("%1 applicable, %2 refuted").arg(applicableSeen).arg(refutedSeen)));
}

void TestProperties::bindingsSatisfyTheirVariant()
{
    int bindings = 0;
    for (const Trial &t : trials(2)) {
        for (const bool prune : {true, false}) {
            const Coach coach(t.planbase, unbounded(prune));
            const World w = coach.prepare(t.situation);
            for (const ApplicablePlan &ap : coach.applicable(w)) {
                const CompiledPlan &cp = coach.compiled(ap.plan);
                auto robotOf = [&](const QString &role) {
                    return ap.robotOfRole[std::size_t(cp.roleIndex(role))];
                };
                const Variant &v =
                    t.planbase.plans[std::size_t(ap.plan)].variants[std::size_t(ap.variant)];
                std::vector<int> used;
                for (const Condition &c : v.conditions) {
                    QVERIFY(holds(c, w, robotOf));
                    if (const QString r = assignedRole(c); !r.isEmpty())
                        used.push_back(robotOf(r));
                }
                std::sort(used.begin(), used.end());
                used.erase(std::unique(used.begin(), used.end()), used.end());
                std::vector<QString> roles;
                for (const Condition &c : v.conditions)
                    if (const QString r = assignedRole(c); !r.isEmpty())
                        roles.push_back(r);
                std::sort(roles.begin(), roles.end());
                roles.erase(std::unique(roles.begin(), roles.end()), roles.end());
                QCOMPARE(used.size(), roles.size()); // all different
                ++bindings;
            }
        }
    }
    QVERIFY(bindings > 100);
}

void TestProperties::probabilitiesSumToOne()
{
    Rng rng(3);
    int nonEmpty = 0;
    for (const Trial &t : trials(3)) {
        Coach coach(t.planbase);
        coach.setFactors({uniformIn(rng, 0.1, 4), uniformIn(rng, 0.1, 4)});
        for (int i = pick(rng, 0, 20); i > 0; --i)
            coach.learn(pick(rng, 0, int(t.planbase.plans.size()) - 1),
                        pick(rng, 0, 1) ? Outcome::success() : Outcome::failed(1, 1));
        const auto assessed = coach.assess(coach.applicable(coach.prepare(t.situation)));
        double sum = 0;
        for (const PlanAssessment &pa : assessed) {
            QVERIFY(pa.score > 0);
            QVERIFY(pa.probability > 0 && pa.probability <= 1);
            sum += pa.probability;
        }
        if (!assessed.empty()) {
            QVERIFY(qAbs(sum - 1) < 1e-12);
            ++nonEmpty;
            // Every u in [0, 1) lands in exactly one plan's interval.
            for (const double u : {0.0, rng.uniform(), 1 - 1e-16})
                QVERIFY(Coach::drawAt(assessed, u) >= 0);
        }
    }
    QVERIFY(nonEmpty > 50);
}

void TestProperties::documentsRoundTripByteForByte()
{
    Rng rng(4);
    for (const Trial &t : trials(4)) {
        const QByteArray pb = writePlanbase(t.planbase);
        const PlanbaseReadResult readPb = readPlanbase(pb, QStringLiteral("random.planbase.xml"));
        QVERIFY2(readPb.value,
                 qPrintable(readPb.diagnostics.empty() ? QString()
                                                       : readPb.diagnostics.front().toString()));
        QCOMPARE(*readPb.value, t.planbase);
        QCOMPARE(writePlanbase(*readPb.value), pb);

        const QByteArray s = writeSituation(t.situation);
        const SituationReadResult readS = readSituation(s, QStringLiteral("random.situation.xml"));
        QVERIFY(readS.value);
        QCOMPARE(writeSituation(*readS.value), s);

        Coach coach(t.planbase);
        for (int i = pick(rng, 0, 30); i > 0; --i)
            coach.learn(pick(rng, 0, int(t.planbase.plans.size()) - 1),
                        pick(rng, 0, 1) ? Outcome::success() : Outcome::aborted(1));
        const QByteArray m = writeMemory(coach.memory());
        const MemoryReadResult readM = readMemory(m, QStringLiteral("random.memory.xml"));
        QVERIFY(readM.value);
        QCOMPARE(*readM.value, coach.memory());
        QCOMPARE(writeMemory(*readM.value), m);
    }
}

void TestProperties::learningNeverDecreasesACount()
{
    Rng rng(5);
    int grew = 0;
    for (const Trial &t : trials(5)) {
        Coach coach(t.planbase);
        for (int i = 0; i < 25; ++i) {
            const int plan = pick(rng, 0, int(t.planbase.plans.size()) - 1);
            const int steps = int(t.planbase.plans[std::size_t(plan)].steps.size());
            Outcome outcome;
            switch (pick(rng, 0, 3)) {
            case 0:
                outcome = Outcome::success();
                break;
            case 1:
                outcome = Outcome::goalOpportunity(pick(rng, 0, steps));
                break;
            case 2:
                outcome = Outcome::failed(pick(rng, 1, steps), 1);
                break;
            default:
                outcome = Outcome::aborted(pick(rng, 1, steps));
            }
            QVERIFY(outcome.problemWith(t.planbase.plans[std::size_t(plan)]).isEmpty());
            const CoachMemory before = coach.memory();
            coach.learn(plan, outcome);
            qint64 total = 0, totalBefore = 0;
            for (auto e = coach.memory().tables().begin(); e != coach.memory().tables().end(); ++e)
                for (auto k = e->begin(); k != e->end(); ++k) {
                    const Record old = before.record(e.key(), k.key());
                    QVERIFY(k->success >= old.success && k->failure >= old.failure);
                    total += k->success + k->failure;
                    totalBefore += old.success + old.failure;
                }
            grew += total > totalBefore;
        }
    }
    QVERIFY(grew > kWorlds);
}

QTEST_GUILESS_MAIN(TestProperties)
#include "tst_properties.moc"
