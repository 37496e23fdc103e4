// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/commands.h"
#include "app/coach/inputs.h"
#include "app/coach/sessionoptions.h"
#include "app/coach/simcommands.h"

#include "engine/execution/simulator.h"
#include "engine/model/opponentprofile.h"

#include <QJsonArray>

#include <algorithm>
#include <array>
#include <vector>

namespace sc::cli {

namespace {

/// The command line of `coach simulate`, read and checked.
struct SimulateArgs
{
    qint64 episodes = 500;
    std::uint64_t seed = 1;
    qint64 runs = 1;
    SimulationPolicy policy = SimulationPolicy::Coach;
    qint64 switchAt = -1;
    bool stats = false;
    bool json = false;
    bool physics = false; ///< outcomes from physics (coach-sim), not the rules
};

/// How fast the policy learns (--stats): the adaptation benchmark's numbers.
/// `*_expected` are the chosen plans' true probabilities, free of the
/// outcomes' coin flips.
QJsonObject learningJson(const SimulationReport &report)
{
    constexpr int kWindow = 20;
    const int end = report.episodes;
    QJsonObject o{{QStringLiteral("last100_rate"), report.rateOver(end - 100, end)},
                  {QStringLiteral("last100_expected"), report.expectedRateOver(end - 100, end)},
                  {QStringLiteral("episodes_to_90"),
                   report.episodesToReach(0.9 * report.oracleRate, 0, kWindow)}};
    if (report.switchAt >= 0)
        o.insert(QStringLiteral("recovery"),
                 report.episodesToReach(0.9 * report.oracleRateAfter, report.switchAt, kWindow));
    return o;
}

QJsonObject reportJson(const SimulationReport &report, const Session &session,
                       const SimulateArgs &args)
{
    const Planbase &pb = session.coach->planbase();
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
                       {QStringLiteral("windows"), windows},
                       {QStringLiteral("plans"), plans}};
    // Physics has no true rates to be best of.
    if (!args.physics)
        result.insert(QStringLiteral("oracle_rate"), report.oracleRate);
    if (isCoachPolicy(report.policy))
        session.addSelectionJson(result);
    if (report.switchAt >= 0) {
        result.insert(QStringLiteral("switch_at"), report.switchAt);
        result.insert(QStringLiteral("oracle_rate_after"), report.oracleRateAfter);
    }
    if (args.stats)
        result.insert(QStringLiteral("learning"), learningJson(report));
    if (args.runs > 1)
        result.insert(QStringLiteral("seed"), QString::number(args.seed));
    return result;
}

void printReport(const SimulationReport &report, const Session &session, const SimulateArgs &args,
                 Io &io)
{
    const Planbase &pb = session.coach->planbase();
    io.out << report.episodes << " episodes, policy " << policyName(report.policy) << ": "
           << report.successes << " successes, rate "
           << QString::number(report.successRate(), 'f', 3);
    if (args.physics)
        io.out << " (played in physics)";
    else
        io.out << " (best plan's true rate " << QString::number(report.oracleRate, 'f', 3) << ')';
    io.out << "\nwindows:";
    for (double w : report.windows)
        io.out << ' ' << QString::number(w, 'f', 3);
    // Each column as wide as its widest cell: names to the left, numbers to the right.
    std::vector<QStringList> rows{{QStringLiteral("plan"), QStringLiteral("true probability"),
                                   QStringLiteral("chosen"), QStringLiteral("successes")}};
    for (const auto &p : report.plans)
        rows.push_back({pb.plans[p.plan].name, QString::number(p.trueProbability, 'f', 3),
                        QString::number(p.chosen), QString::number(p.successes)});
    std::array<qsizetype, 4> width{};
    for (const QStringList &row : rows)
        for (qsizetype c = 0; c < 4; ++c)
            width[c] = std::max(width[c], row[c].size());
    io.out << "\n\n";
    for (const QStringList &row : rows) {
        io.out << row[0].leftJustified(width[0]);
        for (qsizetype c = 1; c < 4; ++c)
            io.out << "  " << row[c].rightJustified(width[c]);
        io.out << '\n';
    }
    if (report.switchAt >= 0)
        io.out << "\nopponent switched after " << report.switchAt
               << " episodes; best plan's true rate then "
               << QString::number(report.oracleRateAfter, 'f', 3) << '\n';
    if (isCoachPolicy(report.policy))
        if (const QString how = session.selectionText(); !how.isEmpty())
            io.out << how << '\n';
    if (!args.stats)
        return;
    const QJsonObject l = learningJson(report);
    io.out << "\nrate over the last 100 episodes "
           << QString::number(l.value(QStringLiteral("last100_rate")).toDouble(), 'f', 3)
           << " (expected "
           << QString::number(l.value(QStringLiteral("last100_expected")).toDouble(), 'f', 3)
           << "); episodes to 0.9 x oracle " << l.value(QStringLiteral("episodes_to_90")).toInt();
    if (report.switchAt >= 0)
        io.out << "; after the switch, episodes to recover "
               << l.value(QStringLiteral("recovery")).toInt();
    io.out << " (-1: never)\n";
}

/// The options of `coach simulate` but the shared ones, in --help order.
struct SimulateOptions
{
    QCommandLineOption opponent{QStringLiteral("opponent"),
                                QStringLiteral("The simulated opponent profile."),
                                QStringLiteral("PROFILE")};
    QCommandLineOption switchTo{
        QStringLiteral("switch-to"),
        QStringLiteral("An opponent that changes: from episode --switch-at on, PROFILE plays."),
        QStringLiteral("PROFILE")};
    QCommandLineOption stats{
        QStringLiteral("stats"),
        QStringLiteral("Also report how fast the policy learns: the rate over the last 100 "
                       "episodes, episodes until a 20-episode moving rate reaches 0.9 x the "
                       "oracle's, and after a switch the episodes to recover.")};
    QCommandLineOption episodes{QStringLiteral("episodes"),
                                QStringLiteral("Executions to play (default 500)."),
                                QStringLiteral("N")};
    QCommandLineOption seed{QStringLiteral("seed"),
                            QStringLiteral("Seed of the simulation (default 1)."),
                            QStringLiteral("S")};
    QCommandLineOption policy{QStringLiteral("policy"),
                              QStringLiteral("coach (default), uniform, weights, oracle or commit "
                                             "(a benchmark reference: coach, but always its best "
                                             "score in the last 100 episodes)."),
                              QStringLiteral("POLICY")};
    QCommandLineOption switchAt{
        QStringLiteral("switch-at"),
        QStringLiteral("Episodes played against --opponent before --switch-to takes over "
                       "(default: half of --episodes)."),
        QStringLiteral("N")};
    QCommandLineOption physics{
        QStringLiteral("physics"),
        QStringLiteral("Play each episode in the physics simulator as `coach play` does, instead "
                       "of drawing outcomes from the opponent's rules (its <defence> plays).")};
    QCommandLineOption runs{
        QStringLiteral("runs"),
        QStringLiteral("Independent runs with seeds S, S+1, ..., each from the starting memory "
                       "(default 1); with --json a list of their reports."),
        QStringLiteral("K")};

    void addTo(QCommandLineParser &parser, SessionOptions &session) const
    {
        for (const auto &o : {opponent, session.json, switchTo, stats, episodes, seed, policy,
                              switchAt, runs, physics})
            parser.addOption(o);
        session.addMemoryOptions(parser, SessionOptions::Coaching::Adaptive);
    }
};

/// Reads --episodes, --seed, --policy and --runs; an error message, or empty.
QString readNumbers(const QCommandLineParser &parser, const SimulateOptions &o, SimulateArgs &args)
{
    QString error =
        readEpisodesAndSeed(parser, o.episodes, o.seed, 100'000'000, args.episodes, args.seed);
    if (!error.isEmpty())
        return error;
    if (parser.isSet(o.policy)) {
        const auto p = parsePolicy(parser.value(o.policy));
        if (!p)
            return QStringLiteral(
                       "--policy takes coach, uniform, weights, oracle or commit, not '%1'")
                .arg(parser.value(o.policy));
        args.policy = *p;
    }
    if (parser.isSet(o.runs)) {
        const auto n = parseCount(parser.value(o.runs), QStringLiteral("runs"), 1, &error);
        if (!n || *n > 10'000)
            return n ? QStringLiteral("--runs takes at most 10000") : error;
        args.runs = *n;
    }
    return {};
}

/// Reads the command line past its parsing into @p args (the Coach's
/// options into @p session); an error message, or empty.
QString readArgs(const QCommandLineParser &parser, const SimulateOptions &o,
                 SessionOptions &session, SimulateArgs &args)
{
    if (!parser.isSet(o.opponent))
        return QStringLiteral("--opponent is required");
    if (parser.isSet(o.switchAt) && !parser.isSet(o.switchTo))
        return QStringLiteral("--switch-at needs --switch-to");
    if (QString error = readNumbers(parser, o, args); !error.isEmpty())
        return error;
    if (QString error = session.readCoachOptions(parser); !error.isEmpty())
        return error;
    if (parser.isSet(o.switchAt)) {
        QString error;
        const auto n = parseCount(parser.value(o.switchAt), QStringLiteral("switch-at"), 0, &error);
        if (!n)
            return error;
        args.switchAt = std::min(*n, args.episodes);
    }
    args.stats = parser.isSet(o.stats);
    args.json = session.isJson(parser);
    args.physics = parser.isSet(o.physics);
    if (args.physics && (parser.isSet(o.switchTo) || args.stats))
        return QStringLiteral("--physics takes neither --switch-to nor --stats");
    if (args.physics && args.policy == SimulationPolicy::Oracle)
        return QStringLiteral("--physics has no oracle: the true rates are the rules'");
    if (parser.isSet(o.switchTo) && args.switchAt < 0)
        args.switchAt = args.episodes / 2;
    return {};
}

/// The opponent and, with --switch-to, the one it changes into; nullopt,
/// after printing every diagnostic, when either cannot be read.
std::optional<std::vector<OpponentProfile>> loadProfiles(const QCommandLineParser &parser,
                                                         const SimulateOptions &o, Io &io)
{
    std::vector<OpponentReadResult> read{readOpponentFile(parser.value(o.opponent))};
    if (parser.isSet(o.switchTo))
        read.push_back(readOpponentFile(parser.value(o.switchTo)));
    bool ok = true;
    for (const OpponentReadResult &p : read) {
        for (const Diagnostic &d : p.diagnostics)
            io.err << d.toString() << '\n';
        ok = ok && p.value;
    }
    if (!ok)
        return std::nullopt;
    std::vector<OpponentProfile> profiles;
    profiles.reserve(read.size());
    for (OpponentReadResult &p : read)
        profiles.push_back(std::move(*p.value));
    return profiles;
}

/// Plays --runs runs with seeds S, S+1, ..., each from the starting
/// memory, and prints their reports (with --json a list past one run).
void playRuns(Simulator &simulator, Session &session, SimulateArgs a, Io &io)
{
    const CoachMemory start = session.coach->memory();
    QJsonArray reports;
    const std::uint64_t firstSeed = a.seed;
    for (qint64 r = 0; r < a.runs; ++r, ++a.seed) {
        session.coach->setMemory(start);
        const SimulationReport report = simulator.run(a.policy, int(a.episodes), a.seed);
        if (a.json)
            reports.append(reportJson(report, session, a));
        else if (report.plans.empty())
            io.out << "no applicable plan in this situation: nothing to simulate\n";
        else
            printReport(report, session, a, io);
        if (report.plans.empty())
            break;
        if (!a.json && r + 1 < a.runs)
            io.out << "\n-- seed " << a.seed + 1 << '\n';
    }
    if (a.json)
        printJson(a.runs > 1
                      ? QJsonObject{{QStringLiteral("runs"), reports},
                                    {QStringLiteral("first_seed"), QString::number(firstSeed)}}
                      : reports.first().toObject(),
                  io);
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    SessionOptions options;
    const SimulateOptions o;
    o.addTo(parser, options);
    if (const int code = options.parsePlanbaseAndSituation(
            parser, self, args, io, QStringLiteral("The situation every episode starts from."));
        code >= 0)
        return code;
    SimulateArgs a;
    if (const QString error = readArgs(parser, o, options, a); !error.isEmpty())
        return usageError(self, error, io);

    const auto session = options.open(parser, io);
    auto profiles = loadProfiles(parser, o, io);
    if (!session || !profiles)
        return InvalidInput;
    if (a.physics && !simCommands().physics) {
        io.err << "coach " << self.name << ": this program has no physics; --physics runs in "
               << kSimProgram << '\n';
        return InvalidInput;
    }
    const OpponentProfile opponent = profiles->front();
    Simulator simulator(*session->coach, session->situation, std::move(profiles->front()));
    if (a.physics)
        simulator.setOutcomeSource(
            simCommands().physics(*session->coach, session->situation, opponent, simulator));
    if (profiles->size() > 1)
        simulator.setSwitch(profiles->back(), int(a.switchAt));
    simulator.setRecordChosen(a.stats);
    playRuns(simulator, *session, a, io);
    return Done;
}

} // namespace

Command simulateCommand()
{
    Command c = makeCommand(
        QStringLiteral("simulate"),
        QStringLiteral(
            "PLANBASE SITUATION --opponent PROFILE [--episodes N] [--seed S] "
            "[--policy coach|uniform|weights|oracle|commit] [--memory M] "
            "[--success-factor F] [--failure-factor F] "
            "[--selection proportional|thompson|greedy-mode] [--context] "
            "[--discount G] [--detect-change] [--sharpen N] [--samples N] [--adaptive] "
            "[--switch-to PROFILE [--switch-at N]] [--runs K] [--stats] [--physics] [--json]"),
        QStringLiteral("Play executions against a simulated opponent, learning as it goes."), run);
    // In physics the episodes are coach-sim's to play.
    c.program = [](const QStringList &args) {
        return args.contains(QStringLiteral("--physics")) ? QString::fromLatin1(kSimProgram)
                                                          : QString();
    };
    return c;
}

} // namespace sc::cli
