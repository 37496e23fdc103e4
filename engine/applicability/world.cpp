// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/applicability/world.h"

#include <algorithm>

namespace sc {

World World::fromSituation(const Situation &situation, const Field &fallbackField)
{
    World w;
    w.field = situation.field.value_or(fallbackField);
    const std::size_t n = std::min(situation.own.size(), std::size_t(kMaxOwnRobots));
    w.ownPositions.reserve(n);
    w.ownRegions.reserve(n);
    w.ownIds.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Robot &r = situation.own[i];
        w.ownPositions.push_back(r.position);
        w.ownRegions.push_back(Situation::regionOf(r, w.field));
        w.ownIds.push_back(r.id);
    }
    w.opponentPositions.reserve(situation.opponents.size());
    w.opponentRegions.reserve(situation.opponents.size());
    w.opponentIds.reserve(situation.opponents.size());
    for (const Robot &r : situation.opponents) {
        w.opponentPositions.push_back(r.position);
        w.opponentRegions.push_back(Situation::regionOf(r, w.field));
        w.opponentIds.push_back(r.id);
    }
    const int bc = situation.ballCarrierIndex();
    w.ballCarrier = bc < int(n) ? bc : -1;
    w.gameState = situation.gameState;
    return w;
}

} // namespace sc
