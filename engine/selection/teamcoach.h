// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/memorysync.h"
#include "engine/model/binding.h"
#include "engine/model/outcome.h"
#include "engine/model/situation.h"
#include "engine/selection/coach.h"
#include "engine/selection/rng.h"
#include "engine/selection/selectioncycle.h"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace sc {

/// What the Coach decided in one situation.
struct Decision
{
    int plan = -1;    ///< index into planbase().plans; -1 when no plan is applicable
    QString planName; ///< empty when no plan is applicable
    int variant = -1; ///< 0-based index of the plan's first consistent variant
    Binding binding;  ///< role name -> own robot id
    double probability = 0;
    /// The plan as the selection cycle found it (its robots and context
    /// records), so that report() learns exactly as every caller does.
    ApplicablePlan applicable;
    bool hasPlan() const { return plan >= 0; }
};

/// The Coach as a team's agent uses it, in its loop (docs/embedding.md):
/// open a planbase and a memory, decide in each situation, report how the
/// plan went, save the memory.
///
/// Thread-safety: one TeamCoach belongs to one thread at a time (decide()
/// draws from its generator, report() changes its memory). Several
/// processes, or several TeamCoach objects, may share one memory file:
/// saveMemory() merges under the file's lock, so no outcome is lost.
class TeamCoach
{
public:
    /// Reads and validates the planbase and the memory (a missing memory
    /// file is an empty memory). On failure returns null and puts one
    /// `FILE:LINE:COLUMN: error: TEXT` line per problem into @p errors.
    /// The same @p seed gives the same decisions for the same inputs.
    static std::unique_ptr<TeamCoach> open(const QString &planbasePath, const QString &memoryPath,
                                           QStringList *errors, std::uint64_t seed = 0);

    const Planbase &planbase() const { return mCoach.planbase(); }
    /// The engine underneath, for what the loop does not need (experts,
    /// explanations). Its const functions may run from several threads.
    const Coach &coach() const { return mCoach; }

    /// How the Coach assesses, chooses and learns (CoachOptions: the
    /// selection rule, context records, forgetting, change detection); the
    /// default is the paper's, as `coach live` without the adaptive options.
    const CoachOptions &options() const { return mCoach.options(); }
    void setOptions(const CoachOptions &options) { mCoach.setOptions(options); }
    /// One selection cycle (SelectionCycle): the applicable plans in
    /// @p situation, assessed by the experts, one chosen by the Coach's
    /// selection rule (options()).
    Decision decide(const Situation &situation);

    /// Learns how the plan of @p decision went (docs/formats.md, "5. Assessment and learning").
    /// Returns an empty string, or why the outcome does not fit the plan (a step or action out of
    /// range, no plan decided), learning nothing then.
    QString report(const Decision &decision, const Outcome &outcome);

    /// Adds the outcomes reported since the last save to the memory file,
    /// under its lock, merged with what other writers saved meanwhile; the
    /// Coach then assesses with the merged memory. False, with the reason
    /// in @p error, when the file cannot be read, locked or written; the
    /// outcomes stay pending for the next save.
    bool saveMemory(QString *error = nullptr);

    /// Outcomes reported and not saved yet.
    int pendingOutcomes() const { return mPending; }

private:
    TeamCoach(Planbase planbase, CoachMemory memory, QString memoryPath, std::uint64_t seed);

    Coach mCoach;
    MemorySync mSync; ///< the memory file and the counts last saved to it
    Rng mRng;
    SelectionCycle mCycle;
    int mPending = 0; ///< outcomes reported since the last save
};

} // namespace sc
