// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"

namespace sc::ssl {

/// The one turn between vision and planbase coordinates. Planbases are
/// written for a team that attacks +x; vision gives the league's field, on
/// which our goal is on +x in one half of a game (`blue_team_on_positive_half`
/// and our colour). Then every position is turned by 180° about the centre,
/// both ways: x and y times -1. Otherwise the two coordinates are the same.
struct FieldTurn
{
    bool turned = false; ///< our goal is on +x

    /// A position (mm) that vision gives, as the planbase sees it.
    Vec2 toPlanbase(const Vec2 &vision) const { return vision * sign(); }
    /// A position (mm) in planbase coordinates, as vision gives it: the
    /// inverse of toPlanbase().
    Vec2 toVision(const Vec2 &planbase) const { return planbase * sign(); }

    bool operator==(const FieldTurn &) const = default;

private:
    double sign() const { return turned ? -1.0 : 1.0; }
};

} // namespace sc::ssl
