// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/scene/scenelayout.h"

#include "ui/render/gl/bundledfont.h"

#include <algorithm>
#include <cmath>

namespace sc {

namespace {

constexpr double kHeatBarWidthEm = 12; // colour bar length in text sizes

double widthOf(const QString &text, double size, double dpr,
               FontWeight weight = FontWeight::Regular)
{
    const int px = std::max(4, int(std::lround(size * dpr)));
    return BundledFont::get(weight).textWidth(text, px) / dpr;
}

} // namespace

QRectF SceneLayout::fieldBounds(const Field &field)
{
    // SSL fields have a 300 mm boundary; show a little more, and enough
    // behind the goal lines for the goals.
    const double side = std::max(380.0, field.goalDepth + 200);
    const double top = 380;
    return QRectF(-field.length / 2 - side, -field.width / 2 - top, field.length + 2 * side,
                  field.width + 2 * top);
}

QString SceneLayout::heatLabel(double value)
{
    if (!std::isfinite(value))
        return QStringLiteral("–");
    const double a = std::abs(value);
    const int decimals = a >= 100 ? 0 : a >= 10 ? 1 : 2;
    return QString::number(value, 'f', decimals);
}

// Over 60 lines before .clang-tidy set the limit; split it when it next changes.
// NOLINTNEXTLINE(readability-function-size)
SceneLayout SceneLayout::compute(const FieldScene &scene, const QSizeF &viewport,
                                 double devicePixelRatio)
{
    SceneLayout l;
    const double w = viewport.width();
    const double h = viewport.height();
    const double dpr = devicePixelRatio > 0 ? devicePixelRatio : 1;
    l.textSize = std::clamp(std::min(w, h * 1.6) / 88, 9.0, 24.0);
    l.titleSize = l.textSize * 1.3;
    const double pad = l.textSize * 0.6;

    double top = 0;
    if (!scene.title.isEmpty() || !scene.subtitle.isEmpty()) {
        l.titleRect = QRectF(0, 0, w, l.titleSize * 2.0);
        top = l.titleRect.bottom();
    }

    // Legend: entries flow left to right in rows, centred; the heatmap's
    // colour bar takes a row of its own after them.
    const double rowHeight = l.textSize * 1.8;
    const double swatch = l.textSize * 1.15;
    const double gap = l.textSize * 0.45;
    const double spacing = l.textSize * 1.4;
    std::vector<std::vector<LegendItem>> rows;
    std::vector<double> rowWidths;
    double x = 0;
    for (int i = 0; i < int(scene.legend.size()); ++i) {
        const double itemWidth =
            swatch + gap + widthOf(scene.legend[std::size_t(i)].text, l.textSize, dpr);
        if (rows.empty() || (x > 0 && x + itemWidth > w - 2 * pad)) {
            rows.emplace_back();
            rowWidths.push_back(0);
            x = 0;
        }
        LegendItem item;
        item.entry = i;
        item.swatch = QRectF(x, -swatch / 2, swatch, swatch);
        item.textPos = QPointF(x + swatch + gap, 0);
        rows.back().push_back(item);
        rowWidths.back() = x + itemWidth;
        x += itemWidth + spacing;
    }
    if (scene.heatmap) {
        const SceneHeatmap &heat = *scene.heatmap;
        double bx = 0;
        if (!heat.title.isEmpty())
            bx = widthOf(heat.title, l.textSize, dpr, FontWeight::Bold) + spacing * 0.6;
        const double minWidth = widthOf(heatLabel(heat.min), l.textSize, dpr);
        bx += minWidth + gap;
        const double barWidth = std::min(l.textSize * kHeatBarWidthEm, w * 0.4);
        LegendItem item;
        item.entry = -1;
        item.swatch = QRectF(bx, -swatch * 0.4, barWidth, swatch * 0.8);
        item.textPos = QPointF(0, 0);
        rows.push_back({item});
        rowWidths.push_back(bx + barWidth + gap + widthOf(heatLabel(heat.max), l.textSize, dpr));
    }

    if (rows.empty() && scene.reserveLegendRow) {
        rows.emplace_back();
        rowWidths.push_back(0);
    }
    double bottom = h;
    if (!rows.empty()) {
        const double bandHeight = rowHeight * double(rows.size()) + pad;
        l.legendRect = QRectF(0, h - bandHeight, w, bandHeight);
        bottom = l.legendRect.top();
        for (std::size_t r = 0; r < rows.size(); ++r) {
            const double offsetX = std::max(pad, (w - rowWidths[r]) / 2);
            const double centerY = l.legendRect.top() + rowHeight * (double(r) + 0.5);
            for (LegendItem item : rows[r]) {
                item.swatch.translate(offsetX, centerY);
                item.textPos += QPointF(offsetX, centerY);
                l.legendItems.push_back(item);
            }
        }
    }
    l.fieldArea = QRectF(0, top, w, std::max(1.0, bottom - top));
    return l;
}

ViewTransform fitSceneView(const FieldScene &scene, const QSizeF &viewport, double devicePixelRatio)
{
    const SceneLayout layout = SceneLayout::compute(scene, viewport, devicePixelRatio);
    return ViewTransform::fit(SceneLayout::fieldBounds(scene.field), layout.fieldArea, viewport);
}

} // namespace sc
