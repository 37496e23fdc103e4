// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/action.h"
#include "engine/model/condition.h"

#include <QString>

namespace sc {

/// One-line, coach-readable descriptions of plan elements, used by the
/// element lists and the undo history; the renderer's wording, so that the
/// board's legend and the panels say the same ("A has the ball in 23 24 33").
QString describeCondition(const Condition &condition);
QString describeAction(const Action &action);

/// Human name of a condition or action kind ("pass line free", "goal shot").
QString conditionTitle(const Condition &condition);
QString actionTitle(ActionKind kind);

} // namespace sc
