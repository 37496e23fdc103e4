// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"

#include <QStringView>

namespace sc {

/// Whether @p plan matches the filter @p query a coach types to find plans
/// (the Strategist's tree filter). The query is words separated by white
/// space, and a plan matches when every word does:
/// - a number N from 1 to 80, or `region N`: a condition of the plan names
///   region N, or a dribble or move goes there;
/// - `pass`, `dribble`, `goalshot`, `move`: the plan has an action of that
///   kind, or the word is in its text (below);
/// - any other word: a case-insensitive part of the plan's name, its
///   description or one of its tags.
/// An empty query matches every plan.
bool planMatchesFilter(const Plan &plan, QStringView query);

/// Whether a condition or an action target of @p plan touches @p region.
bool planTouchesRegion(const Plan &plan, int region);

} // namespace sc
