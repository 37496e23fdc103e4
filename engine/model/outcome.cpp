// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/outcome.h"

#include "engine/model/planbase.h"

namespace sc {

QString Outcome::kindName(Kind kind)
{
    switch (kind) {
    case Kind::Success:
        return QStringLiteral("success");
    case Kind::GoalOpportunity:
        return QStringLiteral("goal-opportunity");
    case Kind::Failed:
        return QStringLiteral("failed");
    case Kind::Aborted:
        return QStringLiteral("aborted");
    }
    return {};
}

std::optional<Outcome::Kind> Outcome::parseKind(QStringView text)
{
    for (Kind k : {Kind::Success, Kind::GoalOpportunity, Kind::Failed, Kind::Aborted})
        if (text == kindName(k))
            return k;
    return std::nullopt;
}

QString Outcome::problemWith(const Plan &plan) const
{
    const int steps = int(plan.steps.size());
    switch (kind) {
    case Kind::Success:
        return {};
    case Kind::GoalOpportunity:
    case Kind::Aborted:
        if (step < (kind == Kind::Aborted ? 1 : 0) || step > steps)
            return QStringLiteral("step %1 is out of range: plan '%2' has %3 step(s)")
                .arg(step)
                .arg(plan.name)
                .arg(steps);
        return {};
    case Kind::Failed:
        if (step < 1 || step > steps)
            return QStringLiteral("step %1 is out of range: plan '%2' has %3 step(s)")
                .arg(step)
                .arg(plan.name)
                .arg(steps);
        if (action < 1 || action > int(plan.steps[step - 1].actions.size()))
            return QStringLiteral(
                       "action %1 is out of range: step %2 of plan '%3' has %4 action(s)")
                .arg(action)
                .arg(step)
                .arg(plan.name)
                .arg(plan.steps[step - 1].actions.size());
        return {};
    }
    return {};
}

} // namespace sc
