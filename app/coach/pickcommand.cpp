// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"
#include "inputs.h"
#include "session.h"

#include <QRandomGenerator>

namespace sc::cli {

namespace {

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"),
                                  QStringLiteral("Print the result as JSON."));
    const QCommandLineOption seedOption(
        QStringLiteral("seed"),
        QStringLiteral("Seed of the draw; the same seed gives the same pick "
                       "(default: a random seed, printed)."),
        QStringLiteral("N"));
    parser.addOption(json);
    parser.addOption(seedOption);
    MemoryOptions memory;
    CoachOptions coachOptions;
    if (const int code = memory.parse(parser, self, args, io, coachOptions); code >= 0)
        return code;
    QString error;
    std::uint64_t seed =
        QRandomGenerator::system()->generate64() >> 11; // fits a JSON number exactly
    if (parser.isSet(seedOption)) {
        const auto given = parseSeed(parser.value(seedOption), &error);
        if (!given)
            return usageError(self, error, io);
        seed = *given;
    }
    const QStringList pos = parser.positionalArguments();
    const auto session = Session::open(pos[0], pos[1], parser.value(memory.memory), io);
    if (!session)
        return InvalidInput;
    Coach &coach = *session->coach;
    coach.setOptions(coachOptions);

    auto assessed = coach.assess(coach.applicable(session->world));
    Rng rng(seed);
    const int chosen = coach.choose(assessed, rng);
    coach.estimateSelection(assessed); // after the pick: it draws from its own seed
    if (parser.isSet(json)) {
        QJsonObject o;
        if (chosen < 0) {
            o.insert(QStringLiteral("plan"), QJsonValue::Null);
        } else {
            o = session->applicableJson(assessed[chosen].applicable);
            o.insert(QStringLiteral("probability"), assessed[chosen].probability);
        }
        // Seeds past 2^53 do not survive a JSON number: give those as text.
        o.insert(QStringLiteral("seed"), seed <= (std::uint64_t(1) << 53)
                                             ? QJsonValue(qint64(seed))
                                             : QJsonValue(QString::number(seed)));
        o.insert(QStringLiteral("applicable"), int(assessed.size()));
        session->addSelectionJson(o);
        printJson(o, io);
        return Done;
    }
    if (chosen < 0) {
        io.out << "no applicable plan\n";
        return Done;
    }
    const PlanAssessment &a = assessed[chosen];
    io.out << session->planName(a.applicable) << " (variant " << a.applicable.variant + 1 << ", "
           << bindingText(coach.bindingOf(a.applicable, session->world)) << "), probability "
           << QString::number(a.probability, 'f', 4) << ", one of " << assessed.size()
           << " applicable plan(s), seed " << seed << '\n';
    if (const QString how = session->selectionText(); !how.isEmpty())
        io.out << how << '\n';
    return Done;
}

} // namespace

Command pickCommand()
{
    Command c{QStringLiteral("pick"),
              QStringLiteral("PLANBASE SITUATION [--memory M] [--seed N] "
                             "[--selection proportional|thompson|greedy-mode] [--context] "
                             "[--discount G] [--detect-change] [--samples N] [--adaptive] [--json]"),
              QStringLiteral("Draw one applicable plan in proportion to its probability (or by "
                             "the --selection rule)."),
              {},
              {}};
    c.run = [c](const QStringList &args, Io &io) { return run(c, args, io); };
    return c;
}

} // namespace sc::cli
