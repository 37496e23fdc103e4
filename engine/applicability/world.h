// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "engine/model/situation.h"

#include <cstdint>
#include <vector>

namespace sc {

/// A situation prepared for the consistency check: every robot's region
/// computed once per selection cycle, own robots addressed by index so that
/// sets of robots are 64-bit masks.
struct World
{
    static constexpr int kMaxOwnRobots = 64;

    Field field;
    std::vector<Vec2> ownPositions;
    std::vector<int> ownRegions;
    std::vector<int> ownIds;
    std::vector<Vec2> opponentPositions;
    std::vector<int> opponentRegions;
    std::vector<int> opponentIds; ///< for reports (who blocks a pass line)
    int ballCarrier = -1;         ///< index into own*, -1 if no own robot holds the ball
    GameState gameState = GameState::Running;

    /// @p fallbackField is used when the situation names no field of its own.
    /// Own robots past kMaxOwnRobots are ignored; callers reject such
    /// situations before they get here (see tooManyOwnRobots()).
    static World fromSituation(const Situation &situation, const Field &fallbackField);
    static bool tooManyOwnRobots(const Situation &s)
    {
        return s.own.size() > std::size_t(kMaxOwnRobots);
    }

    int ballCarrierRegion() const { return ballCarrier >= 0 ? ownRegions[ballCarrier] : 0; }
    std::uint64_t allOwn() const
    {
        return ownIds.size() >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << ownIds.size()) - 1;
    }
};

} // namespace sc
