// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/applicability/world.h"

#include <cstdint>
#include <vector>

namespace sc {

/// For the consistency check: the squared distance from the pass line
/// between two own robots to the nearest opponent centre, computed once per
/// robot pair and check however many pass-line conditions ask (the segment
/// is the same; only the clearance differs). Used per check, from one thread.
class PassLineCache
{
public:
    /// Forgets every distance, for a check on a world with @p robots own
    /// robots; costs nothing per pair.
    void startCheck(std::size_t robots);
    bool known(int a, int b) const { return mStamp[key(a, b)] == mCurrent; }
    /// The squared distance for robots @p a and @p b of @p world (infinite
    /// without opponents), computed if not known.
    double nearest2(const World &world, int a, int b);

private:
    std::size_t key(int a, int b) const
    {
        return a < b ? std::size_t(a) * mRobots + std::size_t(b)
                     : std::size_t(b) * mRobots + std::size_t(a);
    }

    std::vector<double> mNearest2;
    std::vector<std::uint32_t> mStamp; ///< valid where equal to mCurrent
    std::uint32_t mCurrent = 0;
    std::size_t mRobots = 0;
};

} // namespace sc
