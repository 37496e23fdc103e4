// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/execution/simulator.h"
#include "testplans.h"

#include <QTest>

using namespace sc;
using namespace sc::test;

class TestSimulator : public QObject
{
    Q_OBJECT
private slots:
    void ruleMatching();
    void trueProbabilities();
    void positionsFollowTheActions();
    void policies();
    void commitIsTheCoachToldTheHorizon();
    void seededRunsRepeat();
    void noApplicablePlan();
    void outcomesFromASource();
    void progressAndCancel();
    void outcomesAndCurve();
    void windowsOfTheEpisodesAsked();
    void planProbabilityFromTheTimeline();
};

namespace {

OpponentProfile profile()
{
    OpponentProfile p;
    p.name = QStringLiteral("test");
    p.rules = {{ActionKind::Pass, RegionSet::parse(u"37-39"), 0.2},
               {ActionKind::Pass, std::nullopt, 0.9},
               {ActionKind::Dribble, std::nullopt, 0.8}};
    // No goalshot rule: 0.5.
    return p;
}

Situation fig5Situation()
{
    Situation s;
    s.own = {robotIn(1, 35), robotIn(2, 38), robotIn(3, 61)};
    s.ballCarrierId = 1;
    return s;
}

} // namespace

void TestSimulator::ruleMatching()
{
    const OpponentProfile p = profile();
    QCOMPARE(p.successFor(ActionKind::Pass, 38), 0.2); // first matching rule wins
    QCOMPARE(p.successFor(ActionKind::Pass, 12), 0.9);
    QCOMPARE(p.successFor(ActionKind::Goalshot, 38), 0.5); // no rule
    QCOMPARE(p.successFor(ActionKind::Move, 38), 1.0);
}

void TestSimulator::trueProbabilities()
{
    Coach coach(paperFig5());
    const Simulator sim(coach, fig5Situation(), profile());
    QCOMPARE(sim.applicable().size(), std::size_t(2));
    // A: dribble 0.8, pass to B standing in 38 -> 0.2, goalshot 0.5.
    QCOMPARE(sim.trueProbability(0), 0.8 * 0.2 * 0.5);
    // B: pass 0.2, goalshot 0.5.
    QCOMPARE(sim.trueProbability(1), 0.2 * 0.5);
}

void TestSimulator::positionsFollowTheActions()
{
    // B moves out of the marked zone to 47 before the pass: the pass is then
    // played into 47 (0.9), and the shot comes from there.
    Planbase pb;
    pb.plans.push_back({QStringLiteral("move-then-pass"),
                        {},
                        {Variant{{ballcarrier("A", "35"), player("B", "38")}}},
                        {Step{{}, {move("B", 47), pass("A", "B")}},
                         Step{{ballcarrier("B", "47")}, {goalshot("B")}}}});
    Coach coach(pb);
    OpponentProfile p = profile();
    p.rules.push_back({ActionKind::Goalshot, RegionSet::parse(u"47"), 0.7});
    const Simulator sim(coach, fig5Situation(), p);
    QCOMPARE(sim.trueProbability(0), 0.9 * 0.7);
}

void TestSimulator::policies()
{
    for (SimulationPolicy policy : {SimulationPolicy::Coach, SimulationPolicy::Uniform,
                                    SimulationPolicy::Weights, SimulationPolicy::Oracle}) {
        Coach coach(paperFig5());
        Simulator sim(coach, fig5Situation(), profile());
        const SimulationReport r = sim.run(policy, 4000, 11);
        QCOMPARE(r.episodes, 4000);
        QCOMPARE(r.windows.size(), std::size_t(5));
        QCOMPARE(r.oracleRate, 0.1);
        QCOMPARE(r.plans[0].chosen + r.plans[1].chosen, 4000);
        if (policy == SimulationPolicy::Oracle) {
            QCOMPARE(r.plans[1].chosen, 4000); // B is the better plan
            QVERIFY(qAbs(r.successRate() - 0.1) < 0.02);
        }
        if (policy == SimulationPolicy::Uniform)
            QVERIFY(qAbs(r.plans[0].chosen - 2000) < 200);
        // Only the coach policy learns, and it learns into the coach memory.
        QCOMPARE(!coach.memory().isEmpty(), policy == SimulationPolicy::Coach);
        if (policy == SimulationPolicy::Coach) {
            const Record standardB =
                coach.memory().record(QStringLiteral("standard"), QStringLiteral("B"));
            QCOMPARE(standardB.success + standardB.failure, qint64(r.plans[1].chosen));
            QCOMPARE(standardB.success, qint64(r.plans[1].successes));
        }
    }
}

void TestSimulator::commitIsTheCoachToldTheHorizon()
{
    CoachOptions thompson;
    thompson.selection = SelectionRule::Thompson;
    QCOMPARE(parsePolicy(u"commit"), SimulationPolicy::Commit);
    QCOMPARE(policyName(SimulationPolicy::Commit), QStringLiteral("commit"));
    // Until the last kCommitEpisodes episodes commit is the coach policy,
    // draw for draw.
    Coach a(paperFig5()), b(paperFig5());
    a.setOptions(thompson);
    b.setOptions(thompson);
    Simulator coachSim(a, fig5Situation(), profile()), commitSim(b, fig5Situation(), profile());
    coachSim.setRecordChosen(true);
    commitSim.setRecordChosen(true);
    const SimulationReport coach = coachSim.run(SimulationPolicy::Coach, 300, 5);
    const SimulationReport commit = commitSim.run(SimulationPolicy::Commit, 300, 5);
    const auto head = [](const auto &v) {
        return std::vector(v.begin(), v.end() - kCommitEpisodes);
    };
    QCOMPARE(head(commit.outcomes), head(coach.outcomes));
    QCOMPARE(head(commit.chosenProbabilities), head(coach.chosenProbabilities));
    QVERIFY(commit.chosenProbabilities != coach.chosenProbabilities);

    // Then it takes the best score. B is well known at 0.5, A's dribble and
    // A itself are untried: A's score, 0.5 * 0.5 of B's, stays below for the
    // 100 episodes even as B's record falls to about 0.3, while Thompson
    // samples A now and then.
    const auto memory = [] {
        CoachMemory m;
        m.recordRef(QStringLiteral("standard"), QStringLiteral("B")) = {50, 50};
        return m;
    };
    int chosenA[2] = {};
    for (const SimulationPolicy policy : {SimulationPolicy::Coach, SimulationPolicy::Commit}) {
        Coach c(paperFig5());
        c.setOptions(thompson);
        c.setMemory(memory());
        Simulator sim(c, fig5Situation(), profile());
        const SimulationReport r = sim.run(policy, kCommitEpisodes, 7);
        chosenA[policy == SimulationPolicy::Commit] = r.plans[0].chosen;
        // Both learn.
        const Record b = c.memory().record(QStringLiteral("standard"), QStringLiteral("B"));
        QCOMPARE(b.success + b.failure, qint64(100 + r.plans[1].chosen));
    }
    QVERIFY2(chosenA[0] > 0, "Thompson never tried A");
    QCOMPARE(chosenA[1], 0);
}

void TestSimulator::seededRunsRepeat()
{
    auto once = [](std::uint64_t seed) {
        Coach coach(paperFig5());
        Simulator sim(coach, fig5Situation(), profile());
        return sim.run(SimulationPolicy::Coach, 300, seed).successes;
    };
    QCOMPARE(once(5), once(5));
}

void TestSimulator::noApplicablePlan()
{
    Coach coach(paperFig5());
    Situation s = fig5Situation();
    s.ballCarrierId.reset();
    Simulator sim(coach, s, profile());
    const SimulationReport r = sim.run(SimulationPolicy::Coach, 10, 1);
    QVERIFY(r.plans.empty());
    QCOMPARE(r.successes, 0);
}

void TestSimulator::outcomesFromASource()
{
    // The physics' seam: the source plays, the policy and the learning stay.
    Coach coach(paperFig5());
    Simulator sim(coach, fig5Situation(), profile());
    std::vector<int> played;
    int calls = 0;
    sim.setOutcomeSource([&](int i, Rng &) {
        played.push_back(i);
        // Every other episode is one the Coach learns nothing from.
        return PlayedOutcome{Outcome::failed(1, 1), ++calls % 2 == 0};
    });
    sim.setOnlyPlan(1);
    const SimulationReport r = sim.run(SimulationPolicy::Coach, 10, 2);
    QCOMPARE(r.successes, 0);
    QCOMPARE(played, std::vector<int>(10, 1));
    QCOMPARE(r.plans[1].chosen, 10);
    // Five failures learned, not ten: the same as learning five by hand.
    Coach byHand(paperFig5());
    const auto applicable = byHand.applicable(byHand.prepare(fig5Situation()));
    for (int k = 0; k < 5; ++k)
        byHand.learn(applicable[1], Outcome::failed(1, 1));
    QCOMPARE(coach.memory().tables(), byHand.memory().tables());
    QVERIFY(!coach.memory().tables().isEmpty());
}

void TestSimulator::progressAndCancel()
{
    Coach coach(paperFig5());
    Simulator sim(coach, fig5Situation(), profile());
    std::vector<int> seen;
    const SimulationReport full = sim.run(
        SimulationPolicy::Uniform, 1000, 3,
        [&](int done) {
            seen.push_back(done);
            return true;
        },
        250);
    // Every 250 episodes, then once at the end.
    QCOMPARE(seen, (std::vector<int>{250, 500, 750, 1000}));
    QVERIFY(!full.cancelled);
    QCOMPARE(full.episodes, 1000);
    // Stopping at the second check leaves 500 episodes played, the same ones.
    const SimulationReport part = sim.run(
        SimulationPolicy::Uniform, 1000, 3, [](int done) { return done < 500; }, 250);
    QVERIFY(part.cancelled);
    QCOMPARE(part.episodes, 500);
    QCOMPARE(int(part.outcomes.size()), 500);
    QVERIFY(std::equal(part.outcomes.begin(), part.outcomes.end(), full.outcomes.begin()));
}

void TestSimulator::outcomesAndCurve()
{
    Coach coach(paperFig5());
    Simulator sim(coach, fig5Situation(), profile());
    const SimulationReport r = sim.run(SimulationPolicy::Oracle, 400, 11);
    QCOMPARE(int(r.outcomes.size()), 400);
    int successes = 0;
    for (std::uint8_t o : r.outcomes)
        successes += o;
    QCOMPARE(successes, r.successes);
    // Five parts of the curve are the five windows of docs/formats.md, "6. Simulated opponents".
    const std::vector<double> curve = r.curve(5);
    QCOMPARE(curve.size(), r.windows.size());
    for (std::size_t i = 0; i < curve.size(); ++i)
        QCOMPARE(curve[i], r.windows[i]);
    QCOMPARE(r.curve(1000).size(), std::size_t(400)); // never more parts than episodes
}

namespace {

/// The five windows as they were first defined: episode e of @p asked in
/// window e * 5 / asked, rated over the episodes of it played.
std::vector<double> bucketWindows(const SimulationReport &r, int asked)
{
    std::vector<int> successes(5, 0), played(5, 0);
    for (int e = 0; e < int(r.outcomes.size()); ++e) {
        const std::size_t w = std::size_t(qint64(e) * 5 / asked);
        ++played[w];
        successes[w] += r.outcomes[std::size_t(e)];
    }
    std::vector<double> rates;
    for (std::size_t w = 0; w < 5; ++w)
        rates.push_back(played[w] ? double(successes[w]) / played[w] : 0);
    return rates;
}

} // namespace

void TestSimulator::windowsOfTheEpisodesAsked()
{
    Coach coach(paperFig5());
    Simulator sim(coach, fig5Situation(), profile());
    // Episode counts that five does not divide, fewer episodes than windows.
    for (int episodes : {1, 3, 7, 13, 401}) {
        const SimulationReport r = sim.run(SimulationPolicy::Uniform, episodes, 5);
        QCOMPARE(r.windows, bucketWindows(r, episodes));
    }
    // A cancelled run: the windows are still parts of the episodes asked for.
    const SimulationReport part = sim.run(
        SimulationPolicy::Uniform, 1003, 5, [](int done) { return done < 500; }, 250);
    QVERIFY(part.cancelled);
    QCOMPARE(part.windows, bucketWindows(part, 1003));
    QCOMPARE(part.windows[3], 0.0);
}

void TestSimulator::planProbabilityFromTheTimeline()
{
    Coach coach(paperFig5());
    const Situation s = fig5Situation();
    const Simulator sim(coach, s, profile());
    const World world = coach.prepare(s);
    for (int i = 0; i < int(sim.applicable().size()); ++i) {
        const ApplicablePlan &a = sim.applicable()[std::size_t(i)];
        const Binding binding = coach.bindingOf(a, world);
        const PlanTimeline timeline(coach.planbase().plans[std::size_t(a.plan)], world.field,
                                    a.variant, &s, &binding);
        QCOMPARE(planSuccessProbability(timeline, profile()), sim.trueProbability(i));
    }
}

QTEST_GUILESS_MAIN(TestSimulator)
#include "tst_simulator.moc"
