// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/episode/episodetally.h"

#include "engine/execution/playevent.h"

#include <algorithm>
#include <cmath>

namespace sc::sim {

std::map<int, PlanTally> tallyEpisodes(const std::vector<PlayedEpisode> &played)
{
    std::map<int, PlanTally> out;
    for (const PlayedEpisode &p : played) {
        PlanTally &t = out[p.plan];
        ++t.picked;
        t.succeeded += p.result.end.outcome.isSuccess();
        ++t.causes[playCauseName(p.result.end.cause)];
    }
    return out;
}

std::pair<double, double> wilsonInterval(int successes, int trials, double z)
{
    if (trials <= 0)
        return {0, 1};
    const double n = trials;
    const double p = successes / n;
    const double z2 = z * z;
    const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
    const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

} // namespace sc::sim
