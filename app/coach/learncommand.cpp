// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/commands.h"
#include "app/coach/inputs.h"

#include "engine/io/memoryio.h"
#include "engine/io/memorystore.h"
#include "engine/selection/actioncontext.h"
#include "engine/selection/expert.h"

#include <QJsonArray>

namespace sc::cli {

namespace {

/// The options of `coach learn`, in --help order.
struct LearnOptions
{
    QCommandLineOption planbase{QStringLiteral("planbase"),
                                QStringLiteral("The planbase of the plan."),
                                QStringLiteral("PLANBASE")};
    QCommandLineOption plan{QStringLiteral("plan"), QStringLiteral("The plan that was executed."),
                            QStringLiteral("NAME")};
    QCommandLineOption outcome{QStringLiteral("outcome"),
                               QStringLiteral("success, goal-opportunity, failed or aborted."),
                               QStringLiteral("OUTCOME")};
    QCommandLineOption step{QStringLiteral("step"),
                            QStringLiteral("failed: the step that failed; aborted: the last step "
                                           "completed; goal-opportunity: the last step executed "
                                           "(default: every step). 1-based."),
                            QStringLiteral("K")};
    QCommandLineOption action{QStringLiteral("action"),
                              QStringLiteral("failed: the action of the step that failed (1-based, "
                                             "default 1)."),
                              QStringLiteral("J")};
    QCommandLineOption lockTimeout{
        QStringLiteral("lock-timeout"),
        QStringLiteral("How long to wait for another writer of MEMORY (default 10)."),
        QStringLiteral("SECONDS")};
    QCommandLineOption json{jsonOption(QStringLiteral("Print the changed records as JSON."))};

    void addTo(QCommandLineParser &parser) const
    {
        parser.addOptions({planbase, plan, outcome, step, action, lockTimeout, json});
        parser.addPositionalArgument(QStringLiteral("MEMORY"),
                                     QStringLiteral("The coach memory to update in place."));
    }
};

/// The command line, checked.
struct LearnArgs
{
    QString memory;
    QString planbase;
    QString plan;
    Outcome outcome{Outcome::Kind::Success};
    MemoryLockOptions lock;
    bool json = false;
};

/// Reads --outcome, --step and --action into @p outcome; an error message, or empty.
QString readOutcome(const QCommandLineParser &parser, const LearnOptions &o, Outcome &outcome)
{
    const auto kind = Outcome::parseKind(parser.value(o.outcome));
    if (!kind)
        return QStringLiteral(
                   "--outcome takes success, goal-opportunity, failed or aborted, not '%1'")
            .arg(parser.value(o.outcome));
    outcome = Outcome{*kind};
    QString error;
    if (parser.isSet(o.step)) {
        const auto step = parseCount(parser.value(o.step), QStringLiteral("step"), 1, &error);
        if (!step)
            return error;
        outcome.step = int(std::min<qint64>(*step, 1 << 30));
    } else if (*kind == Outcome::Kind::Failed || *kind == Outcome::Kind::Aborted) {
        return QStringLiteral("--outcome %1 needs --step").arg(parser.value(o.outcome));
    }
    if (parser.isSet(o.action)) {
        if (*kind != Outcome::Kind::Failed)
            return QStringLiteral("--action goes with --outcome failed");
        const auto action = parseCount(parser.value(o.action), QStringLiteral("action"), 1, &error);
        if (!action)
            return error;
        outcome.action = int(std::min<qint64>(*action, 1 << 30));
    } else if (*kind == Outcome::Kind::Failed) {
        outcome.action = 1;
    }
    return {};
}

/// Reads the command line into @p a; an error message, or empty.
QString readArgs(const QCommandLineParser &parser, const LearnOptions &o, LearnArgs &a)
{
    for (const auto &required : {o.planbase, o.plan, o.outcome})
        if (!parser.isSet(required))
            return QStringLiteral("--%1 is required").arg(required.names().constFirst());
    if (QString error = readOutcome(parser, o, a.outcome); !error.isEmpty())
        return error;
    if (parser.isSet(o.lockTimeout)) {
        QString error;
        const auto seconds =
            parseCount(parser.value(o.lockTimeout), QStringLiteral("lock-timeout"), 0, &error);
        if (!seconds)
            return error;
        a.lock.timeoutMs = int(std::min<qint64>(*seconds, qint64(24) * 3600) * 1000);
    }
    a.memory = parser.positionalArguments().constFirst();
    a.planbase = parser.value(o.planbase);
    a.plan = parser.value(o.plan);
    a.json = parser.isSet(o.json);
    return {};
}

/// The plan learnt from, checked against the outcome; nullopt after saying why.
std::optional<Plan> loadPlan(const LearnArgs &a, Io &io)
{
    const auto planbase = loadPlanbase(a.planbase, io);
    if (!planbase)
        return std::nullopt;
    const int index = planbase->indexOfPlan(a.plan);
    if (index < 0) {
        // Input errors about a file name it (docs/cli.md, "Exit status"); the
        // planbase keeps no plan positions, hence 1:1.
        io.err << a.planbase << ":1:1: error: no plan named '" << a.plan << "'\n";
        return std::nullopt;
    }
    const Plan &plan = planbase->plans[index];
    if (const QString problem = a.outcome.problemWith(plan); !problem.isEmpty()) {
        io.err << a.planbase << ":1:1: error: " << problem << '\n';
        return std::nullopt;
    }
    return plan;
}

/// Context records are counted by where each action played, which needs
/// a situation: `coach learn` cannot keep them in step, so it refuses.
bool refusesContextRecords(const QString &memoryPath, Io &io)
{
    const MemoryReadResult current = readMemoryFile(memoryPath);
    if (!current.value || !hasContextRecords(*current.value))
        return false;
    io.err << "coach learn: " << memoryPath
           << ": error: the memory holds context records (format 2), which coach learn "
              "cannot update without a situation; learn it through coach simulate or the "
              "Strategist with context records on\n";
    return true;
}

/// Reports what changed, record by record: a line each, or with --json one document.
void printChanges(const CoachMemory &before, const CoachMemory &after, const Plan &plan,
                  const LearnArgs &a, Io &io)
{
    QJsonArray changed;
    for (auto t = after.tables().cbegin(); t != after.tables().cend(); ++t) {
        for (auto r = t->cbegin(); r != t->cend(); ++r) {
            const Record old = before.record(t.key(), r.key());
            if (old == r.value())
                continue;
            changed.append(QJsonObject{{QStringLiteral("expert"), t.key()},
                                       {QStringLiteral("key"), r.key()},
                                       {QStringLiteral("success"), countJson(r->success)},
                                       {QStringLiteral("failure"), countJson(r->failure)}});
            if (!a.json)
                io.out << t.key() << '/' << r.key() << ": " << countText(old.success) << '/'
                       << countText(old.failure) << " -> " << countText(r->success) << '/'
                       << countText(r->failure) << " (success/failure)\n";
        }
    }
    if (a.json)
        printJson({{QStringLiteral("memory"), a.memory},
                   {QStringLiteral("plan"), plan.name},
                   {QStringLiteral("outcome"), Outcome::kindName(a.outcome.kind)},
                   {QStringLiteral("changed"), changed}},
                  io);
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const LearnOptions o;
    o.addTo(parser);
    if (const int code = parseArguments(parser, self, args, io, 1, 1); code >= 0)
        return code;
    LearnArgs a;
    if (const QString error = readArgs(parser, o, a); !error.isEmpty())
        return usageError(self, error, io);
    const std::optional<Plan> plan = loadPlan(a, io);
    if (!plan || refusesContextRecords(a.memory, io))
        return InvalidInput;

    // Read, learn and write under the memory's lock: no concurrent learner
    // loses an update.
    CoachMemory before;
    CoachMemory after;
    const auto experts = makeStandardExperts();
    QString error;
    const bool updated = updateMemoryFile(
        a.memory,
        [&](CoachMemory &memory) {
            before = memory;
            learnOutcome(experts, *plan, a.outcome, memory);
            after = memory;
        },
        &error, a.lock);
    if (!updated) {
        io.err << error << '\n';
        return InvalidInput;
    }
    printChanges(before, after, *plan, a, io);
    return Done;
}

} // namespace

Command learnCommand()
{
    return makeCommand(
        QStringLiteral("learn"),
        QStringLiteral("MEMORY --planbase PLANBASE --plan NAME --outcome "
                       "success|goal-opportunity|failed|aborted "
                       "[--step K] [--action J] [--lock-timeout SECONDS] [--json]"),
        QStringLiteral("Count an execution outcome into a coach memory, in place and atomically."),
        run);
}

} // namespace sc::cli
