// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/scene/fieldscene.h"
#include "ui/render/scene/viewtransform.h"

namespace sc {

class ShapeBatch;

/// The board under every scene, drawn in chalk (the slate itself is the
/// renderer's background pass): touch and goal lines, halfway line, centre circle, defence areas
/// and goals, the 8x10 grid and which side is whose. It depends only on the field, the toggles and
/// the view, which is why the renderer keeps its instances in a buffer of their own and builds them
/// only when those change.
namespace boardpainter {

/// Sizes shared by the board and what is drawn on it (logical pixels).
struct Metrics
{
    double lineWidth = 2;  ///< field lines
    double cellHeight = 0; ///< one region's height on screen
    double numberSize = 10;

    static Metrics of(const Field &field, const ViewTransform &view);
};

void paintBoard(ShapeBatch &batch, const FieldScene &scene, const ViewTransform &view);

} // namespace boardpainter
} // namespace sc
