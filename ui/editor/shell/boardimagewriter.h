// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/scene/fieldscene.h"
#include "ui/render/scene/viewtransform.h"

#include <QSize>
#include <QString>

#include <optional>

namespace sc {

/// What *File ▸ Export ▸ Board image* writes: the format follows the
/// file's suffix (.png or .svg).
struct BoardImageRequest
{
    QString path;
    QSize size;                 ///< logical pixels (the SVG's user units)
    Theme theme = Theme::Board; ///< replaces the scene's own theme
    /// The part of the field to show: a canvas's zoom and pan, fitted into
    /// size (more of the field where the aspects differ); none: the whole board.
    std::optional<ViewTransform> view;
};

/// Writes @p scene, the board as the canvas shows it less the pointer's
/// hover marks, through the renderers `coach render` uses: PNG through
/// OffscreenRenderer, SVG through vectorpainter::paint (the very shape
/// batches the GL renderer draws) into a QSvgGenerator. Saved atomically;
/// false with the reason in @p error on failure.
bool writeBoardImage(FieldScene scene, const BoardImageRequest &request, QString *error);

/// What @p view shows, fitted into @p size logical pixels.
ViewTransform viewForImage(const ViewTransform &view, QSize size);

/// Whether @p path names a format writeBoardImage() knows.
bool isBoardImageFormat(const QString &path);

} // namespace sc
