// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"
#include "inputs.h"
#include "session.h"

#include "engine/opponentprofile.h"
#include "engine/simulator.h"

#include <QJsonArray>

namespace sc::cli {

namespace {

/// How fast the policy learns (--stats): the adaptation benchmark's numbers.
QJsonObject learningJson(const SimulationReport &report)
{
    constexpr int kWindow = 20;
    const int end = report.episodes;
    QJsonObject o{{QStringLiteral("last100_rate"), report.rateOver(end - 100, end)},
                  {QStringLiteral("episodes_to_90"),
                   report.episodesToReach(0.9 * report.oracleRate, 0, kWindow)}};
    if (report.switchAt >= 0)
        o.insert(QStringLiteral("recovery"),
                 report.episodesToReach(0.9 * report.oracleRateAfter, report.switchAt, kWindow));
    return o;
}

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
    const QCommandLineOption switchToOption(
        QStringLiteral("switch-to"),
        QStringLiteral("An opponent that changes: from episode --switch-at on, PROFILE plays."),
        QStringLiteral("PROFILE"));
    const QCommandLineOption switchAtOption(
        QStringLiteral("switch-at"),
        QStringLiteral("Episodes played against --opponent before --switch-to takes over "
                       "(default: half of --episodes)."),
        QStringLiteral("N"));
    const QCommandLineOption statsOption(
        QStringLiteral("stats"),
        QStringLiteral("Also report how fast the policy learns: the rate over the last 100 "
                       "episodes, episodes until a 20-episode moving rate reaches 0.9 x the "
                       "oracle's, and after a switch the episodes to recover."));
    for (const auto &o : {opponentOption, episodesOption, seedOption, policyOption, json,
                          switchToOption, switchAtOption, statsOption})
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
    const std::optional<CoachOptions> options = memory.options(parser, &error);
    if (!options)
        return usageError(self, error, io);
    if (parser.isSet(switchAtOption) && !parser.isSet(switchToOption))
        return usageError(self, QStringLiteral("--switch-at needs --switch-to"), io);
    qint64 switchAt = episodes / 2;
    if (parser.isSet(switchAtOption)) {
        const auto n =
            parseCount(parser.value(switchAtOption), QStringLiteral("switch-at"), 0, &error);
        if (!n)
            return usageError(self, error, io);
        switchAt = std::min(*n, episodes);
    }
    const QStringList pos = parser.positionalArguments();
    const auto session = Session::open(pos[0], pos[1], parser.value(memory.memory), io);
    OpponentReadResult opponent = readOpponentFile(parser.value(opponentOption));
    for (const Diagnostic &d : opponent.diagnostics)
        io.err << d.toString() << '\n';
    OpponentReadResult switchTo;
    if (parser.isSet(switchToOption)) {
        switchTo = readOpponentFile(parser.value(switchToOption));
        for (const Diagnostic &d : switchTo.diagnostics)
            io.err << d.toString() << '\n';
        if (!switchTo.profile)
            return InvalidInput;
    }
    if (!session || !opponent.profile)
        return InvalidInput;
    session->coach->setOptions(*options);

    Simulator simulator(*session->coach, session->situation, std::move(*opponent.profile));
    if (switchTo.profile)
        simulator.setSwitch(std::move(*switchTo.profile), int(switchAt));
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
        QJsonObject result{{QStringLiteral("episodes"), report.episodes},
                           {QStringLiteral("policy"), policyName(report.policy)},
                           {QStringLiteral("successes"), report.successes},
                           {QStringLiteral("success_rate"), report.successRate()},
                           {QStringLiteral("oracle_rate"), report.oracleRate},
                           {QStringLiteral("windows"), windows},
                           {QStringLiteral("plans"), plans}};
        if (report.policy == SimulationPolicy::Coach)
            session->addSelectionJson(result);
        if (report.switchAt >= 0) {
            result.insert(QStringLiteral("switch_at"), report.switchAt);
            result.insert(QStringLiteral("oracle_rate_after"), report.oracleRateAfter);
        }
        if (parser.isSet(statsOption))
            result.insert(QStringLiteral("learning"), learningJson(report));
        printJson(result, io);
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
    if (report.switchAt >= 0)
        io.out << "\nopponent switched after " << report.switchAt
               << " episodes; best plan's true rate then "
               << QString::number(report.oracleRateAfter, 'f', 3) << '\n';
    if (report.policy == SimulationPolicy::Coach)
        if (const QString how = session->selectionText(); !how.isEmpty())
            io.out << how << '\n';
    if (parser.isSet(statsOption)) {
        const QJsonObject l = learningJson(report);
        io.out << "\nrate over the last 100 episodes "
               << QString::number(l.value(QStringLiteral("last100_rate")).toDouble(), 'f', 3)
               << "; episodes to 0.9 x oracle "
               << l.value(QStringLiteral("episodes_to_90")).toInt();
        if (report.switchAt >= 0)
            io.out << "; after the switch, episodes to recover "
                   << l.value(QStringLiteral("recovery")).toInt();
        io.out << " (-1: never)\n";
    }
    return Done;
}

} // namespace

Command simulateCommand()
{
    Command c{QStringLiteral("simulate"),
              QStringLiteral("PLANBASE SITUATION --opponent PROFILE [--episodes N] [--seed S] "
                             "[--policy coach|uniform|weights|oracle] [--memory M] "
                             "[--selection proportional|thompson|greedy-mode] [--context] "
                             "[--discount G] [--adaptive] [--switch-to PROFILE [--switch-at N]] "
                             "[--stats] [--json]"),
              QStringLiteral("Play executions against a simulated opponent, learning as it goes."),
              {}};
    c.run = [c](const QStringList &args, Io &io) { return run(c, args, io); };
    return c;
}

} // namespace sc::cli
