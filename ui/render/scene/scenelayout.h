// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/scene/fieldscene.h"
#include "ui/render/scene/viewtransform.h"

#include <QRectF>
#include <QSizeF>

#include <vector>

namespace sc {

/// Where the overlays of a frame go (logical pixels): a title band above
/// the field and a legend band below it, both fixed to the viewport so that
/// zoom and pan move only the field. The renderer and the canvas's
/// fitToWindow() use the same layout.
struct SceneLayout
{
    struct LegendItem
    {
        int entry = -1;  ///< index into FieldScene::legend; -1 for the heatmap bar
        QRectF swatch;   ///< colour box (or the heatmap's colour bar)
        QPointF textPos; ///< left end of the text, vertically centred
    };

    QRectF titleRect;      ///< empty without title and subtitle
    QRectF legendRect;     ///< empty without legend entries and heatmap
    QRectF fieldArea;      ///< the rest: where fit() puts the field and its margin
    double textSize = 12;  ///< overlay text, logical px
    double titleSize = 16; ///< title text, logical px
    std::vector<LegendItem> legendItems;

    static SceneLayout compute(const FieldScene &scene, const QSizeF &viewport,
                               double devicePixelRatio = 1);
    /// The field with the margin around it that a fitted view shows (mm).
    static QRectF fieldBounds(const Field &field);
    /// How the legend writes a heatmap value (its minimum and maximum).
    static QString heatLabel(double value);
};

/// The view that shows the whole field of @p scene in @p viewport, leaving
/// room for its title and legend.
ViewTransform fitSceneView(const FieldScene &scene, const QSizeF &viewport,
                           double devicePixelRatio = 1);

} // namespace sc
