// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/scene/fieldscene.h"
#include "ui/render/scene/viewtransform.h"

namespace sc {

class ShapeBatch;

/// Action arrows as a coach reads them at a glance: a pass is a straight
/// arrow, a dribble a wavy one, a move dashed, a goalshot a bold double
/// arrow into the goal; each carries its step number in a badge.
namespace arrowpainter {

/// @p robotRadius is the drawn robot radius in view pixels: arrows start
/// and end at the robots' rims rather than under them.
void paintArrow(ShapeBatch &batch, const SceneArrow &arrow, const ViewTransform &view,
                double robotRadius, double lineWidth);
/// The step badges, drawn after all arrows so that no shaft covers a number.
void paintArrowLabel(ShapeBatch &batch, const SceneArrow &arrow, const ViewTransform &view,
                     double robotRadius, double lineWidth);

} // namespace arrowpainter
} // namespace sc
