// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/teamcoach.h"

#include "engine/memoryio.h"
#include "engine/memorystore.h"
#include "engine/planbasereader.h"

namespace sc {

TeamCoach::TeamCoach(Planbase planbase, CoachMemory memory, QString memoryPath, std::uint64_t seed)
    : mCoach(std::move(planbase)), mMemoryPath(std::move(memoryPath)), mRng(seed)
{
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
    if (!planbase.planbase || !memory.memory)
        return nullptr;
    return std::unique_ptr<TeamCoach>(
        new TeamCoach(std::move(*planbase.planbase), std::move(*memory.memory), memoryPath, seed));
}

Decision TeamCoach::decide(const Situation &situation)
{
    const World world = mCoach.prepare(situation);
    const std::vector<PlanAssessment> assessed = mCoach.assess(mCoach.applicable(world));
    const int picked = Coach::draw(assessed, mRng);
    Decision d;
    if (picked < 0)
        return d;
    const PlanAssessment &a = assessed[std::size_t(picked)];
    d.plan = a.applicable.plan;
    d.planName = planbase().plans[std::size_t(d.plan)].name;
    d.variant = a.applicable.variant;
    d.binding = mCoach.bindingOf(a.applicable, world);
    d.probability = a.probability;
    return d;
}

QString TeamCoach::report(const Decision &decision, const Outcome &outcome)
{
    if (decision.plan < 0 || decision.plan >= int(planbase().plans.size()))
        return QStringLiteral("no plan was decided");
    const QString problem = outcome.problemWith(planbase().plans[std::size_t(decision.plan)]);
    if (!problem.isEmpty())
        return problem;
    mCoach.learn(decision.plan, outcome);
    mPending.emplace_back(decision.plan, outcome);
    return {};
}

bool TeamCoach::saveMemory(QString *error)
{
    CoachMemory merged;
    const bool saved = updateMemoryFile(
        mMemoryPath,
        [this, &merged](CoachMemory &memory) {
            for (const auto &[plan, outcome] : mPending)
                learnOutcome(mCoach.experts(), planbase().plans[std::size_t(plan)], outcome,
                             memory);
            merged = memory;
        },
        error);
    if (!saved)
        return false;
    mPending.clear();
    mCoach.setMemory(std::move(merged));
    return true;
}

} // namespace sc
