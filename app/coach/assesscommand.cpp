// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/commands.h"
#include "app/coach/inputs.h"
#include "app/coach/sessionoptions.h"

#include <QJsonArray>

namespace sc::cli {

namespace {

/// Every record the experts read for the plan, with its Beta 2-2
/// distribution: what a coach looks at to see how sure the Coach is.
QJsonArray recordsJson(const Coach &coach, int planIndex, const ActionContexts *contexts)
{
    QJsonArray records;
    const Plan &plan = coach.planbase().plans[planIndex];
    for (const auto &expert : coach.experts()) {
        for (const RecordUse &use : expert->recordsFor(plan, coach.compiled(planIndex), contexts)) {
            const Record r = coach.memory().record(expert->name(), use.key);
            const Beta22 beta(r, coach.factors());
            const auto [lo, hi] = beta.credibleInterval(0.9);
            QJsonObject o{{QStringLiteral("expert"), expert->name()},
                          {QStringLiteral("key"), use.key},
                          {QStringLiteral("uses"), use.uses},
                          {QStringLiteral("success"), countJson(r.success)},
                          {QStringLiteral("failure"), countJson(r.failure)},
                          {QStringLiteral("mode"), beta.mode()},
                          {QStringLiteral("mean"), beta.mean()},
                          {QStringLiteral("interval90"), QJsonArray{lo, hi}}};
            if (!use.context.isEmpty()) { // the context record and its back-off
                const Record c = coach.memory().record(expert->name(), use.context);
                o.insert(QStringLiteral("context"),
                         QJsonObject{{QStringLiteral("key"), use.context},
                                     {QStringLiteral("success"), countJson(c.success)},
                                     {QStringLiteral("failure"), countJson(c.failure)},
                                     {QStringLiteral("weight"), contextWeight(c, coach.factors())},
                                     {QStringLiteral("estimate"),
                                      expert->estimate(use, coach.memory(), coach.factors())}});
            }
            records.append(o);
        }
    }
    return records;
}

/// The applicable plans assessed, and the plans the search budget gave up on.
struct Assessed
{
    std::vector<PlanAssessment> plans;
    QStringList exhausted;
};

Assessed assess(Coach &coach, const World &world)
{
    CheckStats stats;
    Assessed out;
    out.plans = coach.assess(coach.applicable(world, &stats));
    coach.estimateSelection(out.plans);
    for (int p : stats.exhaustedPlans)
        out.exhausted << coach.planbase().plans[p].name;
    return out;
}

void printJsonResult(const Session &session, const Assessed &assessed, Io &io)
{
    const Coach &coach = *session.coach;
    QJsonArray list;
    for (const PlanAssessment &a : assessed.plans) {
        QJsonObject o = session.applicableJson(a.applicable);
        QJsonObject experts;
        for (std::size_t e = 0; e < coach.experts().size(); ++e)
            experts.insert(coach.experts()[e]->name(), a.experts[e]);
        o.insert(QStringLiteral("experts"), experts);
        o.insert(QStringLiteral("records"),
                 recordsJson(coach, a.applicable.plan, a.applicable.contexts.get()));
        o.insert(QStringLiteral("score"), a.score);
        o.insert(QStringLiteral("probability"), a.probability);
        list.append(o);
    }
    QJsonObject result{
        {QStringLiteral("plans"), list},
        {QStringLiteral("budget_exhausted"), QJsonArray::fromStringList(assessed.exhausted)}};
    session.addSelectionJson(result);
    printJson(result, io);
}

/// One row a plan: its experts' values, score, probability and binding.
void printTable(const Session &session, const std::vector<PlanAssessment> &assessed, Io &io)
{
    const Coach &coach = *session.coach;
    int width = 4;
    for (const PlanAssessment &a : assessed)
        width = std::max(width, int(session.planName(a.applicable).size()));
    io.out << QStringLiteral("plan").leftJustified(width) << "  var";
    for (const auto &e : coach.experts())
        io.out << "  " << e->name().rightJustified(8);
    io.out << "     score  probability  binding\n";
    for (const PlanAssessment &a : assessed) {
        io.out << session.planName(a.applicable).leftJustified(width) << "  "
               << QString::number(a.applicable.variant + 1).rightJustified(3);
        for (double v : a.experts)
            io.out << "  " << QString::number(v, 'f', 4).rightJustified(8);
        io.out << "  " << QString::number(a.score, 'g', 4).rightJustified(8) << "  "
               << QString::number(a.probability, 'f', 4).rightJustified(11) << "  "
               << bindingText(coach.bindingOf(a.applicable, session.world)) << '\n';
    }
}

void printText(const Session &session, const Assessed &assessed, Io &io)
{
    if (const QString how = session.selectionText(); !how.isEmpty())
        io.out << how << '\n';
    if (!assessed.exhausted.isEmpty())
        io.out << "search budget exhausted, counted not applicable: "
               << assessed.exhausted.join(QStringLiteral(", ")) << '\n';
    if (assessed.plans.empty())
        io.out << "no applicable plan\n";
    else
        printTable(session, assessed.plans, io);
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    SessionOptions options;
    parser.addOption(options.json);
    const QCommandLineOption budgetOption(
        QStringLiteral("node-budget"),
        QStringLiteral("Search budget per plan (default %1; 0: none). A plan that exhausts it "
                       "counts as not applicable and is listed.")
            .arg(CheckOptions::kDefaultNodeBudget),
        QStringLiteral("N"));
    parser.addOption(budgetOption);
    options.addMemoryOptions(parser, SessionOptions::Coaching::Adaptive);
    if (const int code = options.parse(parser, self, args, io); code >= 0)
        return code;
    CheckOptions checks;
    if (parser.isSet(budgetOption)) {
        QString error;
        const auto n =
            parseCount(parser.value(budgetOption), QStringLiteral("node-budget"), 0, &error);
        if (!n)
            return usageError(self, error, io);
        checks.nodeBudget = std::uint64_t(*n);
    }
    const auto session = options.open(parser, io, checks);
    if (!session)
        return InvalidInput;
    const Assessed assessed = assess(*session->coach, session->world);
    if (options.isJson(parser))
        printJsonResult(*session, assessed, io);
    else
        printText(*session, assessed, io);
    return Done;
}

} // namespace

Command assessCommand()
{
    return makeCommand(
        QStringLiteral("assess"),
        QStringLiteral("PLANBASE SITUATION [--memory M] [--success-factor F] [--failure-factor F] "
                       "[--selection proportional|thompson|greedy-mode] [--context] "
                       "[--discount G] [--detect-change] [--sharpen N] [--samples N] [--adaptive] "
                       "[--node-budget N] [--json]"),
        QStringLiteral(
            "Show the experts' values, scores and probabilities of the applicable plans."),
        run);
}

} // namespace sc::cli
