// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"
#include "inputs.h"
#include "session.h"

#include "engine/opponentprofile.h"
#include "engine/simulator.h"

#include <QJsonArray>

namespace sc::cli {

namespace {

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const QCommandLineOption opponentOption(QStringLiteral("opponent"),
                                            QStringLiteral("The simulated opponent profile."),
                                            QStringLiteral("PROFILE"));
    const QCommandLineOption episodesOption(QStringLiteral("episodes"),
                                            QStringLiteral("Executions to play (default 500)."),
                                            QStringLiteral("N"));
    const QCommandLineOption seedOption(QStringLiteral("seed"),
                                        QStringLiteral("Seed of the simulation (default 1)."),
                                        QStringLiteral("S"));
    const QCommandLineOption policyOption(
        QStringLiteral("policy"), QStringLiteral("coach (default), uniform, weights or oracle."),
        QStringLiteral("POLICY"));
    const QCommandLineOption json(QStringLiteral("json"),
                                  QStringLiteral("Print the result as JSON."));
    for (const auto &o : {opponentOption, episodesOption, seedOption, policyOption, json})
        parser.addOption(o);
    MemoryOptions memory;
    memory.addTo(parser, true);
    addPlanbaseAndSituation(parser, QStringLiteral("The situation every episode starts from."));
    if (const int code = parseArguments(parser, self, args, io, 2, 2); code >= 0)
        return code;
    if (!parser.isSet(opponentOption))
        return usageError(self, QStringLiteral("--opponent is required"), io);
    QString error;
    qint64 episodes = 500;
    if (parser.isSet(episodesOption)) {
        const auto n =
            parseCount(parser.value(episodesOption), QStringLiteral("episodes"), 1, &error);
        if (!n || *n > 100'000'000)
            return usageError(self,
                              n ? QStringLiteral("--episodes takes at most 100000000") : error, io);
        episodes = *n;
    }
    std::uint64_t seed = 1;
    if (parser.isSet(seedOption)) {
        const auto given = parseSeed(parser.value(seedOption), &error);
        if (!given)
            return usageError(self, error, io);
        seed = *given;
    }
    SimulationPolicy policy = SimulationPolicy::Coach;
    if (parser.isSet(policyOption)) {
        const auto p = parsePolicy(parser.value(policyOption));
        if (!p)
            return usageError(
                self,
                QStringLiteral("--policy takes coach, uniform, weights or oracle, not '%1'")
                    .arg(parser.value(policyOption)),
                io);
        policy = *p;
    }
    const std::optional<Factors> factors = memory.factors(parser, &error);
    if (!factors)
        return usageError(self, error, io);
    const QStringList pos = parser.positionalArguments();
    const auto session = Session::open(pos[0], pos[1], parser.value(memory.memory), io);
    OpponentReadResult opponent = readOpponentFile(parser.value(opponentOption));
    for (const Diagnostic &d : opponent.diagnostics)
        io.err << d.toString() << '\n';
    if (!session || !opponent.profile)
        return InvalidInput;
    session->coach->setFactors(*factors);

    Simulator simulator(*session->coach, session->situation, std::move(*opponent.profile));
    const SimulationReport report = simulator.run(policy, int(episodes), seed);
    const Planbase &pb = session->coach->planbase();
    if (parser.isSet(json)) {
        QJsonArray windows;
        for (double w : report.windows)
            windows.append(w);
        QJsonArray plans;
        for (const auto &p : report.plans)
            plans.append(QJsonObject{{QStringLiteral("plan"), pb.plans[p.plan].name},
                                     {QStringLiteral("true_probability"), p.trueProbability},
                                     {QStringLiteral("chosen"), p.chosen},
                                     {QStringLiteral("successes"), p.successes}});
        printJson({{QStringLiteral("episodes"), report.episodes},
                   {QStringLiteral("policy"), policyName(report.policy)},
                   {QStringLiteral("successes"), report.successes},
                   {QStringLiteral("success_rate"), report.successRate()},
                   {QStringLiteral("oracle_rate"), report.oracleRate},
                   {QStringLiteral("windows"), windows},
                   {QStringLiteral("plans"), plans}},
                  io);
        return Done;
    }
    if (report.plans.empty()) {
        io.out << "no applicable plan in this situation: nothing to simulate\n";
        return Done;
    }
    io.out << report.episodes << " episodes, policy " << policyName(report.policy) << ": "
           << report.successes << " successes, rate "
           << QString::number(report.successRate(), 'f', 3) << " (best plan's true rate "
           << QString::number(report.oracleRate, 'f', 3) << ")\nwindows:";
    for (double w : report.windows)
        io.out << ' ' << QString::number(w, 'f', 3);
    io.out << "\n\nplan  true probability  chosen  successes\n";
    for (const auto &p : report.plans)
        io.out << pb.plans[p.plan].name << "  " << QString::number(p.trueProbability, 'f', 3)
               << "  " << p.chosen << "  " << p.successes << '\n';
    return Done;
}

} // namespace

Command simulateCommand()
{
    Command c{QStringLiteral("simulate"),
              QStringLiteral("PLANBASE SITUATION --opponent PROFILE [--episodes N] [--seed S] "
                             "[--policy coach|uniform|weights|oracle] [--memory M] [--json]"),
              QStringLiteral("Play executions against a simulated opponent, learning as it goes."),
              {}};
    c.run = [c](const QStringList &args, Io &io) { return run(c, args, io); };
    return c;
}

} // namespace sc::cli
