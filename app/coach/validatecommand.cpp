// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/commands.h"
#include "app/coach/inputs.h"

#include "engine/io/planbasereader.h"

#include <QJsonArray>

namespace sc::cli {

namespace {

/// Checks one file: its JSON summary, and unless @p json its line on io.out.
QJsonObject validate(const QString &path, bool json, Io &io)
{
    const PlanbaseReadResult result = readPlanbaseFile(path);
    for (const Diagnostic &d : result.diagnostics)
        io.err << d.toString() << '\n';
    QJsonObject summary{{QStringLiteral("file"), path},
                        {QStringLiteral("valid"), bool(result.value)}};
    if (!result.value) {
        summary.insert(QStringLiteral("errors"), qint64(result.diagnostics.size()));
        if (!json)
            io.out << path << ": invalid, " << result.diagnostics.size() << " error(s)\n";
        return summary;
    }
    const Planbase &pb = *result.value;
    int variants = 0;
    int steps = 0;
    int actions = 0;
    for (const Plan &p : pb.plans) {
        variants += int(p.variants.size());
        steps += int(p.steps.size());
        for (const Step &s : p.steps)
            actions += int(s.actions.size());
    }
    summary.insert(QStringLiteral("name"), pb.name);
    summary.insert(QStringLiteral("plans"), int(pb.plans.size()));
    summary.insert(QStringLiteral("variants"), variants);
    summary.insert(QStringLiteral("steps"), steps);
    summary.insert(QStringLiteral("actions"), actions);
    if (!json)
        io.out << path << ": ok, planbase '" << pb.name << "' with " << pb.plans.size()
               << " plan(s), " << variants << " variant(s), " << steps << " step(s), " << actions
               << " action(s)\n";
    return summary;
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const QCommandLineOption json = jsonOption(QStringLiteral("Print the summaries as JSON."));
    parser.addOption(json);
    parser.addPositionalArgument(QStringLiteral("PLANBASE"),
                                 QStringLiteral("Planbase files to check."),
                                 QStringLiteral("PLANBASE..."));
    if (const int code = parseArguments(parser, self, args, io, 1, -1); code >= 0)
        return code;

    bool allValid = true;
    QJsonArray files;
    for (const QString &path : parser.positionalArguments()) {
        const QJsonObject summary = validate(path, parser.isSet(json), io);
        allValid = allValid && summary.value(QStringLiteral("valid")).toBool();
        files.append(summary);
    }
    if (parser.isSet(json))
        printJson({{QStringLiteral("files"), files}, {QStringLiteral("valid"), allValid}}, io);
    return allValid ? Done : InvalidInput;
}

} // namespace

Command validateCommand()
{
    return makeCommand(QStringLiteral("validate"), QStringLiteral("PLANBASE... [--json]"),
                       QStringLiteral("Load and check planbases; print a summary per file."), run);
}

} // namespace sc::cli
