// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"
#include "inputs.h"
#include "session.h"

#include "engine/explanation.h"

#include <QJsonArray>

namespace sc::cli {

namespace {

/// "explanations" of contract §9: numbers 1-based, plans by name.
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

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"),
                                  QStringLiteral("Print the result as JSON."));
    const QCommandLineOption explain(
        QStringLiteral("explain"),
        QStringLiteral("Also say, for every plan that is not applicable, which condition of "
                       "each variant fails."));
    parser.addOptions({json, explain});
    addPlanbaseAndSituation(parser);
    if (const int code = parseArguments(parser, self, args, io, 2, 2); code >= 0)
        return code;
    const QStringList pos = parser.positionalArguments();
    const auto session = Session::open(pos[0], pos[1], {}, io);
    if (!session)
        return InvalidInput;

    const Coach &coach = *session->coach;
    const auto &possible = coach.possiblyApplicable(session->world);
    const auto plans = coach.applicable(session->world);
    std::vector<PlanExplanation> explained;
    if (parser.isSet(explain))
        explained = explainNotApplicable(coach, session->world, plans);
    if (parser.isSet(json)) {
        QJsonArray list;
        for (const ApplicablePlan &p : plans)
            list.append(session->applicableJson(p));
        QJsonObject result{{QStringLiteral("ballcarrier"), ballCarrierJson(session->world)},
                           {QStringLiteral("possibly_applicable"), int(possible.size())},
                           {QStringLiteral("applicable"), list}};
        if (parser.isSet(explain))
            result.insert(QStringLiteral("explanations"), explanationsJson(coach, explained));
        printJson(result, io);
        return Done;
    }
    const World &w = session->world;
    if (w.ballCarrier < 0)
        io.out << "ball carrier: none (no own robot within 200 mm of the ball)\n";
    else
        io.out << "ball carrier: robot " << w.ownIds[w.ballCarrier] << " in region "
               << w.ownRegions[w.ballCarrier] << '\n';
    io.out << "possibly applicable: " << possible.size() << " plan(s)\n"
           << "applicable: " << plans.size() << " plan(s)\n";
    for (const ApplicablePlan &p : plans)
        io.out << "  " << session->planName(p) << "  variant " << p.variant + 1 << "  "
               << bindingText(coach.bindingOf(p, w)) << '\n';
    if (parser.isSet(explain))
        printExplanations(coach, explained, io);
    return Done;
}

} // namespace

Command applicableCommand()
{
    Command c{
        QStringLiteral("applicable"),
        QStringLiteral("PLANBASE SITUATION [--explain] [--json]"),
        QStringLiteral("List the possibly applicable and the applicable plans in a situation."),
        {},
        {}};
    c.run = [c](const QStringList &args, Io &io) { return run(c, args, io); };
    return c;
}

} // namespace sc::cli
