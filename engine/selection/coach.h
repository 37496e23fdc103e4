// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/applicability/compiledplan.h"
#include "engine/applicability/consistency.h"
#include "engine/applicability/world.h"
#include "engine/model/binding.h"
#include "engine/model/planbase.h"
#include "engine/selection/actioncontext.h"
#include "engine/selection/changedetector.h"
#include "engine/selection/coachoptions.h"
#include "engine/selection/expert.h"
#include "engine/selection/memory.h"
#include "engine/selection/rng.h"

#include <array>
#include <memory>
#include <vector>

namespace sc {

/// A plan with a consistent variant in the current world.
struct ApplicablePlan
{
    int plan = -1;                ///< index into the planbase
    int variant = -1;             ///< 0-based index of the first consistent variant
    std::vector<int> robotOfRole; ///< robot index per plan role, -1 when unbound
    /// With CoachOptions::context: where each action plays; null otherwise.
    std::shared_ptr<const ActionContexts> contexts;
};

/// An applicable plan as the experts see it.
struct PlanAssessment
{
    ApplicablePlan applicable;
    std::vector<double> experts; ///< one value per Coach::experts(), same order
    double score = 0;            ///< product of the expert values
    double probability = 0;      ///< score normalised over all applicable plans
};

/// The Coach (paper §4): finds the possibly applicable plans by the ball
/// carrier's region, proves the applicable ones, assesses them with experts,
/// draws one and learns from how it went.
///
/// Thread safety: every const member may run from several threads at once
/// on one Coach (tests/engine/tst_threads.cpp checks it under ThreadSanitizer),
/// each thread with its own output vectors and its own Rng. learn(),
/// setMemory(), setFactors() and the non-const memory() write: they need
/// the Coach to themselves, so a team's loop either learns on the thread
/// that selects or guards the Coach with a lock that const readers take
/// too. A memory file shared between processes is updated through
/// updateMemoryFile() (engine/io/memorystore.h), which locks it.
class Coach
{
public:
    /// @p planbase must be valid (validatePlanbase() found nothing).
    explicit Coach(Planbase planbase, CheckOptions options = {});

    const Planbase &planbase() const { return mPlanbase; }
    const CompiledPlan &compiled(int plan) const { return mCompiled[plan]; }
    const std::vector<std::unique_ptr<Expert>> &experts() const { return mExperts; }

    const CoachMemory &memory() const { return mMemory; }
    CoachMemory &memory() { return mMemory; }
    void setMemory(CoachMemory memory) { mMemory = std::move(memory); }
    Factors factors() const { return mOptions.factors; }
    void setFactors(Factors factors) { mOptions.factors = factors; }
    /// The factors a Thompson draw uses: factors() weighed by
    /// CoachOptions::thompsonWeight() of the plays the memory remembers
    /// (the Standard expert's observations); factors() without sharpening.
    Factors thompsonFactors() const;
    /// How the Coach assesses, chooses and learns; the default is the paper.
    const CoachOptions &options() const { return mOptions; }
    void setOptions(const CoachOptions &options) { mOptions = options; }

    World prepare(const Situation &situation) const
    {
        return World::fromSituation(situation, mPlanbase.effectiveField());
    }

    /// Plans with a variant whose ball carrier may stand where the ball
    /// carrier is and that may apply in the world's game state: a table
    /// lookup (game state, region) built when the planbase loads.
    const std::vector<int> &possiblyApplicable(const World &world) const;
    /// The possibly applicable plans that have a consistent variant, in
    /// planbase order. @p out is reused to spare allocations. Each plan has
    /// CheckOptions::nodeBudget units of search for all its variants; a plan
    /// that runs out is left out (not applicable this cycle) and appended to
    /// @p stats->exhaustedPlans, so one cycle is bounded whatever the
    /// planbase. Thread-safety: const, may run from several threads at once.
    void applicable(const World &world, std::vector<ApplicablePlan> &out,
                    CheckStats *stats = nullptr) const;
    std::vector<ApplicablePlan> applicable(const World &world, CheckStats *stats = nullptr) const;
    /// Proves one variant (with its own budget); fills @p robotOfRole on success.
    bool variantConsistent(int plan, int variant, const World &world, std::vector<int> &robotOfRole,
                           CheckStats *stats = nullptr) const;

    /// Expert values, scores and probabilities. Scores sum to zero only
    /// for an empty list; probabilities then are all zero.
    void assess(const std::vector<ApplicablePlan> &plans, std::vector<PlanAssessment> &out) const;
    std::vector<PlanAssessment> assess(const std::vector<ApplicablePlan> &plans) const;

    /// The experts' values for a plan that need not be in the planbase nor
    /// be valid (the Strategist's estimate while a plan is drawn), from
    /// the current memory and factors; same order as experts().
    std::vector<double> assessPlan(const Plan &plan) const;

    /// Chooses one assessment by options().selection; -1 if empty.
    /// Proportional takes one rng.uniform() number exactly as draw() does;
    /// greedy-mode takes none; thompson one Beta variate per record.
    int choose(const std::vector<PlanAssessment> &assessments, Rng &rng) const;
    /// Sets each assessment's probability to its chance of being chosen
    /// under options().selection: unchanged for proportional; 1 for the
    /// greedy choice, 0 for the rest; for thompson an estimate from
    /// options().samples draws seeded with options().sampleSeed.
    void estimateSelection(std::vector<PlanAssessment> &assessments) const;

    /// Draws one assessment in proportion to its probability; -1 if empty.
    /// It takes one rng.uniform() number u and returns drawAt(u).
    static int draw(const std::vector<PlanAssessment> &assessments, Rng &rng);
    /// The assessment whose interval [sum of the probabilities before it,
    /// that sum plus its own) holds @p u in [0, 1); -1 if empty.
    static int drawAt(const std::vector<PlanAssessment> &assessments, double u);

    /// The assessment with the highest score, the first on a tie; -1 if empty.
    static int bestScore(const std::vector<PlanAssessment> &assessments);

    /// Role names to robot ids, for reports.
    Binding bindingOf(const ApplicablePlan &plan, const World &world) const;

    /// Counts an execution outcome into the memory through every expert
    /// (with options().discount; kind-wide records only).
    void learn(int plan, const Outcome &outcome);
    /// The same, and into the context records of @p plan when it has them.
    void learn(const ApplicablePlan &plan, const Outcome &outcome);

    /// Where the actions of @p plan play in @p world (actioncontext.h).
    ActionContexts contextsOf(const ApplicablePlan &plan, const World &world) const;

private:
    void learn(int plan, const Outcome &outcome, const ActionContexts *contexts);

    Planbase mPlanbase;
    std::vector<CompiledPlan> mCompiled;
    /// [state][region]; [state][0] stays empty: no ball carrier.
    std::array<std::array<std::vector<int>, kRegionCount + 1>, kGameStateCount> mPlansByRegion;
    std::vector<std::unique_ptr<Expert>> mExperts;
    ConsistencyChecker mChecker;
    CoachMemory mMemory;
    CoachOptions mOptions;
    ChangeDetector mChangeDetector;
};

} // namespace sc
