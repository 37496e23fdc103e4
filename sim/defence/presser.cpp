// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/defence/presser.h"

#include <limits>

namespace sc::sim {

Presser::Presser(const Field &field, Limits limits, double distance)
    : Controller(limits), mGoal(field.opponentGoal()), mDistance(distance)
{
}

const BodyState *Presser::carrierIn(const WorldView &view)
{
    const BodyState *carrier = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const BodyState &attacker : view.ours) {
        const double d = (attacker.position - view.ball).norm();
        if (d < best) {
            carrier = &attacker;
            best = d;
        }
    }
    return carrier;
}

Eigen::Vector2d Presser::aim(const WorldView &seen, const BodyState &self)
{
    const BodyState *carrier = carrierIn(seen);
    if (!carrier)
        return self.position;
    Eigen::Vector2d from = self.position - carrier->position;
    if (from.norm() < 1e-6) // on top of it: come from the goal side
        from = mGoal - carrier->position;
    if (from.norm() < 1e-6)
        return self.position;
    return carrier->position + from.normalized() * mDistance;
}

} // namespace sc::sim
