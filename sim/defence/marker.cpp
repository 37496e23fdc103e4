// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/defence/marker.h"

#include <limits>

namespace sc::sim {

Marker::Marker(const Field &field, Limits limits, std::optional<int> attacker, double distance)
    : Controller(limits), mGoal(field.opponentGoal()), mAttacker(attacker), mDistance(distance)
{
}

const BodyState *Marker::attackerIn(const WorldView &seen, const BodyState &self) const
{
    if (mAttacker)
        return findBody(seen.ours, *mAttacker);
    const BodyState *nearest = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const BodyState &attacker : seen.ours) {
        const double d = (attacker.position - self.position).norm();
        if (d < best) {
            nearest = &attacker;
            best = d;
        }
    }
    return nearest;
}

Eigen::Vector2d Marker::aim(const WorldView &seen, const BodyState &self)
{
    const BodyState *attacker = attackerIn(seen, self);
    if (!attacker) // off the field (or not there yet): hold
        return self.position;
    const Eigen::Vector2d toGoal = mGoal - attacker->position;
    if (toGoal.norm() < 1e-6)
        return self.position;
    return attacker->position + toGoal.normalized() * mDistance;
}

} // namespace sc::sim
