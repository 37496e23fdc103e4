// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/scene/fieldscene.h"
#include "ui/render/scene/scenelayout.h"
#include "ui/render/scene/viewtransform.h"

namespace sc {

class ShapeBatch;

/// Title and legend, fixed to the viewport where SceneLayout put them.
namespace overlaypainter {

/// @p view tells whether the field reaches under a band (zoomed or panned);
/// only then does the band get a backdrop of its own.
void paintOverlays(ShapeBatch &batch, const FieldScene &scene, const SceneLayout &layout,
                   const ViewTransform &view);

} // namespace overlaypainter
} // namespace sc
