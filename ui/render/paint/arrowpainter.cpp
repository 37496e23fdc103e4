// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/paint/arrowpainter.h"

#include "ui/render/gl/shapebatch.h"
#include "ui/render/scene/renderstyle.h"

#include <algorithm>
#include <cmath>

namespace sc::arrowpainter {

namespace {

struct Geometry
{
    QPointF start;
    QPointF tip;
    QPointF dir; ///< unit, start to tip
    double length = 0;
    bool valid = false;
};

double opacity(const SceneArrow &arrow)
{
    if (arrow.dimmed)
        return 0.3;
    return arrow.highlighted ? 1.0 : 0.88;
}

QColor withAlpha(QColor c, double alpha)
{
    c.setAlphaF(float(std::clamp(c.alphaF() * alpha, 0.0, 1.0)));
    return c;
}

double widthOf(const SceneArrow &arrow, double lineWidth)
{
    double w = lineWidth * 1.15;
    if (arrow.kind == ArrowKind::Goalshot)
        w *= 1.45;
    if (arrow.highlighted)
        w *= 1.35;
    return w;
}

Geometry geometryOf(const SceneArrow &arrow, const ViewTransform &view, double robotRadius)
{
    Geometry g;
    const QPointF from = view.fieldToView(arrow.from);
    const QPointF to = view.fieldToView(arrow.to);
    const QPointF delta = to - from;
    const double len = std::hypot(delta.x(), delta.y());
    if (len < 1e-6)
        return g;
    g.dir = delta / len;
    // Leave the robot's rim free at the start; a pass ends at the receiver's
    // rim, a dribble or move where the robot will stand (its rim, too, as
    // the board at the next step draws it there); a shot ends in the goal.
    const double startGap = robotRadius * 1.15;
    const double endGap = arrow.kind == ArrowKind::Goalshot ? 0 : robotRadius * 1.15;
    if (len <= startGap + endGap + 4)
        return g;
    g.start = from + g.dir * startGap;
    g.tip = to - g.dir * endGap;
    g.length = len - startGap - endGap;
    g.valid = true;
    return g;
}

void head(ShapeBatch &batch, const QPointF &tip, const QPointF &dir, double w, const QColor &color)
{
    const QPointF n(-dir.y(), dir.x());
    const double length = w * 3.6 + 3;
    const double half = w * 1.9 + 2;
    const QPointF base = tip - dir * length;
    batch.triangle(tip, base + n * half, base - n * half, color);
}

} // namespace

void paintArrow(ShapeBatch &batch, const SceneArrow &arrow, const ViewTransform &view,
                double robotRadius, double lineWidth)
{
    const Geometry g = geometryOf(arrow, view, robotRadius);
    if (!g.valid)
        return;
    const QColor base = arrow.color.isValid() ? arrow.color : style::kChalk;
    const QColor color = withAlpha(base, opacity(arrow));
    const double w = widthOf(arrow, lineWidth);
    const double headLength = w * 3.6 + 3;
    const QPointF shaftEnd = g.tip - g.dir * (headLength * 0.75);

    // A soft glow under highlighted or hovered arrows.
    if (arrow.highlighted || arrow.hovered) {
        const QColor glow = withAlpha(arrow.hovered ? style::kSelection : base, 0.22);
        batch.segment(g.start, g.tip - g.dir * (headLength * 0.4), w + 7, glow);
    }

    LineStyle ls;
    ls.grain = 0.12;
    switch (arrow.kind) {
    case ArrowKind::Pass:
    case ArrowKind::Goalshot:
        break;
    case ArrowKind::Move:
        ls.dash = w * 2.6 + 2;
        ls.gap = w * 1.9 + 2;
        break;
    case ArrowKind::Dribble: {
        // A whole number of waves, so the line starts and ends on its axis.
        const double shaft = std::max(1.0, g.length - headLength * 0.75);
        const double wanted = w * 6 + 8;
        const double waves = std::max(1.0, std::round(shaft / wanted));
        ls.waveLength = shaft / waves;
        ls.waveAmplitude = w * 1.1 + 1.5;
        break;
    }
    }
    batch.segment(g.start, shaftEnd, w, color, ls);
    head(batch, g.tip, g.dir, w, color);
    if (arrow.kind == ArrowKind::Goalshot)
        head(batch, g.tip - g.dir * (headLength * 0.9), g.dir, w, color);
}

void paintArrowLabel(ShapeBatch &batch, const SceneArrow &arrow, const ViewTransform &view,
                     double robotRadius, double lineWidth)
{
    if (arrow.label.isEmpty())
        return;
    const Geometry g = geometryOf(arrow, view, robotRadius);
    if (!g.valid)
        return;
    const QColor base = arrow.color.isValid() ? arrow.color : style::kChalk;
    const double alpha = opacity(arrow);
    const double size = std::clamp(robotRadius * 0.95, 8.0, 20.0);
    const double r = size * 0.78;
    // At the middle of the arrow, nudged off the line so both stay readable.
    const QPointF n(-g.dir.y(), g.dir.x());
    const QPointF c = g.start + g.dir * (g.length * 0.5) + n * (r * 0.9 + lineWidth);
    QColor fill = style::kSlate;
    fill.setAlphaF(float(std::min(1.0, 0.55 + alpha)));
    batch.disc(c, r, fill, std::max(1.2, lineWidth * 0.7), withAlpha(base, alpha));
    batch.text(c, arrow.label, size, withAlpha(base, alpha), FontWeight::Bold,
               Qt::AlignHCenter | Qt::AlignVCenter);
}

} // namespace sc::arrowpainter
