// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"

namespace sc {

/// Across the long axis: row r becomes row 7-r, so region 19 (left wing)
/// becomes 69 (right wing); anything but 1..80 is returned as it is.
int mirroredRegion(int region);
RegionSet mirroredRegions(const RegionSet &regions);

/// The plan mirrored across the long axis: every condition's regions and
/// every dribble's and move's target (passes and shots follow their roles).
/// Its name is left alone (planname.h mirrors names).
Plan mirroredPlan(Plan plan);

} // namespace sc
