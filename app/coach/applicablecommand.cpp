// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"
#include "inputs.h"
#include "session.h"

#include <QJsonArray>

namespace sc::cli {

namespace {

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"),
                                  QStringLiteral("Print the result as JSON."));
    parser.addOption(json);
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
    if (parser.isSet(json)) {
        QJsonArray list;
        for (const ApplicablePlan &p : plans)
            list.append(session->applicableJson(p));
        printJson({{QStringLiteral("ballcarrier"), ballCarrierJson(session->world)},
                   {QStringLiteral("possibly_applicable"), int(possible.size())},
                   {QStringLiteral("applicable"), list}},
                  io);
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
    return Done;
}

} // namespace

Command applicableCommand()
{
    Command c{
        QStringLiteral("applicable"),
        QStringLiteral("PLANBASE SITUATION [--json]"),
        QStringLiteral("List the possibly applicable and the applicable plans in a situation."),
        {}};
    c.run = [c](const QStringList &args, Io &io) { return run(c, args, io); };
    return c;
}

} // namespace sc::cli
