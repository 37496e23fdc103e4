// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/situation.h"

namespace sc {

int Situation::indexOfOwn(int id) const
{
    for (int i = 0; i < int(own.size()); ++i)
        if (own[i].id == id)
            return i;
    return -1;
}

int Situation::ballCarrierIndex() const
{
    if (ballCarrierId)
        return indexOfOwn(*ballCarrierId);
    if (!ball)
        return -1;
    int best = -1;
    double bestD2 = kBallCarrierDistance * kBallCarrierDistance;
    for (int i = 0; i < int(own.size()); ++i) {
        const double d2 = (own[i].position - *ball).squaredNorm();
        if (d2 <= bestD2) {
            bestD2 = d2;
            best = i;
        }
    }
    return best;
}

} // namespace sc
