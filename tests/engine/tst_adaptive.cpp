// SPDX-License-Identifier: GPL-3.0-or-later
// The adaptive options (docs/adaptation.md): Beta sampling, the selection rules,
// context records and their back-off, forgetting, memory format 2 and the
// switching opponent. Statistics use fixed seeds: they are deterministic.
#include "engine/execution/simulator.h"
#include "engine/io/memoryio.h"
#include "engine/model/opponentprofile.h"
#include "engine/selection/actioncontext.h"
#include "engine/selection/betasampling.h"
#include "engine/selection/changedetector.h"
#include "engine/selection/coach.h"
#include "engine/selection/thompsonsampler.h"
#include "testplans.h"

#include <QTest>

#include <cmath>

using namespace sc;
using namespace sc::test;

class TestAdaptive : public QObject
{
    Q_OBJECT
private slots:
    void gammaMoments_data();
    void gammaMoments();
    void betaMeanAndMode();
    void samplingIsPlatformIndependent();
    void selectionRuleNames();
    void proportionalIsTheDraw();
    void greedyModeTakesTheBestScore();
    void thompsonMatchesTheExactProbability();
    void thompsonDrawsMatchTheEstimate();
    void thompsonSamplesAContextOnItsOwn();
    void sharpeningWeights();
    void sharpeningIsTheFactorsWeighed();
    void sharpeningCommitsAsPlaysAccumulate();
    void contextKeys();
    void backOffValues();
    void contextRecordsAreLearnt();
    void contextChangesTheAssessment();
    void discountOneIsTodaysCounts();
    void discountScalesAtEachUpdate();
    void memoryFormat1RoundTrips();
    void memoryFormat2RoundTrips();
    void switchingOpponent();
    void changeDetectorSums();
    void changeDetectorForgets();
    void coachDetectsAChange();
    void detectionRecoversSooner();
    void opponentRuleFrom();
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

std::vector<PlanAssessment> assessed(const Coach &coach)
{
    const World w = coach.prepare(fig5Situation());
    return coach.assess(coach.applicable(w));
}

/// Fig. 5 plus C: A shoots at once from 35.
Planbase fig5WithShot()
{
    Planbase pb = paperFig5();
    pb.plans.push_back({QStringLiteral("C"), {}, {Variant{{ballcarrier("A", "34-36")}}}, {}});
    pb.plans.back().steps.push_back({{}, {goalshot("A")}});
    return pb;
}

/// The opponent before the switch of fig5WithShot(): B (pass, shot from 38)
/// at 0.81, C at 0.1; and after it: passes cut out, C best at 0.9.
std::pair<OpponentProfile, OpponentProfile> fig5Switch()
{
    OpponentProfile first;
    first.rules = {{ActionKind::Goalshot, RegionSet::parse(u"35"), 0.1},
                   {ActionKind::Goalshot, std::nullopt, 0.9},
                   {ActionKind::Pass, std::nullopt, 0.9},
                   {ActionKind::Dribble, std::nullopt, 0.1}};
    OpponentProfile second = first;
    second.rules[0].success = 0.9;
    second.rules[2].success = 0.1;
    return {first, second};
}

/// Beta(2, 2)'s distribution function.
double beta22Cdf(double z)
{
    return z <= 0 ? 0 : z >= 1 ? 1 : 3 * z * z - 2 * z * z * z;
}

} // namespace

void TestAdaptive::gammaMoments_data()
{
    QTest::addColumn<double>("shape");
    QTest::newRow("0.5") << 0.5;
    QTest::newRow("1") << 1.0;
    QTest::newRow("2") << 2.0;
    QTest::newRow("7.5") << 7.5;
    QTest::newRow("300") << 300.0;
}

void TestAdaptive::gammaMoments()
{
    // Gamma(k, 1): mean k, variance k. 40000 draws: the mean's standard
    // error is sqrt(k / 40000); 4 of them bound it.
    QFETCH(double, shape);
    Rng rng(7);
    constexpr int n = 40000;
    double sum = 0;
    double sum2 = 0;
    for (int i = 0; i < n; ++i) {
        const double x = sampleGamma(shape, rng);
        QVERIFY(x > 0 && std::isfinite(x));
        sum += x;
        sum2 += x * x;
    }
    const double mean = sum / n;
    const double variance = sum2 / n - mean * mean;
    QVERIFY2(std::abs(mean - shape) < 4 * std::sqrt(shape / n), qPrintable(QString::number(mean)));
    QVERIFY2(std::abs(variance / shape - 1) < 0.05, qPrintable(QString::number(variance)));
}

void TestAdaptive::betaMeanAndMode()
{
    // Beta(s + 2, f + 2) of a record with 5 successes and 1 failure: mean
    // 7/10, mode (s + 1) / (s + f + 2) = 6/8, the paper's estimate.
    const Beta22 beta(Record{5, 1});
    QCOMPARE(beta.mode(), 0.75);
    Rng rng(11);
    constexpr int n = 40000;
    constexpr int bins = 20;
    std::vector<int> histogram(bins, 0);
    double sum = 0;
    for (int i = 0; i < n; ++i) {
        const double x = sampleBeta(beta.alpha(), beta.beta(), rng);
        QVERIFY(x > 0 && x < 1);
        sum += x;
        ++histogram[std::size_t(std::min(bins - 1, int(x * bins)))];
    }
    // sd of Beta(7, 3) is 0.138: 4 standard errors of the mean are 0.003.
    QVERIFY2(std::abs(sum / n - 0.7) < 0.003, qPrintable(QString::number(sum / n)));
    // Every bin holds what the distribution function says, within 5 sigma.
    for (int b = 0; b < bins; ++b) {
        const double p = beta.cdf((b + 1.0) / bins) - beta.cdf(double(b) / bins);
        const double expected = n * p;
        QVERIFY2(std::abs(histogram[std::size_t(b)] - expected) <=
                     5 * std::sqrt(expected * (1 - p)) + 1,
                 qPrintable(QStringLiteral("bin %1: %2, expected %3")
                                .arg(b)
                                .arg(histogram[std::size_t(b)])
                                .arg(expected)));
    }
    const int top = int(std::max_element(histogram.begin(), histogram.end()) - histogram.begin());
    QCOMPARE(top, int(0.75 * bins)); // the bin [0.75, 0.8) holds the mode's neighbourhood
}

void TestAdaptive::samplingIsPlatformIndependent()
{
    // Fixed outputs on the project's Rng: a change to the sampler, or a
    // platform whose arithmetic differs, shows here.
    Rng rng(1);
    const double a = sampleBeta(2, 2, rng);
    const double b = sampleBeta(3, 5, rng);
    const double g = sampleGamma(2.5, rng);
    Rng again(1);
    QCOMPARE(sampleBeta(2, 2, again), a);
    QCOMPARE(sampleBeta(3, 5, again), b);
    QCOMPARE(sampleGamma(2.5, again), g);
    QCOMPARE(QString::number(a, 'f', 12), QStringLiteral("0.874894312147"));
    QCOMPARE(QString::number(b, 'f', 12), QStringLiteral("0.262633144230"));
    QCOMPARE(QString::number(g, 'f', 12), QStringLiteral("2.997410471054"));
}

void TestAdaptive::selectionRuleNames()
{
    for (auto r : {SelectionRule::Proportional, SelectionRule::Thompson, SelectionRule::GreedyMode})
        QCOMPARE(parseSelectionRule(selectionRuleName(r)), r);
    QCOMPARE(selectionRuleName(SelectionRule::GreedyMode), QStringLiteral("greedy-mode"));
    QVERIFY(!parseSelectionRule(u"Thompson"));
    QVERIFY(CoachOptions().isPaper());
    QVERIFY(!CoachOptions::adaptive().isPaper());
}

void TestAdaptive::proportionalIsTheDraw()
{
    Coach coach(paperFig5());
    coach.learn(1, Outcome::failed(1, 1));
    const auto a = assessed(coach);
    Rng r1(42);
    Rng r2(42);
    for (int i = 0; i < 200; ++i)
        QCOMPARE(coach.choose(a, r1), Coach::draw(a, r2));
    auto shown = a;
    coach.estimateSelection(shown);
    for (std::size_t i = 0; i < a.size(); ++i)
        QCOMPARE(shown[i].probability, a[i].probability);
}

void TestAdaptive::greedyModeTakesTheBestScore()
{
    Coach coach(paperFig5());
    CoachOptions o;
    o.selection = SelectionRule::GreedyMode;
    coach.setOptions(o);
    auto a = assessed(coach); // B's score 0.125 beats A's 0.0625
    Rng rng(3);
    for (int i = 0; i < 50; ++i)
        QCOMPARE(coach.choose(a, rng), 1);
    coach.estimateSelection(a);
    QCOMPARE(a[0].probability, 0.0);
    QCOMPARE(a[1].probability, 1.0);
    coach.learn(1, Outcome::failed(1, 1));
    coach.learn(0, Outcome::success());
    a = assessed(coach);
    QCOMPARE(coach.choose(a, rng), 0);
}

void TestAdaptive::thompsonMatchesTheExactProbability()
{
    // Empty memory: A = d p g sA, B = p g sB, every record Beta(2, 2),
    // p and g shared. A wins iff d * sA > sB:
    // P = integral of f(x) f(y) F(xy), f(x) = 6x(1-x), by the midpoint rule.
    double exact = 0;
    constexpr int grid = 400;
    for (int i = 0; i < grid; ++i)
        for (int j = 0; j < grid; ++j) {
            const double x = (i + 0.5) / grid;
            const double y = (j + 0.5) / grid;
            exact += 36 * x * (1 - x) * y * (1 - y) * beta22Cdf(x * y);
        }
    exact /= double(grid) * grid;
    Coach coach(paperFig5());
    CoachOptions o;
    o.selection = SelectionRule::Thompson;
    o.samples = 20000;
    coach.setOptions(o);
    auto a = assessed(coach);
    coach.estimateSelection(a);
    // The estimate's standard error is sqrt(p(1-p)/20000) < 0.0036.
    const double se = std::sqrt(exact * (1 - exact) / o.samples);
    QVERIFY2(std::abs(a[0].probability - exact) < 4 * se,
             qPrintable(QStringLiteral("%1 vs %2").arg(a[0].probability).arg(exact)));
    QCOMPARE(a[0].probability + a[1].probability, 1.0);
    // Seeded: the same estimate again.
    auto again = assessed(coach);
    coach.estimateSelection(again);
    QCOMPARE(again[0].probability, a[0].probability);
}

void TestAdaptive::thompsonDrawsMatchTheEstimate()
{
    Coach coach(paperFig5());
    coach.memory().recordRef(QStringLiteral("standard"), QStringLiteral("A")) = {6, 1};
    coach.memory().recordRef(QStringLiteral("standard"), QStringLiteral("B")) = {1, 6};
    CoachOptions o;
    o.selection = SelectionRule::Thompson;
    o.samples = 4000;
    coach.setOptions(o);
    auto a = assessed(coach);
    coach.estimateSelection(a);
    QVERIFY2(a[0].probability > 0.6 && a[0].probability < 0.85, // P(d > ~0.37)
             qPrintable(QString::number(a[0].probability)));
    // choose() is the rule the estimate counts: frequencies agree (chi-square, 1 df, < 10.8).
    Rng rng(99);
    constexpr int n = 4000;
    int wins = 0;
    for (int i = 0; i < n; ++i)
        wins += coach.choose(a, rng) == 0;
    const double p = a[0].probability;
    const double chi2 =
        std::pow(wins - n * p, 2) / (n * p) + std::pow((n - wins) - n * (1 - p), 2) / (n * (1 - p));
    QVERIFY2(chi2 < 2 * 10.8, qPrintable(QString::number(chi2))); // two estimates' noise
}

void TestAdaptive::thompsonSamplesAContextOnItsOwn()
{
    // A's pass 45 > 38 has never been played, and every other pass failed:
    // its estimate backs off to the kind-wide 1/202, but its Thompson sample
    // is its own record's, Beta(2, 2). Every other record is all but certain
    // (about 1), B's pass at 0.75, so A wins iff that sample beats 0.75:
    // 1 - F(0.75) = 0.15625 for Beta(2, 2). Blending in the kind-wide
    // sample would give A almost never.
    Coach coach(paperFig5());
    CoachMemory &m = coach.memory();
    m.recordRef(QStringLiteral("pass"), QStringLiteral("pass")) = {0, 200};
    m.recordRef(QStringLiteral("pass"), QStringLiteral("pass@35>38")) = {1998, 666};
    m.recordRef(QStringLiteral("dribble"), QStringLiteral("dribble@45")) = {2000, 0};
    m.recordRef(QStringLiteral("goalshot"), QStringLiteral("goalshot@38")) = {2000, 0};
    m.recordRef(QStringLiteral("standard"), QStringLiteral("A")) = {2000, 0};
    m.recordRef(QStringLiteral("standard"), QStringLiteral("B")) = {2000, 0};
    CoachOptions o;
    o.selection = SelectionRule::Thompson;
    o.context = true;
    o.samples = 20000;
    coach.setOptions(o);
    auto a = assessed(coach);
    QCOMPARE(a[0].experts[1], 1.0 / 202); // the estimate: the kind-wide mode
    coach.estimateSelection(a);
    const double exact = 1 - beta22Cdf(0.75);
    const double se = std::sqrt(exact * (1 - exact) / o.samples);
    QVERIFY2(std::abs(a[0].probability - exact) < 4 * se,
             qPrintable(QStringLiteral("%1 vs %2").arg(a[0].probability).arg(exact)));
}

void TestAdaptive::sharpeningWeights()
{
    // (N + n) / 2N by hand, N = 100: half at first, 1 after N plays, 2 after 3N.
    CoachOptions o;
    QCOMPARE(o.thompsonWeight(0), 1.0); // off
    QCOMPARE(o.thompsonWeight(500), 1.0);
    o.sharpen = 100;
    QCOMPARE(o.thompsonWeight(0), 0.5);
    QCOMPARE(o.thompsonWeight(100), 1.0);
    QCOMPARE(o.thompsonWeight(300), 2.0);
    QCOMPARE(o.thompsonWeight(8), 0.54);
    // n is what the Standard expert's records hold: 3 + 1 + 0 + 4 = 8 plays.
    Coach coach(paperFig5());
    coach.memory().recordRef(QStringLiteral("standard"), QStringLiteral("A")) = {3, 1};
    coach.memory().recordRef(QStringLiteral("standard"), QStringLiteral("B")) = {0, 4};
    coach.memory().recordRef(QStringLiteral("pass"), QStringLiteral("pass")) = {50, 50};
    o.factors = {2, 1};
    coach.setOptions(o);
    QCOMPARE(coach.memory().observations(QStringLiteral("standard")), 8.0);
    QCOMPARE(coach.thompsonFactors().success, 2 * 0.54);
    QCOMPARE(coach.thompsonFactors().failure, 0.54);
    o.sharpen = 0;
    coach.setOptions(o);
    QCOMPARE(coach.thompsonFactors().success, 2.0);
    QCOMPARE(coach.thompsonFactors().failure, 1.0);
}

void TestAdaptive::sharpeningIsTheFactorsWeighed()
{
    // A sharpened draw is the unsharpened draw with the factors weighed:
    // the same estimates from the same seed, to the last draw.
    Coach coach(paperFig5());
    coach.memory().recordRef(QStringLiteral("standard"), QStringLiteral("A")) = {30, 10};
    coach.memory().recordRef(QStringLiteral("standard"), QStringLiteral("B")) = {20, 20};
    CoachOptions o;
    o.selection = SelectionRule::Thompson;
    o.samples = 2000;
    o.sharpen = 20; // 80 plays: weight (20 + 80) / 40 = 2.5
    coach.setOptions(o);
    auto sharpened = assessed(coach);
    coach.estimateSelection(sharpened);
    o.sharpen = 0;
    o.factors = {2.5, 2.5};
    coach.setOptions(o);
    auto weighed = assessed(coach);
    coach.estimateSelection(weighed);
    QCOMPARE(sharpened[0].probability, weighed[0].probability);
    QCOMPARE(sharpened[1].probability, weighed[1].probability);
    // The scores shown (the modes) are the factors' own, not sharpened.
    o.factors = {};
    o.sharpen = 20;
    coach.setOptions(o);
    auto modes = assessed(coach);
    o.sharpen = 0;
    coach.setOptions(o);
    QCOMPARE(modes[0].score, assessed(coach)[0].score);
}

void TestAdaptive::sharpeningCommitsAsPlaysAccumulate()
{
    // Plan A at 0.6 and B at 0.5 over n plays, half each; the dribble only
    // A plays known to succeed (its sample is about 1), pass and shot
    // shared, so A wins a draw iff its own sample beats B's. Sharpened
    // Thompson (N = 100) tries B more than plain Thompson while the Coach
    // knows little (n = 20: weight 0.6) and less once it knows more (n =
    // 200: weight 1.5). Normal approximations: B wins 0.35 against 0.38 at
    // n = 20, 0.074 against 0.038 at n = 200; each share from 20000 seeded
    // draws (standard error < 0.0035).
    auto shareOfB = [](double plays, double sharpen) {
        Coach coach(paperFig5());
        CoachMemory &m = coach.memory();
        m.recordRef(QStringLiteral("standard"), QStringLiteral("A")) = {0.3 * plays, 0.2 * plays};
        m.recordRef(QStringLiteral("standard"), QStringLiteral("B")) = {0.25 * plays, 0.25 * plays};
        m.recordRef(QStringLiteral("dribble"), QStringLiteral("dribble")) = {100000, 0};
        CoachOptions o;
        o.selection = SelectionRule::Thompson;
        o.samples = 20000;
        o.sharpen = sharpen;
        coach.setOptions(o);
        auto a = assessed(coach);
        coach.estimateSelection(a);
        return a[1].probability;
    };
    const double fewPlain = shareOfB(20, 0);
    const double fewSharpened = shareOfB(20, 100);
    const double manyPlain = shareOfB(200, 0);
    const double manySharpened = shareOfB(200, 100);
    const QString shares = QStringLiteral("n = 20: %1 sharpened, %2 plain; n = 200: %3, %4")
                               .arg(fewSharpened)
                               .arg(fewPlain)
                               .arg(manySharpened)
                               .arg(manyPlain);
    QVERIFY2(fewSharpened > fewPlain + 0.01, qPrintable(shares));
    QVERIFY2(manySharpened < manyPlain - 0.02, qPrintable(shares));
    QVERIFY2(std::abs(fewPlain - 0.35) < 0.03 && std::abs(manyPlain - 0.074) < 0.015,
             qPrintable(shares));
}

void TestAdaptive::contextKeys()
{
    QCOMPARE((ContextKey{ActionKind::Pass, 34, 38}.toString()), QStringLiteral("pass@34>38"));
    QCOMPARE((ContextKey{ActionKind::Dribble, 0, 45}.toString()), QStringLiteral("dribble@45"));
    const auto k = ContextKey::parse(u"goalshot@80");
    QVERIFY(k);
    QCOMPARE(k->kind, ActionKind::Goalshot);
    QCOMPARE(k->target, 80);
    for (const char *bad : {"goalshot@81", "pass@38", "pass@1>0", "move@3", "dribble@+3",
                            "dribble@", "dribble", "dribble@3@4", "pass@3>4>5"})
        QVERIFY2(!ContextKey::parse(QString::fromLatin1(bad)), bad);

    Coach coach(paperFig5());
    CoachOptions o;
    o.context = true;
    coach.setOptions(o);
    const auto plans = coach.applicable(coach.prepare(fig5Situation()));
    QCOMPARE(plans.size(), std::size_t(2));
    QVERIFY(plans[0].contexts);
    // A: dribble 35 -> 45, pass from 45 to B in 38, B shoots from 38.
    QCOMPARE(*plans[0].contexts, (ActionContexts{{QStringLiteral("dribble@45")},
                                                 {QStringLiteral("pass@45>38")},
                                                 {QStringLiteral("goalshot@38")}}));
    QCOMPARE(*plans[1].contexts,
             (ActionContexts{{QStringLiteral("pass@35>38")}, {QStringLiteral("goalshot@38")}}));
    coach.setOptions({});
    QVERIFY(!coach.applicable(coach.prepare(fig5Situation()))[0].contexts);
}

void TestAdaptive::backOffValues()
{
    // w = n / (n + 4).
    QCOMPARE(contextWeight(Record{}, {}), 0.0);
    QCOMPARE(contextWeight(Record{3, 1}, {}), 0.5);
    QCOMPARE(contextWeight(Record{1, 0}, {}), 0.2);
    QCOMPARE(contextWeight(Record{1, 1}, {2, 1}), 3.0 / 7);
    // No context observation: exactly the kind-wide estimate.
    QCOMPARE(blendedEstimate(Record{}, Record{1, 3}, {}), 2.0 / 6);
    // 0.5 * 4/6 + 0.5 * 2/6 = 0.5.
    QCOMPARE(blendedEstimate(Record{3, 1}, Record{1, 3}, {}), 0.5);
    // 0.2 * 2/3 + 0.8 * 1/2 = 8/15.
    QVERIFY(std::abs(blendedEstimate(Record{1, 0}, Record{}, {}) - 8.0 / 15) < 1e-15);
    // Many observations: the context dominates. 0.96 * 0.1 + 0.04 * 0.9.
    QVERIFY(std::abs(blendedEstimate(Record{9, 87}, Record{89, 9}, {}) -
                     (96.0 / 100 * 10.0 / 98 + 4.0 / 100 * 90.0 / 100)) < 1e-15);
}

void TestAdaptive::contextRecordsAreLearnt()
{
    Coach coach(paperFig5());
    CoachOptions o;
    o.context = true;
    coach.setOptions(o);
    const auto plans = coach.applicable(coach.prepare(fig5Situation()));
    coach.learn(plans[0], Outcome::failed(2, 1)); // A: dribble ok, pass failed
    coach.learn(plans[1], Outcome::success());
    const CoachMemory &m = coach.memory();
    const auto rec = [&](const char *t, const char *k) {
        return m.record(QString::fromLatin1(t), QString::fromLatin1(k));
    };
    QCOMPARE(rec("dribble", "dribble"), (Record{1, 0}));
    QCOMPARE(rec("dribble", "dribble@45"), (Record{1, 0}));
    QCOMPARE(rec("pass", "pass"), (Record{1, 1}));
    QCOMPARE(rec("pass", "pass@45>38"), (Record{0, 1}));
    QCOMPARE(rec("pass", "pass@35>38"), (Record{1, 0}));
    QCOMPARE(rec("goalshot", "goalshot@38"), (Record{1, 0}));
    QCOMPARE(rec("standard", "A"), (Record{0, 1}));
    // The kind-wide records are what the paper's Coach counts.
    Coach paper(paperFig5());
    paper.learn(0, Outcome::failed(2, 1));
    paper.learn(1, Outcome::success());
    for (const char *t : {"dribble", "pass", "goalshot"})
        QCOMPARE(rec(t, t), paper.memory().record(QString::fromLatin1(t), QString::fromLatin1(t)));
    QVERIFY(hasContextRecords(m));
    QVERIFY(!hasContextRecords(paper.memory()));
}

void TestAdaptive::contextChangesTheAssessment()
{
    Coach coach(paperFig5());
    coach.memory().recordRef(QStringLiteral("pass"), QStringLiteral("pass")) = {1, 1};
    coach.memory().recordRef(QStringLiteral("pass"), QStringLiteral("pass@35>38")) = {0, 4};
    const auto paper = assessed(coach);
    QCOMPARE(paper[1].experts[1], 0.5); // kind-wide: 2/4
    CoachOptions o;
    o.context = true;
    coach.setOptions(o);
    const auto withContext = assessed(coach);
    // B's pass: w = 4/8; 0.5 * 1/6 + 0.5 * 2/4 = 1/3.
    QVERIFY(std::abs(withContext[1].experts[1] - 1.0 / 3) < 1e-15);
    // A's pass (45 > 38) has no observation: the kind-wide estimate.
    QCOMPARE(withContext[0].experts[1], 0.5);
}

void TestAdaptive::discountOneIsTodaysCounts()
{
    Coach paper(paperFig5());
    Coach one(paperFig5());
    CoachOptions o;
    o.discount = 1;
    one.setOptions(o);
    const auto plans = one.applicable(one.prepare(fig5Situation()));
    const Outcome outcomes[] = {Outcome::success(), Outcome::failed(1, 1), Outcome::aborted(1),
                                Outcome::goalOpportunity(1), Outcome::failed(2, 1)};
    for (int i = 0; i < 40; ++i) {
        const Outcome &out = outcomes[i % 5];
        const int plan = i % 2;
        paper.learn(plan, out);
        one.learn(plans[std::size_t(plan)], out);
    }
    QCOMPARE(one.memory(), paper.memory());
    QCOMPARE(writeMemory(one.memory()), writeMemory(paper.memory()));
    QVERIFY(writeMemory(one.memory()).contains("format=\"1\""));
    // Saturation at 10^15 holds as before.
    double c = Record::kMaxCount - 1;
    Record::countOne(c);
    Record::countOne(c);
    QCOMPARE(c, Record::kMaxCount);
}

void TestAdaptive::discountScalesAtEachUpdate()
{
    Coach coach(paperFig5());
    CoachOptions o;
    o.discount = 0.5;
    coach.setOptions(o);
    coach.learn(1, Outcome::success());    // pass 1/0
    coach.learn(1, Outcome::success());    // 0.5 + 1
    coach.learn(1, Outcome::failed(1, 1)); // 0.75/0 then failure 1
    QCOMPARE(coach.memory().record(QStringLiteral("pass"), QStringLiteral("pass")),
             (Record{0.75, 1}));
    // Goalshot was not played by the last outcome: not discounted then.
    QCOMPARE(coach.memory().record(QStringLiteral("goalshot"), QStringLiteral("goalshot")),
             (Record{1.5, 0}));
    QCOMPARE(coach.memory().record(QStringLiteral("standard"), QStringLiteral("B")),
             (Record{0.75, 1}));
    // Two passes in one plan: the record is discounted once per outcome.
    Planbase pb = paperFig5();
    pb.plans[1].steps.insert(pb.plans[1].steps.begin(), Step{{}, {pass("A", "B")}});
    Coach twice(pb);
    twice.setOptions(o);
    twice.learn(1, Outcome::success());
    twice.learn(1, Outcome::success());
    QCOMPARE(twice.memory().record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{3, 0}));
    const QByteArray written = writeMemory(coach.memory());
    QVERIFY(written.contains("format=\"2\""));
    QVERIFY(written.contains("success=\"0.75\""));
}

void TestAdaptive::memoryFormat1RoundTrips()
{
    const QByteArray v1 = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                          "<coachmemory format=\"1\">\n"
                          "  <expert name=\"pass\">\n"
                          "    <record key=\"pass\" success=\"3\" failure=\"1000000000000000\"/>\n"
                          "  </expert>\n"
                          "  <expert name=\"standard\">\n"
                          "    <record key=\"odd@name\" success=\"0\" failure=\"1\"/>\n"
                          "  </expert>\n"
                          "</coachmemory>\n";
    const MemoryReadResult read = readMemory(v1, QStringLiteral("v1.memory.xml"));
    QVERIFY(read.value);
    QCOMPARE(read.value->record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{3, 1e15}));
    QVERIFY(!hasContextRecords(*read.value)); // a plan name may hold '@'
    QCOMPARE(memoryFormat(*read.value), 1);
    QCOMPARE(writeMemory(*read.value), v1);
}

void TestAdaptive::memoryFormat2RoundTrips()
{
    CoachMemory m;
    m.recordRef(QStringLiteral("pass"), QStringLiteral("pass")) = {2, 1};
    m.recordRef(QStringLiteral("pass"), QStringLiteral("pass@34>38")) = {2, 0};
    m.recordRef(QStringLiteral("dribble"), QStringLiteral("dribble@45")) = {0.25, 1.5};
    const QByteArray written = writeMemory(m);
    QVERIFY(written.contains("<coachmemory format=\"2\">"));
    QVERIFY(written.contains("key=\"pass@34&gt;38\""));
    const MemoryReadResult read = readMemory(written, QStringLiteral("v2.memory.xml"));
    QVERIFY2(read.value,
             read.diagnostics.empty() ? "" : qPrintable(read.diagnostics[0].toString()));
    QCOMPARE(*read.value, m);
    QCOMPARE(writeMemory(*read.value), written);
}

void TestAdaptive::switchingOpponent()
{
    const Planbase pb = fig5WithShot();
    const auto [first, second] = fig5Switch();
    Coach coach(pb);
    Simulator sim(coach, fig5Situation(), first);
    sim.setSwitch(second, 300);
    const SimulationReport r = sim.run(SimulationPolicy::Oracle, 600, 5);
    QCOMPARE(r.switchAt, 300);
    QCOMPARE(r.oracleRate, 0.9 * 0.9);
    QCOMPARE(r.oracleRateAfter, 0.9);
    QCOMPARE(r.plans[1].chosen, 300); // the oracle follows the switch
    QCOMPARE(r.plans[2].chosen, 300);
    QVERIFY(std::abs(r.rateOver(0, 300) - 0.81) < 0.07);
    QVERIFY(std::abs(r.rateOver(300, 600) - 0.9) < 0.06);
    // The Coach notices: with forgetting it moves to C after the switch.
    Coach learner(pb);
    CoachOptions o = CoachOptions::adaptive();
    learner.setOptions(o);
    Simulator adaptive(learner, fig5Situation(), first);
    adaptive.setSwitch(second, 300);
    const SimulationReport a = adaptive.run(SimulationPolicy::Coach, 600, 5);
    QVERIFY2(a.rateOver(500, 600) > 0.7, qPrintable(QString::number(a.rateOver(500, 600))));
    QVERIFY(a.episodesToReach(0.9 * 0.9, 300) > 0);
    // Moving rates: a run of outcomes with a known answer.
    SimulationReport h;
    h.outcomes = {0, 0, 1, 1, 1, 1, 0, 1};
    QCOMPARE(h.episodesToReach(0.75, 0, 4), 5); // episodes 2-5: 1 1 1 1... first at 5 (0 1 1 1)
    QCOMPARE(h.episodesToReach(1.0, 0, 4), 6);
    QCOMPARE(h.episodesToReach(1.0, 3, 2), 2);
    QCOMPARE(h.episodesToReach(1.1, 0, 4), -1);
    QCOMPARE(h.rateOver(4, 8), 0.75);
}

void TestAdaptive::changeDetectorSums()
{
    // p0 = 0.5 against 0.25: a failure adds log(0.75 / 0.5), a success
    // log(0.25 / 0.5); the sum never goes below 0.
    const double up = std::log(1.5);
    ChangeDetector d;
    const QString a = QStringLiteral("A");
    QVERIFY(!d.observe(a, 0.5, 10, false));
    QCOMPARE(d.statistic(a), up);
    QVERIFY(!d.observe(a, 0.5, 10, true));
    QCOMPARE(d.statistic(a), 0.0);
    // 6 / log(1.5) = 14.8: the 15th failure in a row raises the alarm.
    for (int i = 1; i <= 14; ++i)
        QVERIFY2(!d.observe(a, 0.5, 10, false), qPrintable(QString::number(i)));
    QVERIFY(std::abs(d.statistic(a) - 14 * up) < 1e-12);
    QVERIFY(d.observe(a, 0.5, 10, false));
    QCOMPARE(d.statistic(a), 0.0); // and starts again
    // Each plan has its own sum.
    QVERIFY(!d.observe(QStringLiteral("B"), 0.5, 10, false));
    QCOMPARE(d.statistic(a), 0.0);
    // A record with fewer than 8 observations is not trusted yet.
    ChangeDetector young;
    for (int i = 0; i < 100; ++i)
        QVERIFY(!young.observe(a, 0.5, 7.5, false));
    QCOMPARE(young.statistic(a), 0.0);
}

void TestAdaptive::changeDetectorForgets()
{
    CoachMemory m;
    m.recordRef(QStringLiteral("pass"), QStringLiteral("pass")) = {30, 10};
    m.recordRef(QStringLiteral("pass"), QStringLiteral("pass@34>38")) = {1, 0};
    m.recordRef(QStringLiteral("standard"), QStringLiteral("A")) = {0.5, 3.5};
    ChangeDetector::forget(m);
    QCOMPARE(m.record(QStringLiteral("pass"), QStringLiteral("pass")), (Record{1.5, 0.5}));
    QCOMPARE(m.record(QStringLiteral("pass"), QStringLiteral("pass@34>38")), (Record{1, 0}));
    QCOMPARE(m.record(QStringLiteral("standard"), QStringLiteral("A")), (Record{0.25, 1.75}));
}

void TestAdaptive::coachDetectsAChange()
{
    // Fig. 5's plan B succeeds 20 times, then fails: its record (21 + 1) /
    // (20 + 2) predicts ~0.95, so few failures are enough.
    Coach detecting(paperFig5());
    CoachOptions o;
    o.detectChange = true;
    detecting.setOptions(o);
    QVERIFY(!o.isPaper());
    Coach plain(paperFig5());
    int alarmAt = -1;
    for (int i = 0; i < 40 && alarmAt < 0; ++i) {
        const Outcome out = i < 20 ? Outcome::success() : Outcome::failed(1, 1);
        detecting.learn(1, out);
        plain.learn(1, out);
        if (detecting.memory() != plain.memory()) // nothing differs before the alarm
            alarmAt = i;
    }
    // B's record predicts 21/22, 21/23, 21/24, 21/25 at the failures;
    // against half of it each adds log((1 - p0/2) / (1 - p0)) = 2.44, 1.83,
    // 1.50, 1.29: the fourth failure (episode 23) crosses 6.
    QCOMPARE(alarmAt, 23);
    detecting.memory().forEachRecord([](Record &r) {
        QVERIFY(r.success + r.failure <= ChangeDetector::kKeptObservations + 1e-12);
    });
    // The shrunk records keep their rates: B's 20 of 24 stays 20/24.
    const Record b = detecting.memory().record(QStringLiteral("standard"), QStringLiteral("B"));
    QVERIFY(std::abs(b.success / (b.success + b.failure) - 20.0 / 24.0) < 1e-12);
}

void TestAdaptive::detectionRecoversSooner()
{
    // The switch of switchingOpponent(): with change detection Thompson +
    // context records find C again sooner, over 10 seeds.
    const Planbase pb = fig5WithShot();
    const std::pair<OpponentProfile, OpponentProfile> profiles = fig5Switch();
    auto recovery = [&](bool detect) {
        double sum = 0;
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
            Coach coach(pb);
            CoachOptions o;
            o.selection = SelectionRule::Thompson;
            o.context = true;
            o.detectChange = detect;
            coach.setOptions(o);
            Simulator sim(coach, fig5Situation(), profiles.first);
            sim.setSwitch(profiles.second, 300);
            const SimulationReport r = sim.run(SimulationPolicy::Coach, 600, seed);
            const int e = r.episodesToReach(0.9 * 0.9, 300);
            sum += e < 0 ? 300 : e;
        }
        return sum / 10;
    };
    const double with = recovery(true);
    const double without = recovery(false);
    QVERIFY2(with < 0.5 * without,
             qPrintable(QStringLiteral("%1 against %2").arg(with).arg(without)));
}

void TestAdaptive::opponentRuleFrom()
{
    // `from`: where the actor stands. Passes from 35 are cut out, others not.
    const QByteArray xml = "<opponent name=\"passer-press\">\n"
                           "  <rule kind=\"pass\" regions=\"38\" success=\"0.1\" from=\"35\"/>\n"
                           "  <rule kind=\"pass\" success=\"0.9\"/>\n"
                           "</opponent>\n";
    const OpponentReadResult read = readOpponent(xml, QStringLiteral("p.opponent.xml"));
    QVERIFY(read.value);
    const OpponentProfile &p = *read.value;
    QCOMPARE(p.successFor(ActionKind::Pass, 38, 35), 0.1);
    QCOMPARE(p.successFor(ActionKind::Pass, 38, 45), 0.9);
    QCOMPARE(p.successFor(ActionKind::Pass, 38), 0.9); // from unknown: the rule does not apply
    QCOMPARE(readOpponent(writeOpponent(p), QStringLiteral("again")).value, read.value);
    QVERIFY(writeOpponent(p).contains("from=\"35\""));
    // In Fig. 5 both plans pass to B in 38: A from 45, B from 35.
    Coach coach(paperFig5());
    const Simulator sim(coach, fig5Situation(), p);
    QCOMPARE(sim.trueProbability(0), 0.5 * 0.9 * 0.5); // dribble and shot: no rule, 0.5
    QCOMPARE(sim.trueProbability(1), 0.1 * 0.5);
    const OpponentReadResult bad =
        readOpponent("<opponent><rule kind=\"pass\" from=\"0-3\" success=\"1\"/></opponent>",
                     QStringLiteral("bad.opponent.xml"));
    QVERIFY(!bad.value);
    QCOMPARE(bad.diagnostics.size(), std::size_t(1));
    QVERIFY2(
        bad.diagnostics[0].toString().startsWith(QStringLiteral("bad.opponent.xml:1:11: error:")),
        qPrintable(bad.diagnostics[0].toString()));
}

QTEST_GUILESS_MAIN(TestAdaptive)
#include "tst_adaptive.moc"
