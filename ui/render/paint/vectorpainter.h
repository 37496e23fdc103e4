// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/scene/fieldscene.h"
#include "ui/render/scene/viewtransform.h"

#include <QRectF>
#include <QSizeF>

class QPainter;

namespace sc {

class ShapeBatch;

/// The field as vector drawing, for PDF playbooks and SVG images: the very
/// ShapeBatch instances the OpenGL renderer draws (board, underlay, scene),
/// painted with QPainter, the text as glyph runs of the bundled font. So
/// a printed board is the board on screen, sharp at any resolution and a
/// few kilobytes a panel. Chalk grain, a per-pixel effect, is left out.
namespace vectorpainter {

/// Paints @p scene laid out for @p logical pixels (as OffscreenRenderer
/// would render it at that size) scaled into @p target.
void paint(QPainter &painter, const QRectF &target, const FieldScene &scene, const QSizeF &logical);
/// Paints @p scene as @p view shows it (a canvas's zoom and pan; its
/// viewport is the logical size) scaled into @p target.
void paint(QPainter &painter, const QRectF &target, const FieldScene &scene,
           const ViewTransform &view);

/// Paints one batch (device pixels) with the painter's current transform.
void paintBatch(QPainter &painter, const ShapeBatch &batch);

} // namespace vectorpainter
} // namespace sc
