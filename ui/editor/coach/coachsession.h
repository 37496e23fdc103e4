// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/applicability/explanation.h"
#include "engine/execution/simulator.h"
#include "engine/io/memorysync.h"
#include "engine/model/opponentprofile.h"
#include "engine/model/outcome.h"
#include "engine/model/situation.h"
#include "engine/selection/coach.h"
#include "engine/selection/selectioncycle.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

namespace sc {

/// The Coach as the Coach panel runs it: the engine on the current
/// planbase and situation, with a memory per opponent, a simulated
/// opponent profile and the factors. Every number it reports comes from
/// the engine (Coach, explainPlan, Simulator); the panel only shows them.
class CoachSession : public QObject
{
    Q_OBJECT
public:
    enum class Group
    {
        Applicable,
        NotConsistent, ///< possibly applicable, but no variant is consistent
        NotPossible    ///< no variant's ball carrier may stand where the ball is
    };

    /// One plan of the planbase as the Coach sees it in the situation.
    struct PlanRow
    {
        int plan = -1;
        Group group = Group::NotPossible;
        int assessment = -1; ///< index into Report::assessed when applicable
        Binding binding;     ///< role -> robot id when applicable
        PlanExplanation why; ///< when not applicable
        /// The consistency check gave up at its node budget this cycle
        /// (CheckOptions::nodeBudget): counted as not applicable.
        bool budgetExhausted = false;
    };

    struct Report
    {
        bool valid = false;     ///< a Coach runs: the planbase has no problems
        int ballCarrierId = -1; ///< -1: no own robot holds the ball
        bool explicitCarrier = false;
        std::vector<PlanRow> rows; ///< every plan, planbase order
        std::vector<PlanAssessment> assessed;
        qint64 engineNanoseconds = 0; ///< the engine's part of the last refresh
        /// Live mode: why the Coach decides nothing on this frame (play is
        /// stopped, the world is incomplete); no plan is applicable then.
        QString idle;
        /// Live mode: the plan under way on this frame and its step, as the
        /// live Coach plays it (-1: none).
        int underWay = -1;
        int underWayStep = 0;
    };

    /// Live mode's frame: the live Coach's decision, which the report
    /// follows (idle while it idles, the plan under way shown).
    struct LiveState
    {
        QString idle;
        int plan = -1;
        int step = 0;
    };

    /// A seeded draw as `coach pick --seed` makes it.
    struct Pick
    {
        std::uint64_t seed = 0;
        /// The random number drawn, in [0, 1), for the proportional rule;
        /// -1 for the other rules, which draw no single number.
        double u = 0;
        int assessment = -1; ///< index into Report::assessed, -1 if none applicable
    };

    explicit CoachSession(QObject *parent = nullptr);
    ~CoachSession() override;

    /// Rebuilds the Coach; with problems in @p planbase none runs until it is valid.
    void setPlanbase(const Planbase &planbase);
    /// How the Coach searches (pruning, node budget); rebuilds it.
    void setCheckOptions(CheckOptions options);
    CheckOptions checkOptions() const { return mCheckOptions; }
    void setSituation(const Situation &situation);
    /// With @p live, the report follows a live frame's decision; without
    /// it, the situation alone (Situation mode).
    void setSituation(const Situation &situation, std::optional<LiveState> live);
    const Situation &situation() const { return mSituation; }
    const Report &report() const { return mReport; }
    /// The Coach on the current planbase, null while the planbase is invalid.
    const Coach *coach() const { return mCoach.get(); }
    const Planbase &planbase() const { return mPlanbase; }

    const CoachMemory &memory() const { return mMemory; }
    void setMemory(CoachMemory memory);
    Factors factors() const { return mOptions.factors; }
    void setFactors(Factors factors);
    /// How the Coach assesses, chooses and learns (the factors included);
    /// the report's probabilities are those of its selection rule.
    const CoachOptions &options() const { return mOptions; }
    void setOptions(const CoachOptions &options);

    /// The opponent the memory belongs to (one memory file per opponent).
    QString opponentName() const { return mOpponentName; }
    void setOpponentName(const QString &name);
    /// Loads the memory; a missing file is an empty memory.
    bool loadMemory(const QString &fileName, QString *error);
    /// Saves the memory under the file's lock, merged (MemorySync): what was
    /// learnt here since the file was loaded or saved is added to what the
    /// file holds now, so what `coach learn` or `coach live` counted into it
    /// meanwhile stays; the memory then is the merged file. Saved into a
    /// file that was not loaded, all of the memory adds to it.
    bool saveMemory(const QString &fileName, QString *error);
    bool isMemoryModified() const { return mMemoryModified; }

    /// The simulated opponent that decides outcomes and true probabilities.
    const std::optional<OpponentProfile> &profile() const { return mProfile; }
    void setProfile(std::optional<OpponentProfile> profile);

    Pick pick(std::uint64_t seed) const;
    /// The outcome the simulated opponent gives one execution of applicable
    /// plan @p plan, drawn with @p seed; nullopt without a profile or when
    /// the plan is not applicable. Learns nothing.
    std::optional<Outcome> decide(int plan, std::uint64_t seed);
    /// @p episodes executions, each chosen by the Coach and decided by the
    /// profile, learnt into the memory: `coach simulate --policy coach`
    /// on this memory, with the same seed.
    SimulationReport runEpisodes(int episodes, std::uint64_t seed);
    /// Counts @p outcome of @p plan into the memory through the engine's
    /// learning (into its context records too when they are on and the
    /// plan is applicable).
    void learn(int plan, const Outcome &outcome);

signals:
    void reportChanged();
    void memoryChanged();
    /// After learn() or runEpisodes() counted outcomes into the memory (not
    /// after a load or a reset): what the Memory tab saves.
    void learned();
    void profileChanged();

private:
    void refresh();

    Planbase mPlanbase;
    CheckOptions mCheckOptions;
    std::unique_ptr<Coach> mCoach;
    Situation mSituation;
    std::optional<LiveState> mLive;
    Report mReport;
    CoachMemory mMemory;
    MemorySync mMemorySync; ///< the file loaded or saved last and its counts then
    bool mMemoryModified = false;
    CoachOptions mOptions;
    QString mOpponentName;
    std::optional<OpponentProfile> mProfile;
    std::unique_ptr<SelectionCycle> mCycle; ///< on mCoach; its buffers reused between refreshes
};

} // namespace sc
