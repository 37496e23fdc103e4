// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/actioncontext.h"

#include "engine/execution/plantimeline.h"
#include "engine/model/field.h"
#include "engine/model/planbase.h"
#include "engine/selection/coachoptions.h"

namespace sc {

namespace {

std::optional<int> parseRegion(QStringView text)
{
    bool ok = false;
    const int r = text.toInt(&ok);
    // toInt accepts "+3" and " 3": a canonical key is digits only.
    if (!ok || r < 1 || r > kRegionCount || text != QString::number(r))
        return std::nullopt;
    return r;
}

} // namespace

QString ContextKey::toString() const
{
    const QString k = actionKindName(kind) + QLatin1Char('@');
    if (kind == ActionKind::Pass)
        return k + QString::number(from) + QLatin1Char('>') + QString::number(target);
    return k + QString::number(target);
}

std::optional<ContextKey> ContextKey::parse(QStringView text)
{
    const qsizetype at = text.indexOf(u'@');
    if (at < 0)
        return std::nullopt;
    const QStringView kind = text.left(at);
    const QStringView where = text.mid(at + 1);
    ContextKey key;
    if (kind == u"pass") {
        const qsizetype arrow = where.indexOf(u'>');
        if (arrow < 0)
            return std::nullopt;
        const auto from = parseRegion(where.left(arrow));
        const auto to = parseRegion(where.mid(arrow + 1));
        if (!from || !to)
            return std::nullopt;
        return ContextKey{ActionKind::Pass, *from, *to};
    }
    if (kind == u"dribble")
        key.kind = ActionKind::Dribble;
    else if (kind == u"goalshot")
        key.kind = ActionKind::Goalshot;
    else
        return std::nullopt;
    const auto to = parseRegion(where);
    if (!to)
        return std::nullopt;
    key.target = *to;
    return key;
}

ActionContexts actionContextsOf(const Plan &plan, const PlanTimeline &timeline)
{
    ActionContexts keys(plan.steps.size());
    for (std::size_t s = 0; s < plan.steps.size(); ++s)
        keys[s].resize(plan.steps[s].actions.size());
    for (const PlanTimeline::ActionSpan &span : timeline.actions()) {
        if (span.kind == ActionKind::Move || span.step < 1 || span.step > int(keys.size()))
            continue;
        auto &step = keys[std::size_t(span.step - 1)];
        if (span.action < 0 || span.action >= int(step.size()))
            continue;
        // An unplaced role (region 0) has no context: the kind-wide record only.
        if (span.targetRegion < 1 || (span.kind == ActionKind::Pass && span.fromRegion < 1))
            continue;
        step[std::size_t(span.action)] =
            ContextKey{span.kind, span.fromRegion, span.targetRegion}.toString();
    }
    return keys;
}

double contextWeight(const Record &context, Factors factors)
{
    const double n = factors.success * context.success + factors.failure * context.failure;
    return n > 0 ? n / (n + CoachOptions::kContextStrength) : 0;
}

double blendedEstimate(const Record &context, const Record &kindWide, Factors factors)
{
    const double w = contextWeight(context, factors);
    const double kind = Beta22(kindWide, factors).mode();
    return w > 0 ? w * Beta22(context, factors).mode() + (1 - w) * kind : kind;
}

bool hasContextRecords(const CoachMemory &memory)
{
    // Only the action experts key records by context; the standard expert's
    // keys are plan names, whatever they hold.
    for (const ActionKind kind : {ActionKind::Dribble, ActionKind::Pass, ActionKind::Goalshot}) {
        const auto table = memory.tables().constFind(actionKindName(kind));
        if (table == memory.tables().constEnd())
            continue;
        for (auto it = table->cbegin(); it != table->cend(); ++it)
            if (ContextKey::looksLike(it.key()))
                return true;
    }
    return false;
}

} // namespace sc
