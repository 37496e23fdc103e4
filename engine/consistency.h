// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/compiledplan.h"
#include "engine/world.h"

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
};

struct CheckStats
{
    std::uint64_t nodes = 0;  ///< robot-to-role assignments tried
    std::uint64_t checks = 0; ///< geometric Dependent condition evaluations
};

/// Proves a condition set against a world by backtracking over the own
/// robots of each Assignment condition (all-different), as in paper §4.1.
class ConsistencyChecker
{
public:
    explicit ConsistencyChecker(CheckOptions options = {}) : mOptions(options) {}

    /// @p robotOfRole holds the robot index of every role bound so far (-1
    /// for unbound) and is sized to the plan's role table; on success the
    /// roles this set binds are filled in, on failure it is left unchanged.
    bool check(const ConditionSet &set, const World &world, std::vector<int> &robotOfRole,
               CheckStats *stats = nullptr) const;

    static bool passLineFree(const World &world, int robotA, int robotB, double clearance2);
    static bool robotFree(const World &world, int robot, double radius2);
    static bool countHolds(const CompiledCondition &c, const World &world);

private:
    CheckOptions mOptions;
};

} // namespace sc
