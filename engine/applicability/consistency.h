// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/applicability/compiledplan.h"
#include "engine/applicability/world.h"

#include <cstdint>
#include <vector>

namespace sc {

/// How the consistency check searches. Both ways prove the same thing and
/// find a binding whenever one exists; the pruning only changes how many
/// nodes it visits.
struct CheckOptions
{
    /// Off: the paper's plain ordered backtracking — Assignment conditions in
    /// document order, each Dependent condition checked as soon as its roles
    /// are bound, Independent conditions at the leaf.
    /// On: Independent conditions first (they need no binding), unary
    /// Dependent conditions folded into the roles' candidate sets, arc
    /// consistency on pass lines, most-constrained role first and forward
    /// checking.
    bool prune = true;

    /// The work one check may do before it gives up, in search nodes
    /// (robot-to-role assignments); 0 means no bound. Geometry is charged as
    /// well, a node being 16 ticks: evaluating a Dependent condition costs a
    /// tick per opponent plus one (a pass line already measured in this
    /// check, one tick), so no number of conditions escapes the bound. The Coach gives each plan
    /// this budget per selection cycle, shared by its variants: a plan whose budget runs out counts
    /// as not applicable for that cycle (and is reported, see CheckStats). Realistic plans need
    /// tens of units; the default keeps a cycle of 100 plans of any shape with 11 own robots within
    /// 50 ms on the reference machine (docs/performance.md).
    std::uint64_t nodeBudget = kDefaultNodeBudget;
    static constexpr std::uint64_t kDefaultNodeBudget = 2000;
};

struct CheckStats
{
    std::uint64_t nodes = 0;           ///< robot-to-role assignments tried
    std::uint64_t checks = 0;          ///< geometric Dependent condition evaluations
    std::uint64_t budgetExhausted = 0; ///< checks (or, in the Coach, plans) given up unproven
    /// Coach::applicable appends the planbase index of each plan whose
    /// budget ran out, in planbase order.
    std::vector<int> exhaustedPlans;
};

/// What a bounded check found.
enum class CheckResult
{
    Consistent,
    Inconsistent,
    BudgetExhausted ///< neither proven nor refuted within the budget
};

/// Proves a condition set against a world by backtracking over the own
/// robots of each Assignment condition (all-different), as in paper §4.1.
/// Thread-safety: a checker is immutable; check() may run on one checker
/// from several threads at once (its scratch space is thread-local).
class ConsistencyChecker
{
public:
    explicit ConsistencyChecker(CheckOptions options = {}) : mOptions(options) {}

    /// @p robotOfRole holds the robot index of every role bound so far (-1
    /// for unbound) and is sized to the plan's role table; on success the
    /// roles this set binds are filled in, on failure it is left unchanged.
    /// With a budget (CheckOptions::nodeBudget), a check that runs out
    /// returns false and counts one in CheckStats::budgetExhausted.
    bool check(const ConditionSet &set, const World &world, std::vector<int> &robotOfRole,
               CheckStats *stats = nullptr) const;
    /// The same, drawing on @p budget (units left; decreased by the work
    /// done; ignored when the options have no budget), so that several
    /// checks can share one budget. Does not count in budgetExhausted.
    CheckResult checkBounded(const ConditionSet &set, const World &world,
                             std::vector<int> &robotOfRole, std::uint64_t &budget,
                             CheckStats *stats = nullptr) const;
    const CheckOptions &options() const { return mOptions; }

    static bool passLineFree(const World &world, int robotA, int robotB, double clearance2);
    static bool robotFree(const World &world, int robot, double radius2);
    static bool countHolds(const CompiledCondition &c, const World &world);
    /// An Independent condition: a head count or the game state.
    static bool independentHolds(const CompiledCondition &c, const World &world);

private:
    CheckOptions mOptions;
};

} // namespace sc
