// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/commands.h"
#include "app/coach/inputs.h"
#include "app/coach/sessionoptions.h"

#include "engine/applicability/explanation.h"
#include "engine/selection/coachmap.h"

#include <QFile>
#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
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
        std::min(sorted.size() - 1, std::size_t(std::lround(p * double(sorted.size() - 1))));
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

/// The explanations of every plan that is not applicable (docs/formats.md, "Why a plan is not
/// applicable") and the Coach map of 80 regions (docs/formats.md, "What would the Coach pick
/// here"), @p n runs each from the situation as loaded.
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

/// The command line of `coach bench`, read and checked.
struct BenchArgs
{
    qint64 iterations = 10000;
    bool plain = false;
    CheckOptions checks;
};

/// What one cycle outside the clock counts, and the timed cycles.
struct CycleTimings
{
    CheckStats stats;
    std::size_t possible = 0;
    std::size_t applicable = 0;
    std::vector<double> sorted; ///< each cycle's time, us, ascending
    double mean = 0;
    int picks = 0;

    double median() const { return percentile(sorted, 0.5); }
    double p99() const { return percentile(sorted, 0.99); }
};

/// Reads --iterations, --plain and --node-budget; an error message, or empty.
QString readArgs(const QCommandLineParser &parser, const QCommandLineOption &iterations,
                 const QCommandLineOption &plain, const QCommandLineOption &budget, BenchArgs &a)
{
    QString error;
    if (parser.isSet(iterations)) {
        const auto n =
            parseCount(parser.value(iterations), QStringLiteral("iterations"), 1, &error);
        if (!n)
            return error;
        a.iterations = *n;
    }
    a.plain = parser.isSet(plain);
    a.checks.prune = !a.plain;
    if (a.plain) // the paper's search, for comparison: unbounded
        a.checks.nodeBudget = 0;
    if (parser.isSet(budget)) {
        const auto n = parseCount(parser.value(budget), QStringLiteral("node-budget"), 0, &error);
        if (!n)
            return error;
        a.checks.nodeBudget = std::uint64_t(*n);
    }
    return {};
}

/// @p iterations whole selection cycles from the situation as loaded.
CycleTimings timeCycles(const Coach &coach, const Situation &situation, qint64 iterations)
{
    CycleTimings out;
    // One cycle outside the clock, to count what it does.
    const World first = coach.prepare(situation);
    out.possible = coach.possiblyApplicable(first).size();
    out.applicable = coach.applicable(first, &out.stats).size();

    std::vector<ApplicablePlan> plans;
    std::vector<PlanAssessment> assessed;
    std::vector<double> &times = out.sorted;
    times.reserve(std::size_t(std::min<qint64>(iterations, 100'000'000)));
    Rng rng(1);
    for (qint64 i = 0; i < iterations; ++i) {
        const auto t0 = Clock::now();
        const World world = coach.prepare(situation);
        coach.applicable(world, plans);
        coach.assess(plans, assessed);
        out.picks += Coach::draw(assessed, rng) >= 0;
        const auto t1 = Clock::now();
        times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    std::sort(times.begin(), times.end());
    out.mean = std::accumulate(times.begin(), times.end(), 0.0) / double(times.size());
    return out;
}

/// Everything `coach bench` measured.
struct Measured
{
    const Coach &coach;
    const BenchArgs &args;
    CycleTimings cycles;
    ExtraTimings extra;
    double loadMs = 0;
    double rss = 0;
};

/// A timing for JSON, to 3 decimals (1 ns of a time in us): the sums and
/// divisions behind it leave float noise (0.8679400000000018) below that.
double json3(double value)
{
    return std::round(value * 1000.0) / 1000.0;
}

void printJsonResult(const Measured &m, Io &io)
{
    const CycleTimings &c = m.cycles;
    const ExtraTimings &x = m.extra;
    QJsonArray exhausted;
    for (int p : c.stats.exhaustedPlans)
        exhausted.append(m.coach.planbase().plans[p].name);
    printJson(
        {{QStringLiteral("iterations"), m.args.iterations},
         {QStringLiteral("plans"), int(m.coach.planbase().plans.size())},
         {QStringLiteral("possibly_applicable"), qint64(c.possible)},
         {QStringLiteral("applicable"), qint64(c.applicable)},
         {QStringLiteral("median_us"), json3(c.median())},
         {QStringLiteral("mean_us"), json3(c.mean)},
         {QStringLiteral("p99_us"), json3(c.p99())},
         {QStringLiteral("min_us"), json3(c.sorted.front())},
         {QStringLiteral("max_us"), json3(c.sorted.back())},
         {QStringLiteral("check"),
          m.args.plain ? QStringLiteral("plain") : QStringLiteral("pruned")},
         {QStringLiteral("check_nodes"), qint64(c.stats.nodes)},
         {QStringLiteral("check_evaluations"), qint64(c.stats.checks)},
         {QStringLiteral("node_budget"), qint64(m.args.checks.nodeBudget)},
         {QStringLiteral("budget_exhausted"), qint64(c.stats.budgetExhausted)},
         {QStringLiteral("budget_exhausted_plans"), exhausted},
         {QStringLiteral("load_ms"), json3(m.loadMs)},
         {QStringLiteral("peak_rss_mib"), json3(m.rss)},
         {QStringLiteral("picks"), c.picks},
         {QStringLiteral("explained"), qint64(x.explained)},
         {QStringLiteral("explain_us"), json3(x.explain.median)},
         {QStringLiteral("explain_p99_us"), json3(x.explain.p99)},
         {QStringLiteral("map_us"), x.mappable ? QJsonValue(json3(x.map.median)) : QJsonValue()},
         {QStringLiteral("map_p99_us"), x.mappable ? QJsonValue(json3(x.map.p99)) : QJsonValue()}},
        io);
}

void printText(const Measured &m, Io &io)
{
    const CycleTimings &c = m.cycles;
    const ExtraTimings &x = m.extra;
    io.out << "plans: " << m.coach.planbase().plans.size()
           << ", possibly applicable: " << c.possible << ", applicable: " << c.applicable << " ("
           << c.stats.nodes << " search nodes, " << c.stats.checks
           << " geometric checks per cycle)\n";
    if (c.stats.budgetExhausted)
        io.out << "search budget (" << m.args.checks.nodeBudget << " per plan) exhausted by "
               << c.stats.budgetExhausted
               << " plan(s), counted not applicable: " << planNames(m.coach, c.stats.exhaustedPlans)
               << '\n';
    io.out << "selection cycle over " << m.args.iterations << " iterations: median "
           << QString::number(c.median(), 'f', 2) << " us, mean " << QString::number(c.mean, 'f', 2)
           << " us, p99 " << QString::number(c.p99(), 'f', 2) << " us, max "
           << QString::number(c.sorted.back(), 'f', 2) << " us\n"
           << "planbase load: " << QString::number(m.loadMs, 'f', 1)
           << " ms, peak resident: " << QString::number(m.rss, 'f', 1) << " MiB\n"
           << "explain " << x.explained << " plan(s) that are not applicable: median "
           << QString::number(x.explain.median, 'f', 1) << " us, p99 "
           << QString::number(x.explain.p99, 'f', 1) << " us\n";
    if (x.mappable)
        io.out << "coach map of " << kRegionCount << " regions: median "
               << QString::number(x.map.median, 'f', 1) << " us, p99 "
               << QString::number(x.map.p99, 'f', 1) << " us\n";
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    SessionOptions options(QStringLiteral("Print the figures as JSON."));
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
    parser.addOptions({options.json, iterationsOption, plainOption, budgetOption});
    options.addMemoryOptions(parser, SessionOptions::Coaching::MemoryOnly);
    if (const int code = options.parse(parser, self, args, io); code >= 0)
        return code;
    BenchArgs a;
    if (const QString error = readArgs(parser, iterationsOption, plainOption, budgetOption, a);
        !error.isEmpty())
        return usageError(self, error, io);
    const auto session = options.open(parser, io, a.checks);
    if (!session)
        return InvalidInput;

    const Coach &coach = *session->coach;
    Measured m{coach, a, timeCycles(coach, session->situation, a.iterations), {}, 0, 0};
    m.loadMs = double(session->loadMicroseconds) / 1000.0;
    m.rss = peakResidentMiB();
    m.extra = timeExplainAndMap(coach, session->situation, std::max<qint64>(1, a.iterations / 10));
    if (options.isJson(parser))
        printJsonResult(m, io);
    else
        printText(m, io);
    return Done;
}

} // namespace

Command benchCommand()
{
    return makeCommand(
        QStringLiteral("bench"),
        QStringLiteral(
            "PLANBASE SITUATION [--memory M] [--iterations N] [--plain] [--node-budget N] "
            "[--json]"),
        QStringLiteral(
            "Time whole selection cycles (possibly applicable, applicable, assessment, pick)."),
        run);
}

} // namespace sc::cli
