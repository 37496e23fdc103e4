// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/applicability/alldifferent.h"

#include <array>
#include <bit>

namespace sc {

namespace {

using Mask = std::uint64_t;
using Owners = std::array<int, 64>;

/// Kuhn's augmenting path from variable @p v.
bool augment(int v, const Mask *domains, Owners &owner, Mask &seen)
{
    for (Mask d = domains[v] & ~seen; d; d &= d - 1) {
        const int r = std::countr_zero(d);
        seen |= Mask(1) << r;
        if (owner[std::size_t(r)] < 0 || augment(owner[std::size_t(r)], domains, owner, seen)) {
            owner[std::size_t(r)] = v;
            return true;
        }
    }
    return false;
}

} // namespace

bool allDifferentMatchable(const std::uint64_t *domains, const int *assigned, int count)
{
    Owners owner;
    owner.fill(-1);
    for (int v = 0; v < count; ++v) {
        Mask seen = 0;
        if (assigned[v] < 0 && !augment(v, domains, owner, seen))
            return false;
    }
    return true;
}

} // namespace sc
