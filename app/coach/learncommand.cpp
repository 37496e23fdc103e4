// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"
#include "inputs.h"

#include "engine/actioncontext.h"
#include "engine/expert.h"
#include "engine/memoryio.h"
#include "engine/memorystore.h"

#include <QJsonArray>

namespace sc::cli {

namespace {

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const QCommandLineOption planbaseOption(QStringLiteral("planbase"),
                                            QStringLiteral("The planbase of the plan."),
                                            QStringLiteral("PLANBASE"));
    const QCommandLineOption planOption(QStringLiteral("plan"),
                                        QStringLiteral("The plan that was executed."),
                                        QStringLiteral("NAME"));
    const QCommandLineOption outcomeOption(
        QStringLiteral("outcome"), QStringLiteral("success, goal-opportunity, failed or aborted."),
        QStringLiteral("OUTCOME"));
    const QCommandLineOption stepOption(
        QStringLiteral("step"),
        QStringLiteral("failed: the step that failed; aborted: the last step "
                       "completed; goal-opportunity: the last step executed "
                       "(default: every step). 1-based."),
        QStringLiteral("K"));
    const QCommandLineOption actionOption(
        QStringLiteral("action"),
        QStringLiteral("failed: the action of the step that failed (1-based, "
                       "default 1)."),
        QStringLiteral("J"));
    const QCommandLineOption lockTimeoutOption(
        QStringLiteral("lock-timeout"),
        QStringLiteral("How long to wait for another writer of MEMORY (default 10)."),
        QStringLiteral("SECONDS"));
    const QCommandLineOption json(QStringLiteral("json"),
                                  QStringLiteral("Print the changed records as JSON."));
    for (const auto &o : {planbaseOption, planOption, outcomeOption, stepOption, actionOption,
                          lockTimeoutOption, json})
        parser.addOption(o);
    parser.addPositionalArgument(QStringLiteral("MEMORY"),
                                 QStringLiteral("The coach memory to update in place."));
    if (const int code = parseArguments(parser, self, args, io, 1, 1); code >= 0)
        return code;
    for (const auto &required : {planbaseOption, planOption, outcomeOption})
        if (!parser.isSet(required))
            return usageError(
                self, QStringLiteral("--%1 is required").arg(required.names().constFirst()), io);
    const auto kind = Outcome::parseKind(parser.value(outcomeOption));
    if (!kind)
        return usageError(
            self,
            QStringLiteral("--outcome takes success, goal-opportunity, failed or aborted, not '%1'")
                .arg(parser.value(outcomeOption)),
            io);
    Outcome outcome{*kind};
    QString error;
    if (parser.isSet(stepOption)) {
        const auto step = parseCount(parser.value(stepOption), QStringLiteral("step"), 1, &error);
        if (!step)
            return usageError(self, error, io);
        outcome.step = int(std::min<qint64>(*step, 1 << 30));
    } else if (*kind == Outcome::Kind::Failed || *kind == Outcome::Kind::Aborted) {
        return usageError(
            self, QStringLiteral("--outcome %1 needs --step").arg(parser.value(outcomeOption)), io);
    }
    if (parser.isSet(actionOption)) {
        if (*kind != Outcome::Kind::Failed)
            return usageError(self, QStringLiteral("--action goes with --outcome failed"), io);
        const auto action =
            parseCount(parser.value(actionOption), QStringLiteral("action"), 1, &error);
        if (!action)
            return usageError(self, error, io);
        outcome.action = int(std::min<qint64>(*action, 1 << 30));
    } else if (*kind == Outcome::Kind::Failed) {
        outcome.action = 1;
    }

    MemoryLockOptions lockOptions;
    if (parser.isSet(lockTimeoutOption)) {
        const auto seconds =
            parseCount(parser.value(lockTimeoutOption), QStringLiteral("lock-timeout"), 0, &error);
        if (!seconds)
            return usageError(self, error, io);
        lockOptions.timeoutMs = int(std::min<qint64>(*seconds, 24 * 3600) * 1000);
    }

    const QString memoryPath = parser.positionalArguments().constFirst();
    const auto planbase = loadPlanbase(parser.value(planbaseOption), io);
    if (!planbase)
        return InvalidInput;
    const int index = planbase->indexOfPlan(parser.value(planOption));
    if (index < 0) {
        io.err << "coach learn: " << parser.value(planbaseOption) << " has no plan named '"
               << parser.value(planOption) << "'\n";
        return InvalidInput;
    }
    const Plan &plan = planbase->plans[index];
    if (const QString problem = outcome.problemWith(plan); !problem.isEmpty()) {
        io.err << "coach learn: " << problem << '\n';
        return InvalidInput;
    }

    // Context records are counted by where each action played, which needs
    // a situation: `coach learn` cannot keep them in step, so it refuses.
    if (const MemoryReadResult current = readMemoryFile(memoryPath);
        current.memory && hasContextRecords(*current.memory)) {
        io.err << "coach learn: " << memoryPath
               << ": error: the memory holds context records (format 2), which coach learn "
                  "cannot update without a situation; learn it through coach simulate or the "
                  "Strategist with context records on\n";
        return InvalidInput;
    }

    // Read, learn and write under the memory's lock: no concurrent learner
    // loses an update.
    CoachMemory before;
    CoachMemory after;
    const auto experts = makeStandardExperts();
    const bool updated = updateMemoryFile(
        memoryPath,
        [&](CoachMemory &memory) {
            before = memory;
            learnOutcome(experts, plan, outcome, memory);
            after = memory;
        },
        &error, lockOptions);
    if (!updated) {
        io.err << error << '\n';
        return InvalidInput;
    }
    const CoachMemory *memory = &after;

    // Report what changed, record by record.
    QJsonArray changed;
    for (auto t = memory->tables().cbegin(); t != memory->tables().cend(); ++t) {
        for (auto r = t->cbegin(); r != t->cend(); ++r) {
            const Record old = before.record(t.key(), r.key());
            if (old == r.value())
                continue;
            changed.append(QJsonObject{{QStringLiteral("expert"), t.key()},
                                       {QStringLiteral("key"), r.key()},
                                       {QStringLiteral("success"), countJson(r->success)},
                                       {QStringLiteral("failure"), countJson(r->failure)}});
            if (!parser.isSet(json))
                io.out << t.key() << '/' << r.key() << ": " << countText(old.success) << '/'
                       << countText(old.failure) << " -> " << countText(r->success) << '/'
                       << countText(r->failure) << " (success/failure)\n";
        }
    }
    if (parser.isSet(json))
        printJson({{QStringLiteral("memory"), memoryPath},
                   {QStringLiteral("plan"), plan.name},
                   {QStringLiteral("outcome"), Outcome::kindName(outcome.kind)},
                   {QStringLiteral("changed"), changed}},
                  io);
    return Done;
}

} // namespace

Command learnCommand()
{
    Command c{
        QStringLiteral("learn"),
        QStringLiteral("MEMORY --planbase PLANBASE --plan NAME --outcome "
                       "success|goal-opportunity|failed|aborted "
                       "[--step K] [--action J] [--lock-timeout SECONDS]"),
        QStringLiteral("Count an execution outcome into a coach memory, in place and atomically."),
        {},
        {}};
    c.run = [c](const QStringList &args, Io &io) { return run(c, args, io); };
    return c;
}

} // namespace sc::cli
