// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"
#include "inputs.h"
#include "session.h"

#include "engine/coachmap.h"
#include "engine/explanation.h"

#include <QFile>
#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <numeric>

namespace sc::cli {

namespace {

using Clock = std::chrono::steady_clock;

/// Median and 99th percentile, in microseconds, of @p n runs of @p work.
struct Timing
{
    double median = 0;
    double p99 = 0;
};

/// Peak resident set size of this process in MiB, from /proc (0 elsewhere).
double peakResidentMiB()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return 0;
    for (const QByteArray &line : status.readAll().split('\n'))
        if (line.startsWith("VmHWM:"))
            return line.mid(6).trimmed().split(' ').constFirst().toDouble() / 1024.0;
    return 0;
}

QString planNames(const Coach &coach, const std::vector<int> &plans)
{
    QStringList names;
    for (int p : plans)
        names << coach.planbase().plans[p].name;
    if (names.size() > 10)
        names = names.mid(0, 10) << QStringLiteral("...");
    return names.join(QStringLiteral(", "));
}

double percentile(const std::vector<double> &sorted, double p)
{
    const std::size_t i =
        std::min(sorted.size() - 1, std::size_t(p * double(sorted.size() - 1) + 0.5));
    return sorted[i];
}

template <class Work> Timing timeRuns(qint64 n, Work work)
{
    std::vector<double> times;
    times.reserve(std::size_t(n));
    for (qint64 i = 0; i < n; ++i) {
        const auto t0 = Clock::now();
        work();
        times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
    if (times.empty())
        return {};
    std::sort(times.begin(), times.end());
    return {percentile(times, 0.5), percentile(times, 0.99)};
}

struct ExtraTimings
{
    Timing explain;
    Timing map;
    std::size_t explained = 0;
    bool mappable = false;
};

/// The explanations of every plan that is not applicable (contract §9) and
/// the Coach map of 80 regions (§8), @p n runs each from the situation as
/// loaded.
ExtraTimings timeExplainAndMap(const Coach &coach, const Situation &situation, qint64 n)
{
    ExtraTimings out;
    std::vector<ApplicablePlan> plans;
    out.explain = timeRuns(n, [&] {
        const World world = coach.prepare(situation);
        coach.applicable(world, plans);
        out.explained = explainNotApplicable(coach, world, plans).size();
    });
    out.mappable = situation.ballCarrierIndex() >= 0;
    std::optional<CoachMap> last;
    out.map = timeRuns(out.mappable ? n : 0, [&] {
        QString error;
        last = computeCoachMap(coach, situation, &error);
    });
    return out;
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"),
                                  QStringLiteral("Print the figures as JSON."));
    const QCommandLineOption iterationsOption(
        QStringLiteral("iterations"), QStringLiteral("Selection cycles to time (default 10000)."),
        QStringLiteral("N"));
    const QCommandLineOption plainOption(
        QStringLiteral("plain"),
        QStringLiteral("Check consistency with the paper's plain backtracking, "
                       "without pruning (for comparison)."));
    const QCommandLineOption budgetOption(
        QStringLiteral("node-budget"),
        QStringLiteral("Search budget per plan and cycle (default %1; 0: none; "
                       "--plain: none unless given).")
            .arg(CheckOptions::kDefaultNodeBudget),
        QStringLiteral("N"));
    parser.addOption(json);
    parser.addOption(iterationsOption);
    parser.addOption(plainOption);
    parser.addOption(budgetOption);
    MemoryOptions memory;
    memory.addTo(parser, false);
    addPlanbaseAndSituation(parser);
    if (const int code = parseArguments(parser, self, args, io, 2, 2); code >= 0)
        return code;
    qint64 iterations = 10000;
    if (parser.isSet(iterationsOption)) {
        QString error;
        const auto n =
            parseCount(parser.value(iterationsOption), QStringLiteral("iterations"), 1, &error);
        if (!n)
            return usageError(self, error, io);
        iterations = *n;
    }
    CheckOptions options;
    options.prune = !parser.isSet(plainOption);
    if (!options.prune) // the paper's search, for comparison: unbounded
        options.nodeBudget = 0;
    if (parser.isSet(budgetOption)) {
        QString error;
        const auto n =
            parseCount(parser.value(budgetOption), QStringLiteral("node-budget"), 0, &error);
        if (!n)
            return usageError(self, error, io);
        options.nodeBudget = std::uint64_t(*n);
    }
    const QStringList pos = parser.positionalArguments();
    const auto session = Session::open(pos[0], pos[1], parser.value(memory.memory), io, options);
    if (!session)
        return InvalidInput;
    const Coach &coach = *session->coach;

    // One cycle outside the clock, to count what it does.
    CheckStats stats;
    const World first = coach.prepare(session->situation);
    const std::size_t possible = coach.possiblyApplicable(first).size();
    const std::size_t applicable = coach.applicable(first, &stats).size();

    std::vector<ApplicablePlan> plans;
    std::vector<PlanAssessment> assessed;
    std::vector<double> times;
    times.reserve(std::size_t(std::min<qint64>(iterations, 100'000'000)));
    Rng rng(1);
    int picks = 0;
    for (qint64 i = 0; i < iterations; ++i) {
        const auto t0 = Clock::now();
        const World world = coach.prepare(session->situation);
        coach.applicable(world, plans);
        coach.assess(plans, assessed);
        picks += Coach::draw(assessed, rng) >= 0;
        const auto t1 = Clock::now();
        times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    std::sort(times.begin(), times.end());
    const double mean = std::accumulate(times.begin(), times.end(), 0.0) / double(times.size());
    const double median = percentile(times, 0.5);
    const double p99 = percentile(times, 0.99);
    const double loadMs = double(session->loadMicroseconds) / 1000.0;
    const double rss = peakResidentMiB();
    const int planCount = int(coach.planbase().plans.size());
    QJsonArray exhausted;
    for (int p : stats.exhaustedPlans)
        exhausted.append(coach.planbase().plans[p].name);

    const ExtraTimings extra =
        timeExplainAndMap(coach, session->situation, std::max<qint64>(1, iterations / 10));
    const Timing &explain = extra.explain;
    const Timing &map = extra.map;
    const std::size_t explained = extra.explained;
    const bool mappable = extra.mappable;

    if (parser.isSet(json)) {
        printJson({{QStringLiteral("iterations"), iterations},
                   {QStringLiteral("plans"), planCount},
                   {QStringLiteral("possibly_applicable"), qint64(possible)},
                   {QStringLiteral("applicable"), qint64(applicable)},
                   {QStringLiteral("median_us"), median},
                   {QStringLiteral("mean_us"), mean},
                   {QStringLiteral("p99_us"), p99},
                   {QStringLiteral("min_us"), times.front()},
                   {QStringLiteral("max_us"), times.back()},
                   {QStringLiteral("check"),
                    parser.isSet(plainOption) ? QStringLiteral("plain") : QStringLiteral("pruned")},
                   {QStringLiteral("check_nodes"), qint64(stats.nodes)},
                   {QStringLiteral("check_evaluations"), qint64(stats.checks)},
                   {QStringLiteral("node_budget"), qint64(options.nodeBudget)},
                   {QStringLiteral("budget_exhausted"), qint64(stats.budgetExhausted)},
                   {QStringLiteral("budget_exhausted_plans"), exhausted},
                   {QStringLiteral("load_ms"), loadMs},
                   {QStringLiteral("peak_rss_mib"), rss},
                   {QStringLiteral("picks"), picks},
                   {QStringLiteral("explained"), qint64(explained)},
                   {QStringLiteral("explain_us"), explain.median},
                   {QStringLiteral("explain_p99_us"), explain.p99},
                   {QStringLiteral("map_us"), mappable ? QJsonValue(map.median) : QJsonValue()},
                   {QStringLiteral("map_p99_us"), mappable ? QJsonValue(map.p99) : QJsonValue()}},
                  io);
        return Done;
    }
    io.out << "plans: " << planCount << ", possibly applicable: " << possible
           << ", applicable: " << applicable << " (" << stats.nodes << " search nodes, "
           << stats.checks << " geometric checks per cycle)\n";
    if (stats.budgetExhausted)
        io.out << "search budget (" << options.nodeBudget << " per plan) exhausted by "
               << stats.budgetExhausted
               << " plan(s), counted not applicable: " << planNames(coach, stats.exhaustedPlans)
               << '\n';
    io.out << "selection cycle over " << iterations << " iterations: median "
           << QString::number(median, 'f', 2) << " us, mean " << QString::number(mean, 'f', 2)
           << " us, p99 " << QString::number(p99, 'f', 2) << " us, max "
           << QString::number(times.back(), 'f', 2) << " us\n"
           << "planbase load: " << QString::number(loadMs, 'f', 1)
           << " ms, peak resident: " << QString::number(rss, 'f', 1) << " MiB\n"
           << "explain " << explained << " plan(s) that are not applicable: median "
           << QString::number(explain.median, 'f', 1) << " us, p99 "
           << QString::number(explain.p99, 'f', 1) << " us\n";
    if (mappable)
        io.out << "coach map of " << kRegionCount << " regions: median "
               << QString::number(map.median, 'f', 1) << " us, p99 "
               << QString::number(map.p99, 'f', 1) << " us\n";
    return Done;
}

} // namespace

Command benchCommand()
{
    Command c{
        QStringLiteral("bench"),
        QStringLiteral(
            "PLANBASE SITUATION [--memory M] [--iterations N] [--plain] [--node-budget N] "
            "[--json]"),
        QStringLiteral(
            "Time whole selection cycles (possibly applicable, applicable, assessment, pick)."),
        {},
        {}};
    c.run = [c](const QStringList &args, Io &io) { return run(c, args, io); };
    return c;
}

} // namespace sc::cli
