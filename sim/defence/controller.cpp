// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/defence/controller.h"

namespace sc::sim {

RoleDefaults roleDefaults(OpponentProfile::Role role)
{
    using Role = OpponentProfile::Role;
    switch (role) {
    case Role::Keeper:
        return {{2000, 0.2}, 100};
    case Role::Mark:
        return {{2500, 0.25}, 300};
    case Role::Zone:
        return {{2000, 0.25}, 0};
    case Role::Press:
        // 380 mm centre to centre: about 200 mm short of contact between
        // robots 180 mm across.
        return {{3000, 0.2}, 380};
    case Role::Stand:
        break;
    }
    return {{0, 0}, 0};
}

Limits limitsOf(const OpponentProfile::Behaviour &behaviour)
{
    const Limits defaults = roleDefaults(behaviour.role).limits;
    return {behaviour.speed.value_or(defaults.speed),
            behaviour.reaction.value_or(defaults.reaction)};
}

double distanceOf(const OpponentProfile::Behaviour &behaviour)
{
    return behaviour.distance.value_or(roleDefaults(behaviour.role).distance);
}

const BodyState *findBody(const std::vector<BodyState> &bodies, int id)
{
    for (const BodyState &body : bodies)
        if (body.id == id)
            return &body;
    return nullptr;
}

} // namespace sc::sim
