// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

namespace sc {

/// All-different as a whole, for the consistency check: whether each of the
/// @p count variables v with @p assigned[v] < 0 can get a robot of its own
/// from its candidate set @p domains[v] (a bit per robot, at most 64).
/// A bipartite matching decides it in polynomial time (Hall's theorem),
/// where a search would try every permutation before giving up on, say,
/// twelve roles for eleven robots.
bool allDifferentMatchable(const std::uint64_t *domains, const int *assigned, int count);

} // namespace sc
