// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/coachoptions.h"

namespace sc {

QString selectionRuleName(SelectionRule rule)
{
    switch (rule) {
    case SelectionRule::Proportional:
        return QStringLiteral("proportional");
    case SelectionRule::Thompson:
        return QStringLiteral("thompson");
    case SelectionRule::GreedyMode:
        return QStringLiteral("greedy-mode");
    }
    return {};
}

std::optional<SelectionRule> parseSelectionRule(QStringView text)
{
    for (auto r : {SelectionRule::Proportional, SelectionRule::Thompson, SelectionRule::GreedyMode})
        if (text == selectionRuleName(r))
            return r;
    return std::nullopt;
}

CoachOptions CoachOptions::adaptive()
{
    CoachOptions o;
    o.selection = SelectionRule::Thompson;
    o.context = true;
    o.detectChange = true;
    o.sharpen = kAdaptiveSharpen;
    return o;
}

} // namespace sc
