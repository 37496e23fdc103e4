// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/teamcoach.h"

#include "engine/io/memoryio.h"
#include "engine/io/memorystore.h"
#include "engine/io/memorysync.h"
#include "engine/io/planbasereader.h"

namespace sc {

TeamCoach::TeamCoach(Planbase planbase, CoachMemory memory, QString memoryPath, std::uint64_t seed)
    : mCoach(std::move(planbase)), mSync(std::move(memoryPath)), mRng(seed), mCycle(mCoach)
{
    mSync.setBase(memory);
    mCoach.setMemory(std::move(memory));
}

std::unique_ptr<TeamCoach> TeamCoach::open(const QString &planbasePath, const QString &memoryPath,
                                           QStringList *errors, std::uint64_t seed)
{
    PlanbaseReadResult planbase = readPlanbaseFile(planbasePath);
    MemoryReadResult memory = readMemoryFile(memoryPath);
    if (errors) {
        for (const Diagnostic &d : planbase.diagnostics)
            if (d.severity == Diagnostic::Severity::Error)
                errors->append(d.toString());
        for (const Diagnostic &d : memory.diagnostics)
            if (d.severity == Diagnostic::Severity::Error)
                errors->append(d.toString());
    }
    if (!planbase.value || !memory.value)
        return nullptr;
    return std::unique_ptr<TeamCoach>(
        new TeamCoach(std::move(*planbase.value), std::move(*memory.value), memoryPath, seed));
}

Decision TeamCoach::decide(const Situation &situation)
{
    const int picked = mCycle.pick(situation, mRng);
    Decision d;
    if (picked < 0)
        return d;
    const PlanAssessment &a = mCycle.assessed()[std::size_t(picked)];
    d.plan = a.applicable.plan;
    d.planName = planbase().plans[std::size_t(d.plan)].name;
    d.variant = a.applicable.variant;
    d.binding = mCycle.bindingOf(picked);
    d.probability = a.probability;
    d.applicable = a.applicable;
    return d;
}

QString TeamCoach::report(const Decision &decision, const Outcome &outcome)
{
    if (decision.plan < 0 || decision.plan >= int(planbase().plans.size()))
        return QStringLiteral("no plan was decided");
    QString problem = outcome.problemWith(planbase().plans[std::size_t(decision.plan)]);
    if (!problem.isEmpty())
        return problem;
    // As every caller learns: with the plan's context records when the
    // decision came from decide(), by the plan alone otherwise.
    if (decision.applicable.plan == decision.plan)
        SelectionCycle::learn(mCoach, decision.applicable, outcome);
    else
        mCoach.learn(decision.plan, outcome);
    ++mPending;
    return {};
}

bool TeamCoach::saveMemory(QString *error)
{
    // A three-way merge (MemorySync): what this Coach learnt since its last
    // save, context records and forgetting included, added to the file.
    if (!mSync.save(mCoach.memory(), error))
        return false;
    mPending = 0;
    return true;
}

} // namespace sc
