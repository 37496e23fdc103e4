// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/applicability/cliquebound.h"

#include <bit>

namespace sc {

void CliqueBound::reset(int varCount, const Mask *adjacency)
{
    mCompatible.fill(0);
    mVars = 0;
    mSize = 0;
    // Greedy: repeatedly the candidate with the most neighbours among the
    // remaining candidates, which must be joined to every member so far.
    Mask candidates = varCount >= kMax ? ~Mask(0) : (Mask(1) << varCount) - 1;
    while (candidates) {
        int best = -1;
        int bestDegree = -1;
        for (Mask c = candidates; c; c &= c - 1) {
            const int v = std::countr_zero(c);
            const int degree = std::popcount(adjacency[v] & candidates);
            if (degree > bestDegree) {
                best = v;
                bestDegree = degree;
            }
        }
        mVars |= Mask(1) << best;
        ++mSize;
        candidates &= adjacency[best];
    }
}

bool CliqueBound::mayFit(const Mask *domains, const int *assigned) const
{
    int roles = 0;
    Mask robots = 0;
    for (Mask v = mVars; v; v &= v - 1) {
        const int var = std::countr_zero(v);
        if (assigned[var] >= 0)
            continue;
        ++roles;
        robots |= domains[var];
    }
    if (roles < 3)
        return true;
    // Greedy colouring: each colour is a set of robots no two of which are
    // compatible, so at most one of each colour joins the clique.
    int colours = 0;
    for (Mask uncoloured = robots; uncoloured && colours < roles; ++colours) {
        for (Mask q = uncoloured; q;) {
            const int r = std::countr_zero(q);
            q &= ~(Mask(1) << r) & ~mCompatible[std::size_t(r)];
            uncoloured &= ~(Mask(1) << r);
        }
    }
    return colours >= roles;
}

} // namespace sc
