// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/commands.h"
#include "app/coach/inputs.h"
#include "app/coach/sessionoptions.h"

#include "engine/applicability/explanation.h"

#include <QJsonArray>

namespace sc::cli {

namespace {

/// "explanations" of docs/formats.md, "Why a plan is not applicable": numbers 1-based, plans by
/// name.
QJsonArray explanationsJson(const Coach &coach, const std::vector<PlanExplanation> &explained)
{
    QJsonArray plans;
    for (const PlanExplanation &p : explained) {
        QJsonArray variants;
        for (const VariantExplanation &v : p.variants)
            variants.append(
                QJsonObject{{QStringLiteral("variant"), v.variant + 1},
                            {QStringLiteral("condition"),
                             v.condition >= 0 ? QJsonValue(v.condition + 1) : QJsonValue()},
                            {QStringLiteral("kind"), v.kind},
                            {QStringLiteral("text"), v.text}});
        plans.append(QJsonObject{{QStringLiteral("plan"), coach.planbase().plans[p.plan].name},
                                 {QStringLiteral("variants"), variants}});
    }
    return plans;
}

void printExplanations(const Coach &coach, const std::vector<PlanExplanation> &explained, Io &io)
{
    io.out << "not applicable: " << explained.size() << " plan(s)\n";
    for (const PlanExplanation &p : explained) {
        for (const VariantExplanation &v : p.variants) {
            io.out << "  " << coach.planbase().plans[p.plan].name << " variant " << v.variant + 1;
            if (v.condition >= 0)
                io.out << ": condition " << v.condition + 1 << " (" << v.kind << "): " << v.text;
            else if (v.runningOnly)
                io.out << ": " << v.text;
            else
                io.out << ": consistent";
            io.out << '\n';
        }
    }
}

/// What `applicable` found in the situation.
struct Found
{
    std::size_t possible = 0;
    std::vector<ApplicablePlan> plans;
    std::vector<PlanExplanation> explained; ///< with --explain
};

void printJsonResult(const Session &session, const Found &found, bool explain, Io &io)
{
    QJsonArray list;
    for (const ApplicablePlan &p : found.plans)
        list.append(session.applicableJson(p));
    QJsonObject result{{QStringLiteral("ballcarrier"), ballCarrierJson(session.world)},
                       {QStringLiteral("possibly_applicable"), int(found.possible)},
                       {QStringLiteral("applicable"), list}};
    if (explain)
        result.insert(QStringLiteral("explanations"),
                      explanationsJson(*session.coach, found.explained));
    printJson(result, io);
}

void printText(const Session &session, const Found &found, bool explain, Io &io)
{
    const World &w = session.world;
    if (w.ballCarrier < 0)
        io.out << "ball carrier: none (no own robot within 200 mm of the ball)\n";
    else
        io.out << "ball carrier: robot " << w.ownIds[w.ballCarrier] << " in region "
               << w.ownRegions[w.ballCarrier] << '\n';
    io.out << "possibly applicable: " << found.possible << " plan(s)\n"
           << "applicable: " << found.plans.size() << " plan(s)\n";
    for (const ApplicablePlan &p : found.plans)
        io.out << "  " << session.planName(p) << "  variant " << p.variant + 1 << "  "
               << bindingText(session.coach->bindingOf(p, w)) << '\n';
    if (explain)
        printExplanations(*session.coach, found.explained, io);
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    SessionOptions options;
    const QCommandLineOption explain(
        QStringLiteral("explain"),
        QStringLiteral("Also say, for every plan that is not applicable, which condition of "
                       "each variant fails."));
    parser.addOptions({options.json, explain});
    if (const int code = options.parse(parser, self, args, io); code >= 0)
        return code;
    const auto session = options.open(parser, io);
    if (!session)
        return InvalidInput;

    const Coach &coach = *session->coach;
    Found found;
    found.possible = coach.possiblyApplicable(session->world).size();
    found.plans = coach.applicable(session->world);
    if (parser.isSet(explain))
        found.explained = explainNotApplicable(coach, session->world, found.plans);
    if (options.isJson(parser))
        printJsonResult(*session, found, parser.isSet(explain), io);
    else
        printText(*session, found, parser.isSet(explain), io);
    return Done;
}

} // namespace

Command applicableCommand()
{
    return makeCommand(
        QStringLiteral("applicable"), QStringLiteral("PLANBASE SITUATION [--explain] [--json]"),
        QStringLiteral("List the possibly applicable and the applicable plans in a situation."),
        run);
}

} // namespace sc::cli
