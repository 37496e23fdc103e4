// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/action.h"
#include "engine/model/condition.h"

#include <QString>

#include <vector>

namespace sc {

/// Conditions and actions in the words a coach uses, for legends and the
/// printed playbook: "A has the ball in 23 24 33", "A passes to B".
namespace planwording {

QString condition(const Condition &c);
QString action(const Action &a);
/// A step's actions in document order, joined by @p separator.
QString actions(const std::vector<Action> &actions,
                const QString &separator = QStringLiteral(", "));
/// "≤ 1", "≥ 2", "1–3" or "any number" for a head count.
QString countRange(const CountCondition &c);

} // namespace planwording
} // namespace sc
