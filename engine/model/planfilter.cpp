// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/planfilter.h"

#include <QRegularExpression>

#include <algorithm>
#include <optional>

namespace sc {

namespace {

bool conditionsTouch(const std::vector<Condition> &conditions, int region)
{
    return std::any_of(conditions.begin(), conditions.end(), [&](const Condition &c) {
        const RegionSet *regions = conditionRegions(c);
        return regions && regions->contains(region);
    });
}

/// The region a word names, if it is a region number.
std::optional<int> regionOf(QStringView word)
{
    bool ok = false;
    const int region = word.toInt(&ok);
    if (!ok || region < 1 || region > kRegionCount)
        return std::nullopt;
    return region;
}

std::optional<ActionKind> actionKindOf(QStringView word)
{
    for (int k = 0; k < kActionKindCount; ++k)
        if (word.compare(actionKindName(ActionKind(k)), Qt::CaseInsensitive) == 0)
            return ActionKind(k);
    return std::nullopt;
}

bool hasActionOfKind(const Plan &plan, ActionKind kind)
{
    for (const Step &step : plan.steps)
        for (const Action &a : step.actions)
            if (actionKind(a) == kind)
                return true;
    return false;
}

bool textContains(const Plan &plan, QStringView word)
{
    const auto has = [&](const QString &text) { return text.contains(word, Qt::CaseInsensitive); };
    return has(plan.name) || has(plan.description) ||
           std::any_of(plan.tags.begin(), plan.tags.end(), has);
}

bool wordMatches(const Plan &plan, QStringView word)
{
    if (const auto region = regionOf(word))
        return planTouchesRegion(plan, *region);
    if (const auto kind = actionKindOf(word))
        if (hasActionOfKind(plan, *kind))
            return true;
    return textContains(plan, word);
}

} // namespace

bool planTouchesRegion(const Plan &plan, int region)
{
    for (const Variant &v : plan.variants)
        if (conditionsTouch(v.conditions, region))
            return true;
    for (const Step &s : plan.steps) {
        if (conditionsTouch(s.conditions, region))
            return true;
        for (const Action &a : s.actions)
            if (actionTargetRegion(a) == region)
                return true;
    }
    return false;
}

bool planMatchesFilter(const Plan &plan, QStringView query)
{
    static const QRegularExpression space(QStringLiteral("\\s+"));
    const QStringList words = query.toString().split(space, Qt::SkipEmptyParts);
    for (qsizetype i = 0; i < words.size(); ++i) {
        // "region 19" is one word: the plans that touch region 19.
        if (words[i].compare(u"region", Qt::CaseInsensitive) == 0 && i + 1 < words.size() &&
            regionOf(words[i + 1])) {
            ++i;
        }
        if (!wordMatches(plan, words[i]))
            return false;
    }
    return true;
}

} // namespace sc
