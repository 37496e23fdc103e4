// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"
#include "engine/selection/coachmap.h"
#include "ui/render/scene/fieldscene.h"

namespace sc {

/// The Coach map as a heatmap: each region coloured by the probability of
/// the plan the Coach would most likely pick with the ball there and
/// labelled with that plan's name (wrapped, and abbreviated by the painter
/// where the cell is too narrow) and its probability; regions where no plan
/// is applicable stay unfilled. The GUI's panel and `coach map --output`
/// draw this same scene.
FieldScene buildCoachMapScene(const Planbase &planbase, const CoachMap &map);

} // namespace sc
