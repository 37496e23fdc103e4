// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/paint/boardpainter.h"

#include "ui/render/gl/shapebatch.h"
#include "ui/render/scene/renderstyle.h"

#include <algorithm>

namespace sc::boardpainter {

namespace {

QColor chalk(double alpha)
{
    QColor c = style::kChalk;
    c.setAlphaF(float(alpha));
    return c;
}

QPointF at(const ViewTransform &view, double x, double y)
{
    return view.fieldToView(Vec2(x, y));
}

/// A rectangle outline in field coordinates as chalk lines, leaving out the
/// left or right side (the one on a goal line) when asked.
void outline(ShapeBatch &batch, const ViewTransform &view, double x0, double y0, double x1,
             double y1, double width, const QColor &color, const LineStyle &ls, bool openLeft,
             bool openRight)
{
    const QPointF a = at(view, x0, y0), b = at(view, x1, y0), c = at(view, x1, y1),
                  d = at(view, x0, y1);
    batch.segment(a, b, width, color, ls);
    batch.segment(d, c, width, color, ls);
    if (!openRight)
        batch.segment(b, c, width, color, ls);
    if (!openLeft)
        batch.segment(a, d, width, color, ls);
}

} // namespace

static void paintRegionNumbers(ShapeBatch &batch, const FieldScene &scene,
                               const ViewTransform &view);

Metrics Metrics::of(const Field &field, const ViewTransform &view)
{
    Metrics m;
    m.lineWidth = std::clamp(view.toView(18), 1.3, 4.0);
    m.cellHeight = view.toView(field.regionWidth());
    m.numberSize = std::clamp(m.cellHeight * 0.17, 7.0, 18.0);
    return m;
}

// Over 60 lines before .clang-tidy set the limit; split it when it next changes.
// NOLINTNEXTLINE(readability-function-size)
void paintBoard(ShapeBatch &batch, const FieldScene &scene, const ViewTransform &view)
{
    const Field &f = scene.field;
    const Metrics m = Metrics::of(f, view);
    const double hl = f.length / 2;
    const double hw = f.width / 2;
    // Nothing on the board overlaps in a way that order would show.
    batch.beginGroup();
    LineStyle chalkLine;
    chalkLine.grain = 0.22;

    if (scene.showGrid) {
        LineStyle dashed;
        dashed.dash = std::max(3.0, m.lineWidth * 2.2);
        dashed.gap = std::max(3.0, m.lineWidth * 2.0);
        const double w = std::max(1.0, m.lineWidth * 0.55);
        const QColor c = chalk(0.26);
        for (int col = 1; col < kColumns; ++col) {
            const double x = -hl + col * f.regionLength();
            batch.segment(at(view, x, hw), at(view, x, -hw), w, c, dashed);
        }
        for (int row = 1; row < kRows; ++row) {
            const double y = hw - row * f.regionWidth();
            batch.segment(at(view, -hl, y), at(view, hl, y), w, c, dashed);
        }
    }

    const QColor line = chalk(0.92);
    outline(batch, view, -hl, -hw, hl, hw, m.lineWidth, line, chalkLine, false, false);
    batch.segment(at(view, 0, hw), at(view, 0, -hw), m.lineWidth, line, chalkLine);
    const double r = view.toView(f.centerRadius);
    batch.ring(at(view, 0, 0), r + m.lineWidth / 2, m.lineWidth, line);
    batch.disc(at(view, 0, 0), std::max(1.5, m.lineWidth * 1.1), line);

    // Defence areas (rectangles since 2018) and goals behind the goal lines.
    const double dd = f.defenseDepth;
    const double dw = f.defenseWidth / 2;
    outline(batch, view, -hl, -dw, -hl + dd, dw, m.lineWidth, line, chalkLine, true, false);
    outline(batch, view, hl - dd, -dw, hl, dw, m.lineWidth, line, chalkLine, false, true);
    const double gw = f.goalWidth / 2;
    const double gd = f.goalDepth;
    const double post = m.lineWidth * 1.6;
    for (const double side : {-1.0, 1.0}) {
        const double x0 = side * hl;
        const double x1 = side * (hl + gd);
        batch.fill(QRectF(at(view, x0, gw), at(view, x1, -gw)), chalk(0.12));
        outline(batch, view, std::min(x0, x1), -gw, std::max(x0, x1), gw, post, chalk(0.95), {},
                side > 0, side < 0);
    }

    // Which side is whose, written in the margin above the goal lines.
    const double labelSize = std::clamp(m.numberSize * 0.95, 7.0, 15.0);
    const QPointF ownCorner = at(view, -hl, hw);
    const QPointF oppCorner = at(view, hl, hw);
    const double above = labelSize * 0.55;
    batch.text(ownCorner + QPointF(0, -above), QStringLiteral("own goal"), labelSize, chalk(0.55),
               FontWeight::Regular, Qt::AlignLeft | Qt::AlignBottom);
    batch.text(oppCorner + QPointF(0, -above), QStringLiteral("attack \u2192"), labelSize,
               chalk(0.55), FontWeight::Regular, Qt::AlignRight | Qt::AlignBottom);

    paintRegionNumbers(batch, scene, view);
    batch.endGroup();
}

/// Region numbers in the top-left corner of every cell.
static void paintRegionNumbers(ShapeBatch &batch, const FieldScene &scene,
                               const ViewTransform &view)
{
    if (!scene.showRegionNumbers)
        return;
    const Field &f = scene.field;
    const Metrics m = Metrics::of(f, view);
    if (m.cellHeight < 14)
        return; // too small to read; the numbers would only be noise
    const QColor c = chalk(0.5);
    const double inset = std::max(2.0, m.numberSize * 0.35);
    for (int region = 1; region <= kRegionCount; ++region) {
        const Vec2 min = f.regionMin(region);
        const Vec2 max = f.regionMax(region);
        const QPointF topLeft = at(view, min.x(), max.y()) + QPointF(inset, inset);
        batch.text(topLeft, QString::number(region), m.numberSize, c, FontWeight::Regular,
                   Qt::AlignLeft | Qt::AlignTop);
    }
}

} // namespace sc::boardpainter
