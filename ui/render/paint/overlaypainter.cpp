// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/paint/overlaypainter.h"

#include "ui/render/gl/shapebatch.h"
#include "ui/render/scene/renderstyle.h"

#include <algorithm>

namespace sc::overlaypainter {

namespace {

constexpr int kHeatBarSteps = 48;

QColor withAlpha(QColor c, double alpha)
{
    c.setAlphaF(float(std::clamp(alpha, 0.0, 1.0)));
    return c;
}

/// A band's backdrop, so that the overlay stays readable when the field is
/// zoomed or panned under it. In a fitted view the band is plain slate and
/// needs none (that saves a large blended area per frame).
void backdrop(ShapeBatch &batch, const QRectF &band, const QRectF &fieldOnScreen)
{
    if (band.intersects(fieldOnScreen))
        batch.fill(band, withAlpha(style::kSlate.darker(125), 0.86));
}

void paintTitle(ShapeBatch &batch, const FieldScene &scene, const SceneLayout &l,
                const QRectF &fieldOnScreen)
{
    if (l.titleRect.isEmpty())
        return;
    backdrop(batch, l.titleRect, fieldOnScreen);
    const double y = l.titleRect.center().y();
    const double x = l.textSize * 1.2;
    QRectF box;
    if (!scene.title.isEmpty())
        box = batch.text(QPointF(x, y), scene.title, l.titleSize, style::kChalk, FontWeight::Bold,
                         Qt::AlignLeft | Qt::AlignVCenter);
    if (!scene.subtitle.isEmpty()) {
        const double sx = box.isEmpty() ? x : box.right() + l.textSize * 1.1;
        const QString text = batch.elided(scene.subtitle, l.titleRect.right() - x - sx, l.textSize);
        batch.text(QPointF(sx, y), text, l.textSize, withAlpha(style::kChalk, 0.72),
                   FontWeight::Regular, Qt::AlignLeft | Qt::AlignVCenter);
    }
}

/// @p text in lines of at most @p maxWidth, broken at spaces and at the
/// text's own line breaks; at most @p maxLines, the last elided if more.
QStringList wrappedLines(const ShapeBatch &batch, const QString &text, double maxWidth, double size,
                         int maxLines)
{
    QStringList lines;
    const QStringList paragraphs = text.trimmed().split(u'\n');
    for (const QString &paragraph : paragraphs) {
        QString line;
        for (const QString &word : paragraph.split(u' ', Qt::SkipEmptyParts)) {
            const QString longer = line.isEmpty() ? word : line + u' ' + word;
            if (line.isEmpty() || batch.textWidth(longer, size) <= maxWidth) {
                line = longer;
                continue;
            }
            lines << line;
            line = word;
        }
        lines << line;
    }
    if (lines.size() > maxLines) {
        lines.resize(maxLines);
        lines.back() += QStringLiteral(" \u2026");
    }
    for (QString &line : lines)
        line = batch.elided(line, maxWidth, size);
    return lines;
}

/// The shown step's note: a small paper box in the field's top right
/// corner, over the field (it never moves the board).
void paintNote(ShapeBatch &batch, const FieldScene &scene, const SceneLayout &l)
{
    if (scene.note.trimmed().isEmpty())
        return;
    constexpr int kMaxLines = 5;
    const double size = l.textSize;
    const double pad = size * 0.6;
    const double lineHeight = size * 1.35;
    const double maxWidth = std::min(l.fieldArea.width() * 0.42, size * 24);
    const QStringList lines = wrappedLines(batch, scene.note, maxWidth, size, kMaxLines);
    double width = 0;
    for (const QString &line : lines)
        width = std::max(width, batch.textWidth(line, size));
    const QRectF box(l.fieldArea.right() - pad - width - 2 * pad, l.fieldArea.top() + pad,
                     width + 2 * pad, lineHeight * double(lines.size()) + pad);
    batch.rect(box, withAlpha(style::kNotePaper, 0.94), size * 0.25, 1,
               style::kNotePaper.darker(160));
    for (int i = 0; i < int(lines.size()); ++i)
        batch.text(QPointF(box.left() + pad, box.top() + pad / 2 + lineHeight * (i + 0.5)),
                   lines[i], size, style::kNoteInk, FontWeight::Regular,
                   Qt::AlignLeft | Qt::AlignVCenter);
}

void paintHeatBar(ShapeBatch &batch, const SceneHeatmap &heat, const SceneLayout::LegendItem &item,
                  const SceneLayout &l)
{
    const QRectF bar = item.swatch;
    const double y = bar.center().y();
    const QColor text = withAlpha(style::kChalk, 0.9);
    const double gap = l.textSize * 0.45;
    if (!heat.title.isEmpty())
        batch.text(QPointF(item.textPos.x(), y), heat.title, l.textSize, text, FontWeight::Bold,
                   Qt::AlignLeft | Qt::AlignVCenter);
    batch.text(QPointF(bar.left() - gap, y), SceneLayout::heatLabel(heat.min), l.textSize, text,
               FontWeight::Regular, Qt::AlignRight | Qt::AlignVCenter);
    batch.text(QPointF(bar.right() + gap, y), SceneLayout::heatLabel(heat.max), l.textSize, text,
               FontWeight::Regular, Qt::AlignLeft | Qt::AlignVCenter);
    const double step = bar.width() / kHeatBarSteps;
    for (int i = 0; i < kHeatBarSteps; ++i) {
        // Fills snap to whole pixels, so neighbouring cells join without seams.
        const QRectF cell(bar.left() + i * step, bar.top(), step, bar.height());
        batch.fill(cell, style::heatColor((i + 0.5) / kHeatBarSteps));
    }
    batch.rect(bar, QColor(), 2, 1, withAlpha(style::kChalk, 0.7));
}

void paintLegend(ShapeBatch &batch, const FieldScene &scene, const SceneLayout &l,
                 const QRectF &fieldOnScreen)
{
    if (l.legendRect.isEmpty() || l.legendItems.empty())
        return; // an empty reserved row shows nothing
    backdrop(batch, l.legendRect, fieldOnScreen);
    for (const SceneLayout::LegendItem &item : l.legendItems) {
        if (item.entry < 0) {
            if (scene.heatmap)
                paintHeatBar(batch, *scene.heatmap, item, l);
            continue;
        }
        const SceneLegendEntry &e = scene.legend[std::size_t(item.entry)];
        const QColor color = e.color.isValid() ? e.color : style::kChalk;
        if (e.dashed) {
            batch.rect(item.swatch, withAlpha(color, 0.22), 2, 1.5, withAlpha(color, 0.9));
        } else {
            batch.rect(item.swatch, withAlpha(color, 0.95), item.swatch.height() * 0.5, 1.2,
                       color.darker(200));
        }
        batch.text(item.textPos, e.text, l.textSize, withAlpha(style::kChalk, 0.92),
                   FontWeight::Regular, Qt::AlignLeft | Qt::AlignVCenter);
    }
}

} // namespace

void paintOverlays(ShapeBatch &batch, const FieldScene &scene, const SceneLayout &layout,
                   const ViewTransform &view)
{
    const QRectF bounds = SceneLayout::fieldBounds(scene.field);
    const QRectF onScreen =
        QRectF(view.fieldToView(Vec2(bounds.left(), bounds.top())),
               view.fieldToView(Vec2(bounds.right(), bounds.bottom())))
            .normalized()
            .adjusted(1, 1, -1, -1); // a fitted view touches the bands; that is no overlap
    paintTitle(batch, scene, layout, onScreen);
    paintLegend(batch, scene, layout, onScreen);
    paintNote(batch, scene, layout);
}

} // namespace sc::overlaypainter
