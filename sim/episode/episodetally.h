// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/episode/episodesource.h"

#include <QString>

#include <map>
#include <utility>
#include <vector>

namespace sc::sim {

/// How the episodes of one plan went: what `coach play` summarises and
/// the Strategist's Physics tab shows, counted in one place.
struct PlanTally
{
    int picked = 0;
    int succeeded = 0;
    std::map<QString, int> causes; ///< playCauseName() -> episodes that ended so

    double successRate() const { return picked ? double(succeeded) / picked : 0; }
};

/// Per plan (planbase index, so planbase order): the episodes of @p played tallied.
std::map<int, PlanTally> tallyEpisodes(const std::vector<PlayedEpisode> &played);

/// The Wilson score interval of @p successes in @p trials at @p z (1.96:
/// 95 %): unlike the normal approximation it stays inside [0, 1] and says
/// something at 0 or all successes, as few episodes often give.
std::pair<double, double> wilsonInterval(int successes, int trials, double z = 1.96);

} // namespace sc::sim
