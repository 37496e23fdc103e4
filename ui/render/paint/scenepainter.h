// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/scene/fieldscene.h"
#include "ui/render/scene/scenelayout.h"
#include "ui/render/scene/viewtransform.h"

namespace sc {

class ShapeBatch;

/// Everything of a scene that is not the board. The underlay (the heatmap)
/// goes under the board's chalk lines and numbers; the rest over them, in
/// this order: region shades, hover cell, corridors and circles, arrows,
/// robots, ball, step badges, rubber band, then the overlays (title,
/// legend) fixed to the viewport.
namespace scenepainter {

void paintUnderlay(ShapeBatch &batch, const FieldScene &scene, const ViewTransform &view);
void paintScene(ShapeBatch &batch, const FieldScene &scene, const ViewTransform &view,
                const SceneLayout &layout);
/// The robots' drawn radius in view pixels: true to scale, but never so
/// small that an id no longer fits.
double robotRadius(const FieldScene &scene, const ViewTransform &view);

/// What a robot disc of radius @p radius writes for @p text (a role): the
/// whole name if it fits at a readable size, else an abbreviation ("Striker"
/// -> "St", "LeftWing" -> "LW"); the legend keeps the full name.
struct DiscLabel
{
    QString text;
    double size = 0; ///< pixel size
};
DiscLabel fitDiscLabel(const QString &text, double radius, double textSize);

} // namespace scenepainter
} // namespace sc
