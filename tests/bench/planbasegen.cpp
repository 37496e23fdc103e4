// SPDX-License-Identifier: GPL-3.0-or-later
// sc-planbasegen: synthetic planbases (and a matching situation) for
// benchmarks and tests.
//
//   sc-planbasegen --plans N [--seed S] --output FILE.planbase.xml [--situation FILE.situation.xml]
//   sc-planbasegen --worst-case --output FILE.planbase.xml --situation FILE.situation.xml
//   sc-planbasegen --adversarial K [--plans N] --output FILE.planbase.xml --situation
//   FILE.situation.xml
//
// Realistic plans look like the ones a coach draws: the ball carrier in a
// 2x2 or 1x3 block of the middle third or opponent half, one to three team
// mates ahead of it, a free pass line to the first receiver, sometimes a
// head count in the box, and a dribble/pass chain that ends in a goalshot.
#include "engine/io/planbasewriter.h"
#include "engine/io/savefile.h"
#include "engine/io/situationio.h"
#include "engine/selection/rng.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTextStream>

#include <algorithm>
#include <cmath>

using namespace sc;

namespace {

int pick(Rng &rng, int lo, int hi) // inclusive
{
    return lo + int(rng.next() % std::uint64_t(hi - lo + 1));
}

int regionOf(int row, int col)
{
    return std::clamp(row, 0, kRows - 1) * kColumns + std::clamp(col, 0, kColumns - 1) + 1;
}

RegionSet block(int row, int col, int rows, int cols)
{
    RegionSet s;
    for (int r = row; r < row + rows; ++r)
        for (int c = col; c < col + cols; ++c)
            s.insert(regionOf(r, c));
    return s;
}

Plan realisticPlan(Rng &rng, int index)
{
    static const char *roleNames[] = {"A", "B", "C", "D"};
    Plan plan;
    plan.name = QStringLiteral("plan-%1").arg(index + 1, 5, 10, QLatin1Char('0'));
    plan.description = QStringLiteral("synthetic plan %1").arg(index + 1);
    const int receivers = pick(rng, 1, 3);
    const int variants = pick(rng, 1, 2);
    // Where the ball carrier starts, and where each receiver waits.
    const int row = pick(rng, 0, kRows - 2);
    const int col = pick(rng, 3, kColumns - 3);
    for (int v = 0; v < variants; ++v) {
        Variant variant;
        const int vr = std::clamp(row + (v ? pick(rng, -1, 1) : 0), 0, kRows - 2);
        variant.conditions.push_back(BallCarrierCondition{
            QStringLiteral("A"), pick(rng, 0, 1) ? block(vr, col, 2, 2) : block(vr, col, 1, 3)});
        for (int r = 1; r <= receivers; ++r) {
            const int rr = std::clamp(vr + pick(rng, -3, 3), 0, kRows - 2);
            const int rc = std::clamp(col + pick(rng, 1, 3), 0, kColumns - 2);
            variant.conditions.push_back(
                PlayerCondition{QString::fromLatin1(roleNames[r]), block(rr, rc, 2, 2)});
        }
        variant.conditions.push_back(
            PassLineFreeCondition{QStringLiteral("A"), QStringLiteral("B"), 200});
        if (pick(rng, 0, 2) == 0)
            variant.conditions.push_back(FreeCondition{QStringLiteral("B"), 400});
        if (pick(rng, 0, 1) == 0)
            variant.conditions.push_back(
                OpponentsCondition{{block(2, 8, 4, 2), 0, pick(rng, 2, 4)}});
        plan.variants.push_back(variant);
    }
    // Step 1: the carrier dribbles or passes, the others move up.
    Step first;
    QString carrier = QStringLiteral("A");
    const bool dribbleFirst = pick(rng, 0, 1);
    const int dribbleTo = regionOf(row, col + 1);
    if (dribbleFirst)
        first.actions.push_back(DribbleAction{carrier, dribbleTo});
    else
        first.actions.push_back(PassAction{carrier, QStringLiteral("B")});
    for (int r = 2; r <= receivers; ++r)
        first.actions.push_back(MoveAction{QString::fromLatin1(roleNames[r]),
                                           regionOf(pick(rng, 2, 5), pick(rng, 7, 9))});
    plan.steps.push_back(first);
    if (dribbleFirst) {
        plan.steps.push_back(
            {{BallCarrierCondition{carrier, block(row, col + 1, 1, 1) | block(row, col, 1, 1)}},
             {PassAction{carrier, QStringLiteral("B")}}});
    }
    carrier = QStringLiteral("B");
    if (receivers >= 2 && pick(rng, 0, 1)) {
        plan.steps.push_back({{BallCarrierCondition{carrier, RegionSet::all()},
                               PassLineFreeCondition{carrier, QStringLiteral("C"), 200}},
                              {PassAction{carrier, QStringLiteral("C")}}});
        carrier = QStringLiteral("C");
    }
    plan.steps.push_back(
        {{BallCarrierCondition{carrier, block(0, 6, kRows, 4)}}, {GoalshotAction{carrier}}});
    return plan;
}

Situation realisticSituation()
{
    Situation s;
    const Field f;
    // An attack through the middle: the carrier in region 45, mates ahead.
    const int own[] = {31, 45, 27, 48, 67, 39, 11};
    for (int i = 0; i < int(std::size(own)); ++i)
        s.own.push_back({i, f.regionCenter(own[i]), 0});
    s.own.front().position = Vec2(-4300, 0); // the keeper
    const int opp[] = {50, 37, 57, 29, 69, 16};
    for (int i = 0; i < int(std::size(opp)); ++i)
        s.opponents.push_back({i, f.regionCenter(opp[i]) + Vec2(120, -160), 0});
    s.ball = s.own[1].position + Vec2(90, 0);
    return s;
}

/// 8 roles over 11 robots, every region allowed, and a pass line that no
/// clearance can ever make free: the consistency check's worst case.
void worstCase(Planbase &pb, Situation &s)
{
    Plan plan;
    plan.name = QStringLiteral("worst-case");
    Variant v;
    v.conditions.push_back(BallCarrierCondition{QStringLiteral("R0"), RegionSet::all()});
    for (int r = 1; r < 8; ++r)
        v.conditions.push_back(PlayerCondition{QStringLiteral("R%1").arg(r), RegionSet::all()});
    v.conditions.push_back(
        PassLineFreeCondition{QStringLiteral("R6"), QStringLiteral("R7"), 20000});
    plan.variants.push_back(v);
    plan.steps.push_back({{}, {GoalshotAction{QStringLiteral("R0")}}});
    pb.plans.push_back(plan);
    for (int i = 0; i < 11; ++i)
        s.own.push_back({i, Vec2(-4000 + 800 * i, (i % 3 - 1) * 900.0), 0});
    s.opponents.push_back({0, Vec2(4300, 0), 0});
    s.ballCarrierId = 5;
}

/// The adversarial family: @p roles roles (at least 4) over 2 * roles - 5
/// own robots standing on a circle in pairs of neighbours (and one alone),
/// with an opponent in the middle of each pair. A pass line is blocked
/// exactly between the two robots of a pair. Every player role needs a free
/// pass line to every other, so every two roles can be bound, arc
/// consistency and the matching see nothing wrong, and yet no full binding
/// exists: roles - 1 players would need as many robots from different
/// pairs, and there are only roles - 3 groups besides the carrier's. With
/// @p plans > 1 the plan is repeated under other names.
void adversarial(Planbase &pb, Situation &s, int roles, int plans)
{
    Variant v;
    v.conditions.push_back(BallCarrierCondition{QStringLiteral("R0"), RegionSet::all()});
    for (int r = 1; r < roles; ++r)
        v.conditions.push_back(PlayerCondition{QStringLiteral("R%1").arg(r), RegionSet::all()});
    v.conditions.push_back(PassLineFreeCondition{QStringLiteral("R0"), QStringLiteral("R1"), 50});
    for (int a = 1; a < roles; ++a)
        for (int b = a + 1; b < roles; ++b)
            v.conditions.push_back(PassLineFreeCondition{QStringLiteral("R%1").arg(a),
                                                         QStringLiteral("R%1").arg(b), 50});
    for (int p = 0; p < plans; ++p) {
        Plan plan;
        plan.name = plans == 1 ? QStringLiteral("adversarial-%1").arg(roles)
                               : QStringLiteral("adversarial-%1-%2")
                                     .arg(roles)
                                     .arg(p + 1, 5, 10, QLatin1Char('0'));
        plan.variants.push_back(v);
        plan.steps.push_back({{}, {GoalshotAction{QStringLiteral("R0")}}});
        pb.plans.push_back(plan);
    }
    const int robots = 2 * roles - 5;
    const double pi = 3.14159265358979323846;
    std::vector<Vec2> at;
    for (int i = 0; i < robots; ++i) {
        const double a = 2 * pi * i / robots;
        at.push_back(Vec2(2500 * std::cos(a), 2500 * std::sin(a)));
        s.own.push_back({i, at.back(), 0});
    }
    for (int i = 0; i + 1 < robots; i += 2)
        s.opponents.push_back({i / 2, (at[i] + at[i + 1]) / 2, 0});
    s.ball = at[0];
    s.ballCarrierId = 0;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QTextStream err(stderr);
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Generate synthetic planbases for benchmarks and tests."));
    parser.addHelpOption();
    const QCommandLineOption plans(QStringLiteral("plans"), QStringLiteral("Number of plans."),
                                   QStringLiteral("N"), QStringLiteral("100"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed."),
                                  QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption output(QStringLiteral("output"), QStringLiteral("Planbase to write."),
                                    QStringLiteral("FILE"));
    const QCommandLineOption situation(
        QStringLiteral("situation"), QStringLiteral("Situation to write."), QStringLiteral("FILE"));
    const QCommandLineOption worst(QStringLiteral("worst-case"),
                                   QStringLiteral("The consistency check's worst case."));
    const QCommandLineOption adversarialOption(
        QStringLiteral("adversarial"),
        QStringLiteral("The adversarial family: K roles, 2K-5 robots, pass lines blocked only "
                       "inside pairs of robots (--plans copies of the plan)."),
        QStringLiteral("K"));
    parser.addOptions({plans, seed, output, situation, worst, adversarialOption});
    parser.process(app);
    if (!parser.isSet(output)) {
        err << "sc-planbasegen: --output is required\n";
        return 2;
    }
    bool ok = false;
    const int n = parser.value(plans).toInt(&ok);
    if (!ok || n < 1) {
        err << "sc-planbasegen: --plans takes a positive number\n";
        return 2;
    }
    Planbase pb;
    Situation s;
    if (parser.isSet(adversarialOption)) {
        const int roles = parser.value(adversarialOption).toInt(&ok);
        if (!ok || roles < 4 || roles > 32) {
            err << "sc-planbasegen: --adversarial takes a number of roles from 4 to 32\n";
            return 2;
        }
        pb.name = QStringLiteral("Adversarial %1").arg(roles);
        adversarial(pb, s, roles, parser.isSet(plans) ? n : 1);
    } else if (parser.isSet(worst)) {
        pb.name = QStringLiteral("Worst case");
        worstCase(pb, s);
    } else {
        pb.name = QStringLiteral("Synthetic %1").arg(n);
        Rng rng(parser.value(seed).toULongLong());
        for (int i = 0; i < n; ++i)
            pb.plans.push_back(realisticPlan(rng, i));
        s = realisticSituation();
    }
    QString error;
    if (!writeFileAtomically(parser.value(output), writePlanbase(pb), &error) ||
        (parser.isSet(situation) &&
         !writeFileAtomically(parser.value(situation), writeSituation(s), &error))) {
        err << "sc-planbasegen: " << error << '\n';
        return 1;
    }
    return 0;
}
