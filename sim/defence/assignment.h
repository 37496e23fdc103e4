// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "engine/model/opponentprofile.h"
#include "sim/robotcommand.h"

#include <map>

namespace sc::sim {

using Behaviour = OpponentProfile::Behaviour;

/// The defence of a profile that gives none: the robot nearest its own goal
/// inside its penalty area keeps goal, the others stand.
OpponentProfile::Defence defaultDefence();

/// Which behaviour each defender of @p start.theirs plays, decided once at
/// the start: first the `<robot>` entries by id, then the rules in order,
/// each picking up to `count` robots without a behaviour yet by its role's
/// rule (docs/formats.md, "Simulated opponents: behaviours"). A marker
/// picked by rule gets its attacker here (the unmarked one nearest the
/// defended goal) unless the rule names one. Robots no entry or rule
/// picks are left out: they play `others`.
std::map<int, Behaviour> assignBehaviours(const Field &field,
                                          const OpponentProfile::Defence &defence,
                                          const WorldView &start);

/// Whether @p p is inside the penalty area at +x (the one "theirs" defend).
bool inDefendedPenaltyArea(const Field &field, const Eigen::Vector2d &p);

} // namespace sc::sim
