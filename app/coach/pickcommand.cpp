// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/commands.h"
#include "app/coach/inputs.h"
#include "app/coach/sessionoptions.h"

#include "engine/selection/selectioncycle.h"

#include <QRandomGenerator>

namespace sc::cli {

namespace {

/// The applicable plans assessed and the one drawn (-1: none).
struct Pick
{
    std::vector<PlanAssessment> assessed;
    int chosen = -1;
};

Pick pick(Coach &coach, const World &world, std::uint64_t seed)
{
    SelectionCycle cycle(coach);
    cycle.find(world);
    cycle.assess();
    Rng rng(seed);
    Pick out;
    out.chosen = cycle.choose(rng);
    cycle.estimateChances(); // after the pick: it draws from its own seed
    out.assessed = cycle.assessed();
    return out;
}

void printJsonResult(const Session &session, const Pick &pick, std::uint64_t seed, Io &io)
{
    QJsonObject o;
    if (pick.chosen < 0) {
        o.insert(QStringLiteral("plan"), QJsonValue::Null);
    } else {
        o = session.applicableJson(pick.assessed[pick.chosen].applicable);
        o.insert(QStringLiteral("probability"), pick.assessed[pick.chosen].probability);
    }
    // Seeds past 2^53 do not survive a JSON number: give those as text.
    o.insert(QStringLiteral("seed"), seed <= (std::uint64_t(1) << 53)
                                         ? QJsonValue(qint64(seed))
                                         : QJsonValue(QString::number(seed)));
    o.insert(QStringLiteral("applicable"), int(pick.assessed.size()));
    session.addSelectionJson(o);
    printJson(o, io);
}

void printText(const Session &session, const Pick &pick, std::uint64_t seed, Io &io)
{
    if (pick.chosen < 0) {
        io.out << "no applicable plan\n";
        return;
    }
    const PlanAssessment &a = pick.assessed[pick.chosen];
    io.out << session.planName(a.applicable) << " (variant " << a.applicable.variant + 1 << ", "
           << bindingText(session.coach->bindingOf(a.applicable, session.world))
           << "), probability " << QString::number(a.probability, 'f', 4) << ", one of "
           << pick.assessed.size() << " applicable plan(s), seed " << seed << '\n';
    if (const QString how = session.selectionText(); !how.isEmpty())
        io.out << how << '\n';
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    SessionOptions options;
    const QCommandLineOption seedOption(
        QStringLiteral("seed"),
        QStringLiteral("Seed of the draw; the same seed gives the same pick "
                       "(default: a random seed, printed)."),
        QStringLiteral("N"));
    parser.addOption(options.json);
    parser.addOption(seedOption);
    options.addMemoryOptions(parser, SessionOptions::Coaching::Adaptive);
    if (const int code = options.parse(parser, self, args, io); code >= 0)
        return code;
    std::uint64_t seed =
        QRandomGenerator::system()->generate64() >> 11; // fits a JSON number exactly
    if (parser.isSet(seedOption)) {
        QString error;
        const auto given = parseSeed(parser.value(seedOption), &error);
        if (!given)
            return usageError(self, error, io);
        seed = *given;
    }
    const auto session = options.open(parser, io);
    if (!session)
        return InvalidInput;
    const Pick picked = pick(*session->coach, session->world, seed);
    if (options.isJson(parser))
        printJsonResult(*session, picked, seed, io);
    else
        printText(*session, picked, seed, io);
    return Done;
}

} // namespace

Command pickCommand()
{
    return makeCommand(
        QStringLiteral("pick"),
        QStringLiteral(
            "PLANBASE SITUATION [--memory M] [--seed N] [--success-factor F] [--failure-factor F] "
            "[--selection proportional|thompson|greedy-mode] [--context] "
            "[--discount G] [--detect-change] [--sharpen N] [--samples N] [--adaptive] [--json]"),
        QStringLiteral("Draw one applicable plan in proportion to its probability (or by "
                       "the --selection rule)."),
        run);
}

} // namespace sc::cli
