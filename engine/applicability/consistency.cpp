// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/applicability/consistency.h"

#include "engine/applicability/alldifferent.h"
#include "engine/applicability/cliquebound.h"
#include "engine/applicability/passlinecache.h"

#include <algorithm>
#include <array>
#include <bit>

namespace sc {

namespace {

using Mask = std::uint64_t;
using Kind = CompiledCondition::Kind;

/// The budget's unit of work: a search node (an assignment with forward
/// checking, the all-different matching and the clique bound) costs about
/// as much as 16 segment-to-opponent distances, each of which is a tick.
constexpr std::uint64_t kTicksPerNode = 16;

Mask bit(int i)
{
    return Mask(1) << i;
}

/// A role the set binds: a variable of the search.
struct Var
{
    int role = -1;
    Mask domain = 0;
    int degree = 0; ///< binary constraints it takes part in
};

/// A pass line between two roles that both get bound here: for every robot
/// of one side, the robots of the other side it has a free line to.
struct Binary
{
    int a = -1;
    int b = -1;
    std::array<Mask, World::kMaxOwnRobots> fromA{}; ///< fromA[i]: allowed b robots when a = i
    std::array<Mask, World::kMaxOwnRobots> fromB{};
};

/// Reused between calls so that the hot path does not allocate.
struct Scratch
{
    std::vector<Var> vars;
    std::vector<Binary> binaries;
    std::vector<int> varOfRole;
    std::vector<Mask> levels; ///< candidate sets per search depth, vars.size() each
    std::vector<int> assigned;
    std::vector<std::vector<int>> attached; ///< plain search: Dependent conditions per depth
    CliqueBound clique;                     ///< pruned search: roles joined by pass lines
    PassLineCache lines;                    ///< pass-line distances, per check
};

thread_local Scratch tScratch;

Mask robotsIn(const World &w, const RegionSet &regions)
{
    Mask m = 0;
    for (int i = 0; i < int(w.ownRegions.size()); ++i)
        if (regions.contains(w.ownRegions[i]))
            m |= bit(i);
    return m;
}

Mask assignmentMask(const CompiledCondition &c, const World &w)
{
    if (c.kind == Kind::BallCarrier) {
        if (w.ballCarrier < 0 || !c.regions.contains(w.ownRegions[w.ballCarrier]))
            return 0;
        return bit(w.ballCarrier);
    }
    return robotsIn(w, c.regions);
}

class Search
{
public:
    Search(const ConditionSet &set, const World &w, std::vector<int> &robotOfRole,
           CheckStats *stats, std::uint64_t *budget)
        : mSet(set), mWorld(w), mRobotOfRole(robotOfRole), mStats(stats), mBudget(budget),
          mS(tScratch)
    {
        if (mBudget) // saturating: a budget beyond any search is no bound
            mTicks = *mBudget > ~std::uint64_t(0) / kTicksPerNode ? ~std::uint64_t(0)
                                                                  : *mBudget * kTicksPerNode;
        mS.lines.startCheck(w.ownPositions.size());
    }

    CheckResult run(bool prune)
    {
        const bool found = search(prune);
        if (mBudget)
            *mBudget = mTicks / kTicksPerNode;
        if (mExhausted)
            return CheckResult::BudgetExhausted;
        return found ? CheckResult::Consistent : CheckResult::Inconsistent;
    }

private:
    /// Work against the budget, in ticks (see kTicksPerNode); false once it
    /// is spent (the search then unwinds as if every branch failed).
    bool spend(std::uint64_t ticks)
    {
        if (!mBudget)
            return true;
        if (mTicks < ticks) {
            mTicks = 0;
            mExhausted = true;
            return false;
        }
        mTicks -= ticks;
        return true;
    }

    /// A Dependent condition for two robots. A pass line's distance to the
    /// nearest opponent costs a tick per opponent the first time in a check
    /// (passlinecache.h), one tick after that.
    bool holds(const CompiledCondition &c, int robotA, int robotB)
    {
        const std::uint64_t opponents = mWorld.opponentPositions.size();
        if (mStats)
            ++mStats->checks;
        if (c.kind == Kind::Free)
            return spend(1 + opponents) &&
                   ConsistencyChecker::robotFree(mWorld, robotA, c.distance2);
        if (!spend(mS.lines.known(robotA, robotB) ? 1 : 1 + opponents))
            return false;
        return mS.lines.nearest2(mWorld, robotA, robotB) > c.distance2;
    }

    bool search(bool prune)
    {
        if (mSet.runningOnly && mWorld.gameState != GameState::Running)
            return false; // the implicit game-state rule, before any condition
        if (prune && !independentsHold())
            return false;
        if (!collectVars())
            return false;
        if (prune) {
            if (!foldDependents() || !arcConsistency() || !allDifferentPossible() ||
                !cliqueMayFit())
                return false;
            if (!searchPruned(0))
                return false;
        } else {
            if (!attachDependents())
                return false;
            if (!searchPlain(0))
                return false;
        }
        for (std::size_t v = 0; v < mS.vars.size(); ++v)
            mRobotOfRole[mS.vars[v].role] = mS.assigned[v];
        return true;
    }

    bool independentsHold() const
    {
        for (int i = mSet.dependentEnd; i < int(mSet.conditions.size()); ++i)
            if (!ConsistencyChecker::independentHolds(mSet.conditions[i], mWorld))
                return false;
        return true;
    }

    int robotOf(int role) const
    {
        if (mRobotOfRole[role] >= 0)
            return mRobotOfRole[role];
        const int v = mS.varOfRole[role];
        return v >= 0 ? mS.assigned[v] : -1;
    }

    /// One variable per role the set binds; a role already bound is re-checked.
    bool collectVars()
    {
        mS.vars.clear();
        mS.binaries.clear();
        mS.varOfRole.assign(mRobotOfRole.size(), -1);
        Mask used = 0;
        for (int r : mRobotOfRole)
            if (r >= 0)
                used |= bit(r);
        const Mask all = mWorld.allOwn();
        for (int i = 0; i < mSet.assignmentEnd; ++i) {
            const CompiledCondition &c = mSet.conditions[i];
            const Mask m = assignmentMask(c, mWorld);
            if (mRobotOfRole[c.roleA] >= 0) {
                if (!(m & bit(mRobotOfRole[c.roleA])))
                    return false;
                continue;
            }
            int &v = mS.varOfRole[c.roleA];
            if (v < 0) {
                v = int(mS.vars.size());
                mS.vars.push_back({c.roleA, all & ~used, 0});
            }
            mS.vars[v].domain &= m;
        }
        mS.assigned.assign(mS.vars.size(), -1);
        return true;
    }

    /// Pruned search: Dependent conditions become candidate filters (one new
    /// role) or pass-line tables (two new roles) before the search starts.
    bool foldDependents()
    {
        for (int i = mSet.assignmentEnd; i < mSet.dependentEnd; ++i) {
            const CompiledCondition &c = mSet.conditions[i];
            const int roleB = c.kind == Kind::Free ? c.roleA : c.roleB;
            const int va = mS.varOfRole[c.roleA];
            const int vb = mS.varOfRole[roleB];
            const int ra = mRobotOfRole[c.roleA];
            const int rb = mRobotOfRole[roleB];
            if ((va < 0 && ra < 0) || (vb < 0 && rb < 0))
                return false; // names a role nothing binds: can never hold
            if (va < 0 && vb < 0) {
                if (!holds(c, ra, rb))
                    return false;
            } else if (va == vb || va < 0 || vb < 0) {
                // One role to choose: keep the robots for which it holds.
                const int v = va >= 0 ? va : vb;
                const int fixed = va >= 0 ? rb : ra;
                Mask keep = 0;
                for (Mask d = mS.vars[v].domain; d; d &= d - 1) {
                    const int r = std::countr_zero(d);
                    const int other = fixed >= 0 ? fixed : r;
                    if (holds(c, r, other))
                        keep |= bit(r);
                }
                mS.vars[v].domain &= keep;
            } else {
                Binary &b = mS.binaries.emplace_back();
                b.a = va;
                b.b = vb;
                ++mS.vars[va].degree;
                ++mS.vars[vb].degree;
                for (Mask da = mS.vars[va].domain; da; da &= da - 1) {
                    const int i = std::countr_zero(da);
                    for (Mask db = mS.vars[vb].domain & ~bit(i); db; db &= db - 1) {
                        const int j = std::countr_zero(db);
                        if (holds(c, i, j)) {
                            b.fromA[i] |= bit(j);
                            b.fromB[j] |= bit(i);
                        }
                    }
                }
            }
        }
        for (const Var &v : mS.vars)
            if (!v.domain)
                return false;
        return true;
    }

    /// AC-3 over the pass-line tables: drop robots that have no partner.
    bool arcConsistency()
    {
        bool changed = !mS.binaries.empty();
        while (changed) {
            changed = false;
            for (const Binary &b : mS.binaries) {
                Mask &da = mS.vars[b.a].domain;
                Mask &db = mS.vars[b.b].domain;
                for (Mask d = da; d; d &= d - 1) {
                    const int i = std::countr_zero(d);
                    if (!(b.fromA[i] & db & ~bit(i))) {
                        da &= ~bit(i);
                        changed = true;
                    }
                }
                for (Mask d = db; d; d &= d - 1) {
                    const int j = std::countr_zero(d);
                    if (!(b.fromB[j] & da & ~bit(j))) {
                        db &= ~bit(j);
                        changed = true;
                    }
                }
                if (!da || !db)
                    return false;
            }
        }
        const std::size_t n = mS.vars.size();
        mS.levels.resize(n * (n + 1));
        for (std::size_t v = 0; v < n; ++v)
            mS.levels[v] = mS.vars[v].domain;
        return true;
    }

    /// All-different as a whole (alldifferent.h), before the search.
    bool allDifferentPossible() { return matchingExists(mS.levels.data()); }

    bool matchingExists(const Mask *domains) const
    {
        return allDifferentMatchable(domains, mS.assigned.data(), int(mS.vars.size()));
    }

    /// Roles pairwise joined by pass lines need robots pairwise joined by
    /// free lines (cliquebound.h); checked here and after each assignment.
    bool cliqueMayFit()
    {
        const std::size_t n = mS.vars.size();
        std::array<Mask, CliqueBound::kMax> adjacency{};
        mS.clique.reset(0, adjacency.data()); // none unless one is found below
        if (mS.binaries.size() < 3 || n > std::size_t(CliqueBound::kMax))
            return true; // no clique of three roles, or more roles than robots
        for (const Binary &b : mS.binaries) {
            adjacency[std::size_t(b.a)] |= bit(b.b);
            adjacency[std::size_t(b.b)] |= bit(b.a);
        }
        CliqueBound &clique = mS.clique;
        clique.reset(int(n), adjacency.data());
        if (!clique.active())
            return true;
        const Mask vars = clique.vars();
        for (const Binary &b : mS.binaries) {
            if (!(vars & bit(b.a)) || !(vars & bit(b.b)))
                continue;
            for (Mask d = mS.levels[b.a]; d; d &= d - 1)
                clique.allow(std::countr_zero(d), b.fromA[std::countr_zero(d)]);
            for (Mask d = mS.levels[b.b]; d; d &= d - 1)
                clique.allow(std::countr_zero(d), b.fromB[std::countr_zero(d)]);
        }
        return clique.mayFit(mS.levels.data(), mS.assigned.data());
    }

    /// Most-constrained role first, forward checking over all-different and
    /// the pass-line tables.
    bool searchPruned(int depth)
    {
        const std::size_t n = mS.vars.size();
        if (depth == int(n))
            return true;
        const Mask *cur = &mS.levels[depth * n];
        Mask *next = &mS.levels[(depth + 1) * n];
        int best = -1;
        for (std::size_t v = 0; v < n; ++v) {
            if (mS.assigned[v] >= 0)
                continue;
            if (best < 0)
                best = int(v);
            const int pv = std::popcount(cur[v]);
            const int pb = std::popcount(cur[best]);
            if (pv < pb || (pv == pb && mS.vars[v].degree > mS.vars[best].degree))
                best = int(v);
        }
        for (Mask d = cur[best]; d; d &= d - 1) {
            const int r = std::countr_zero(d);
            if (!spend(kTicksPerNode))
                break;
            if (mStats)
                ++mStats->nodes;
            mS.assigned[best] = r;
            bool ok = true;
            for (std::size_t u = 0; u < n; ++u)
                next[u] = mS.assigned[u] >= 0 ? cur[u] : cur[u] & ~bit(r);
            for (const Binary &b : mS.binaries) {
                if (b.a == best && mS.assigned[b.b] < 0)
                    next[b.b] &= b.fromA[r];
                else if (b.b == best && mS.assigned[b.a] < 0)
                    next[b.a] &= b.fromB[r];
            }
            for (std::size_t u = 0; u < n && ok; ++u)
                ok = mS.assigned[u] >= 0 || next[u];
            // All-different again on what is left: stops a branch as soon as
            // the remaining roles cannot all get robots of their own, where
            // forward checking alone waits for one of them to run empty.
            if (ok && depth + 2 < int(n))
                ok = matchingExists(next) &&
                     (!mS.clique.active() || mS.clique.mayFit(next, mS.assigned.data()));
            if (ok && searchPruned(depth + 1))
                return true;
            mS.assigned[best] = -1;
        }
        return false;
    }

    /// Plain search: each Dependent condition waits for the depth at which
    /// its last role is bound; those on roles bound earlier are checked now.
    bool attachDependents()
    {
        const std::size_t n = mS.vars.size();
        if (mS.attached.size() < n + 1)
            mS.attached.resize(n + 1);
        for (std::size_t d = 0; d <= n; ++d)
            mS.attached[d].clear();
        for (int i = mSet.assignmentEnd; i < mSet.dependentEnd; ++i) {
            const CompiledCondition &c = mSet.conditions[i];
            const int roleB = c.kind == Kind::Free ? c.roleA : c.roleB;
            const int va = mS.varOfRole[c.roleA];
            const int vb = mS.varOfRole[roleB];
            if ((va < 0 && mRobotOfRole[c.roleA] < 0) || (vb < 0 && mRobotOfRole[roleB] < 0))
                return false;
            const int depth = std::max(va, vb); // vars are bound in their order
            if (depth < 0) {
                if (!holds(c, mRobotOfRole[c.roleA], mRobotOfRole[roleB]))
                    return false;
            } else {
                mS.attached[depth].push_back(i);
            }
        }
        return true;
    }

    bool searchPlain(int depth)
    {
        const int n = int(mS.vars.size());
        if (depth == n)
            return independentsHold();
        Mask used = 0;
        for (int v = 0; v < depth; ++v)
            used |= bit(mS.assigned[v]);
        for (Mask d = mS.vars[depth].domain & ~used; d; d &= d - 1) {
            const int r = std::countr_zero(d);
            if (!spend(kTicksPerNode))
                break;
            if (mStats)
                ++mStats->nodes;
            mS.assigned[depth] = r;
            bool ok = true;
            for (int i : mS.attached[depth]) {
                const CompiledCondition &c = mSet.conditions[i];
                const int roleB = c.kind == Kind::Free ? c.roleA : c.roleB;
                if (!holds(c, robotOf(c.roleA), robotOf(roleB))) {
                    ok = false;
                    break;
                }
            }
            if (ok && searchPlain(depth + 1))
                return true;
        }
        mS.assigned[depth] = -1;
        return false;
    }

    const ConditionSet &mSet;
    const World &mWorld;
    std::vector<int> &mRobotOfRole;
    CheckStats *mStats;
    std::uint64_t *mBudget; ///< nodes left; null: unbounded
    std::uint64_t mTicks = 0;
    bool mExhausted = false;
    Scratch &mS;
};

} // namespace

bool ConsistencyChecker::check(const ConditionSet &set, const World &world,
                               std::vector<int> &robotOfRole, CheckStats *stats) const
{
    std::uint64_t budget = mOptions.nodeBudget;
    const CheckResult result = checkBounded(set, world, robotOfRole, budget, stats);
    if (result == CheckResult::BudgetExhausted && stats)
        ++stats->budgetExhausted;
    return result == CheckResult::Consistent;
}

CheckResult ConsistencyChecker::checkBounded(const ConditionSet &set, const World &world,
                                             std::vector<int> &robotOfRole, std::uint64_t &budget,
                                             CheckStats *stats) const
{
    return Search(set, world, robotOfRole, stats, mOptions.nodeBudget ? &budget : nullptr)
        .run(mOptions.prune);
}

bool ConsistencyChecker::passLineFree(const World &w, int a, int b, double clearance2)
{
    const Vec2 &pa = w.ownPositions[a];
    const Vec2 &pb = w.ownPositions[b];
    for (const Vec2 &o : w.opponentPositions)
        if (squaredDistanceToSegment(o, pa, pb) <= clearance2)
            return false;
    return true;
}

bool ConsistencyChecker::robotFree(const World &w, int robot, double radius2)
{
    const Vec2 &p = w.ownPositions[robot];
    for (const Vec2 &o : w.opponentPositions)
        if ((o - p).squaredNorm() <= radius2)
            return false;
    return true;
}

bool ConsistencyChecker::independentHolds(const CompiledCondition &c, const World &w)
{
    if (c.kind == Kind::GameState)
        return c.gameStates.contains(w.gameState);
    return countHolds(c, w);
}

bool ConsistencyChecker::countHolds(const CompiledCondition &c, const World &w)
{
    const std::vector<int> &regions = c.kind == Kind::Opponents ? w.opponentRegions : w.ownRegions;
    int n = 0;
    for (int r : regions)
        n += c.regions.contains(r);
    return n >= c.min && (c.max < 0 || n <= c.max);
}

} // namespace sc
