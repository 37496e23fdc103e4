// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/applicability/passlinecache.h"

#include <algorithm>
#include <limits>

namespace sc {

void PassLineCache::startCheck(std::size_t robots)
{
    mRobots = robots;
    if (mStamp.size() < robots * robots) {
        mStamp.assign(robots * robots, 0);
        mNearest2.resize(robots * robots);
    }
    if (++mCurrent == 0) { // wrapped: forget every old distance
        std::fill(mStamp.begin(), mStamp.end(), 0);
        mCurrent = 1;
    }
}

double PassLineCache::nearest2(const World &world, int a, int b)
{
    const std::size_t k = key(a, b);
    if (mStamp[k] == mCurrent)
        return mNearest2[k];
    double nearest = std::numeric_limits<double>::infinity();
    const Vec2 &pa = world.ownPositions[std::size_t(a)];
    const Vec2 &pb = world.ownPositions[std::size_t(b)];
    for (const Vec2 &o : world.opponentPositions)
        nearest = std::min(nearest, squaredDistanceToSegment(o, pa, pb));
    mStamp[k] = mCurrent;
    mNearest2[k] = nearest;
    return nearest;
}

} // namespace sc
