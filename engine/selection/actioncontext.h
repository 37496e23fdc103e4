// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/action.h"
#include "engine/selection/beta22.h"
#include "engine/selection/memory.h"

#include <QString>

#include <optional>
#include <vector>

namespace sc {

struct Plan;
struct World;
class PlanTimeline;
class Rng;

/// Context-aware records (`--context`): besides the kind-wide record
/// (`pass`), every dribble, pass and goalshot also counts into a record
/// keyed by where it plays, as the simulator and PlanTimeline see it:
/// - `dribble@T`: T the region dribbled to;
/// - `goalshot@T`: T the shooter's region;
/// - `pass@F>T`: F the passer's region, T the receiver's region.
/// Regions are 1..80. The key lives in the expert's table of its kind.
struct ContextKey
{
    ActionKind kind = ActionKind::Pass;
    int from = 0; ///< pass only: the passer's region
    int target = 0;

    QString toString() const;
    /// nullopt for anything but the three forms above with regions 1..80.
    static std::optional<ContextKey> parse(QStringView text);
    /// Whether @p key is meant as a context key (holds '@').
    static bool looksLike(QStringView key) { return key.contains(u'@'); }
};

/// Where every action of one applicable plan plays: [step][action] (0-based)
/// the context key, empty for a move.
using ActionContexts = std::vector<std::vector<QString>>;

/// The context keys of @p plan's actions on @p timeline.
ActionContexts actionContextsOf(const Plan &plan, const PlanTimeline &timeline);

/// The back-off from a context record to its kind-wide record: the context's
/// estimate weighs w = n / (n + k), n = fs*success + ff*failure of the
/// context record, k = CoachOptions::kContextStrength; the kind-wide
/// estimate weighs 1 - w. With no observation in the context the estimate
/// is exactly the kind-wide one.
double contextWeight(const Record &context, Factors factors);
/// w * mode(context) + (1 - w) * mode(kind-wide).
double blendedEstimate(const Record &context, const Record &kindWide, Factors factors);

/// Whether @p memory holds any context record.
bool hasContextRecords(const CoachMemory &memory);

} // namespace sc
