// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>

namespace sc {

/// A bound for the pruned consistency check (consistency.cpp). Roles that
/// are pairwise joined by pass lines (a clique of roles) need robots that
/// are pairwise joined by free lines: a clique of as many robots in the
/// graph of robot pairs some of those pass lines allow. A greedy colouring
/// of that graph bounds its cliques (each colour holds at most one of them,
/// as in Tomita's MCQ), so fewer colours than roles proves at once what
/// backtracking would prove by trying every choice of robots: the case of
/// pass lines blocked only inside pairs of robots, where every two roles
/// still fit and arc consistency and the all-different matching see nothing.
/// Used per search, from one thread.
class CliqueBound
{
public:
    using Mask = std::uint64_t;
    static constexpr int kMax = 64;

    /// Picks a clique greedily (most constrained roles first) among
    /// @p varCount variables, @p adjacency[v] holding a bit per variable
    /// that shares a pass line with v, and forgets the robot graph.
    void reset(int varCount, const Mask *adjacency);
    /// True when the clique is large enough (3 roles) for the bound to
    /// say more than arc consistency.
    bool active() const { return mSize >= 3; }
    Mask vars() const { return mVars; }
    /// Robot @p robot may stand, in the clique, with each robot of @p partners.
    void allow(int robot, Mask partners) { mCompatible[std::size_t(robot)] |= partners; }
    /// False when the clique's roles not yet assigned (@p assigned[v] < 0)
    /// cannot get pairwise compatible robots from their candidate sets
    /// @p domains: a proof that no binding exists below this point.
    bool mayFit(const Mask *domains, const int *assigned) const;

private:
    std::array<Mask, kMax> mCompatible{};
    Mask mVars = 0;
    int mSize = 0;
};

} // namespace sc
