// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/paint/vectorpainter.h"

#include "ui/render/gl/shapebatch.h"
#include "ui/render/paint/boardpainter.h"
#include "ui/render/paint/scenepainter.h"
#include "ui/render/scene/renderstyle.h"
#include "ui/render/scene/scenelayout.h"

#include <QGlyphRun>
#include <QPainter>
#include <QPainterPath>

#include <cmath>
#include <numbers>

namespace sc::vectorpainter {

namespace {

/// Batches are laid out at this device-pixel ratio, so that the whole
/// pixels glyph pens and text sizes snap to are a quarter of a logical one.
constexpr double kLayoutRatio = 4;

QColor unpremultiplied(const float c[4])
{
    if (c[3] <= 0)
        return Qt::transparent;
    return QColor::fromRgbF(c[0] / c[3], c[1] / c[3], c[2] / c[3], c[3]);
}

bool visible(const float c[4])
{
    return c[3] > 0;
}

/// Strokes wider than this (device pixels of the batch) keep their alpha:
/// bands such as pass corridors lie over region shades that must show.
constexpr double kFlattenBelowWidth = 4 * kLayoutRatio;

/// @p c blended over @p ground, opaque, for a stroke of @p width. A PDF
/// strokes an opaque solid pen natively (dashes and caps as operators); a
/// translucent one Qt turns into filled outlines of every dash, a hundred
/// times the bytes. Thin strokes lie on the playing surface, so blending
/// them over it looks the same.
QColor opaqueOver(const QColor &c, const QColor &ground, double width)
{
    if (width > kFlattenBelowWidth)
        return c;
    const double a = c.alphaF();
    return QColor::fromRgbF(float(c.redF() * a + ground.redF() * (1 - a)),
                            float(c.greenF() * a + ground.greenF() * (1 - a)),
                            float(c.blueF() * a + ground.blueF() * (1 - a)));
}

/// A pen for strokes of @p width with dashes of @p dash and gaps of @p gap
/// (device pixels; none when dash is 0) starting @p phase into the pattern.
QPen pen(const QColor &color, double width, Qt::PenCapStyle cap, double dash = 0, double gap = 0,
         double phase = 0)
{
    QPen p(color, width, Qt::SolidLine, cap, Qt::RoundJoin);
    if (dash > 0 && width > 0) {
        // Qt counts dashes in pen widths; its caps add what the shaders' do.
        p.setDashPattern({std::max(dash / width, 1e-3), std::max(gap / width, 1e-3)});
        p.setDashOffset(phase / width);
    }
    return p;
}

void segment(QPainter &painter, const ShapeBatch::Shape &s, bool wavy, const QColor &ground)
{
    const QPointF p0(s.a[0], s.a[1]);
    const QPointF p1(s.a[2], s.a[3]);
    const double width = 2.0 * s.b[0];
    painter.setPen(pen(opaqueOver(unpremultiplied(s.fill), ground, width), width, Qt::RoundCap,
                       s.b[1], s.b[2], s.b[3]));
    painter.setBrush(Qt::NoBrush);
    if (!wavy) {
        painter.drawLine(p0, p1);
        return;
    }
    // A sine along the segment, as the wave shader draws it.
    const QPointF d = p1 - p0;
    const double length = std::hypot(d.x(), d.y());
    if (length <= 0)
        return;
    const QPointF along = d / length;
    const QPointF across(-along.y(), along.x());
    const double amplitude = s.c[1];
    const double k = 2 * std::numbers::pi / s.c[3];
    // 16 points a wavelength: smooth at any print size, a few bytes each.
    const int n = std::max(8, int(std::ceil(length / s.c[3] * 16)));
    QPainterPath path(p0);
    for (int i = 1; i <= n; ++i) {
        const double t = length * i / n;
        path.lineTo(p0 + along * t + across * (amplitude * std::sin(k * t)));
    }
    painter.drawPath(path);
}

/// The disc of @p outer less the disc of @p inner: two ellipses and the
/// odd-even rule, four Bezier arcs each (QPainterPath's boolean operations
/// would flatten them into dozens of lines).
QPainterPath annulus(const QPointF &center, double outer, double inner)
{
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    path.addEllipse(center, outer, outer);
    if (inner > 0)
        path.addEllipse(center, inner, inner);
    return path;
}

/// A circle from the angle -pi on, the way the circle shader measures its
/// dashes (clockwise on screen): four Bezier arcs.
QPainterPath arcFromLeft(const QPointF &center, double radius)
{
    const QRectF box(center.x() - radius, center.y() - radius, 2 * radius, 2 * radius);
    QPainterPath path;
    path.arcMoveTo(box, 180);
    path.arcTo(box, 180, -360);
    return path;
}

void circle(QPainter &painter, const ShapeBatch::Shape &s, const QColor &ground)
{
    const QPointF c(s.a[0], s.a[1]);
    const double r = s.a[2];
    const double inner = s.a[3];
    const double dash = s.b[0];
    const double strokeWidth = s.c[1];
    if (dash > 0) {
        // A dashed ring: dashes of the outer radius' arc length, square ends.
        const double mid = (r + inner) / 2;
        const double scale = r > 0 ? mid / r : 1;
        painter.setBrush(Qt::NoBrush);
        painter.setPen(pen(opaqueOver(unpremultiplied(s.fill), ground, r - inner), r - inner,
                           Qt::FlatCap, dash * scale, s.b[1] * scale));
        painter.drawPath(arcFromLeft(c, mid));
        return;
    }
    painter.setPen(Qt::NoPen);
    painter.fillPath(annulus(c, r, inner), unpremultiplied(s.fill));
    if (strokeWidth > 0 && visible(s.stroke))
        painter.fillPath(annulus(c, r, std::max(0.0, r - strokeWidth)), unpremultiplied(s.stroke));
}

QPainterPath roundedRect(const QRectF &rect, double radius)
{
    QPainterPath path;
    if (radius > 0)
        path.addRoundedRect(rect, radius, radius);
    else
        path.addRect(rect);
    return path;
}

void rect(QPainter &painter, const ShapeBatch::Shape &s)
{
    const QRectF r(s.a[0] - s.a[2], s.a[1] - s.a[3], 2.0 * s.a[2], 2.0 * s.a[3]);
    const double corner = s.b[0];
    const double strokeWidth = s.c[1];
    if (visible(s.fill))
        painter.fillPath(roundedRect(r, corner), unpremultiplied(s.fill));
    if (strokeWidth > 0 && visible(s.stroke)) {
        const QRectF in = r.adjusted(strokeWidth, strokeWidth, -strokeWidth, -strokeWidth);
        QPainterPath band = roundedRect(r, corner);
        band.setFillRule(Qt::OddEvenFill);
        if (in.isValid())
            band.addPath(roundedRect(in, std::max(0.0, corner - strokeWidth)));
        painter.fillPath(band, unpremultiplied(s.stroke));
    }
}

void triangle(QPainter &painter, const ShapeBatch::Shape &s)
{
    QPainterPath path(QPointF(s.a[0], s.a[1]));
    path.lineTo(s.a[2], s.a[3]);
    path.lineTo(s.b[0], s.b[1]);
    path.closeSubpath();
    painter.fillPath(path, unpremultiplied(s.fill));
}

/// Consecutive glyphs of one font, size and colour, drawn as one glyph run:
/// a PDF then embeds the font once and writes glyph numbers, not outlines.
class GlyphRuns
{
public:
    explicit GlyphRuns(QPainter &painter) : mPainter(painter) {}
    ~GlyphRuns() { flush(); }

    void add(const ShapeBatch::Glyph &g, const ShapeBatch::GlyphSource &source)
    {
        const QColor color = unpremultiplied(g.color);
        if (!mIndexes.isEmpty() &&
            (source.weight != mWeight || source.pixelSize != mPixelSize || color != mColor))
            flush();
        mWeight = source.weight;
        mPixelSize = source.pixelSize;
        mColor = color;
        mIndexes.append(source.index);
        mPositions.append(source.pen);
    }

    void flush()
    {
        if (mIndexes.isEmpty())
            return;
        QGlyphRun run;
        run.setRawFont(BundledFont::get(mWeight).rawFont(mPixelSize));
        run.setGlyphIndexes(mIndexes);
        run.setPositions(mPositions);
        mPainter.setPen(mColor);
        mPainter.drawGlyphRun(QPointF(0, 0), run);
        mIndexes.clear();
        mPositions.clear();
    }

private:
    QPainter &mPainter;
    FontWeight mWeight = FontWeight::Regular;
    int mPixelSize = 0;
    QColor mColor;
    QList<quint32> mIndexes;
    QList<QPointF> mPositions;
};

void paintShape(QPainter &painter, ShapeBatch::Program program, const ShapeBatch::Shape &s,
                const QColor &ground)
{
    using P = ShapeBatch::Program;
    switch (program) {
    case P::Fills:
        painter.fillRect(QRectF(QPointF(s.a[0], s.a[1]), QPointF(s.a[2], s.a[3])),
                         unpremultiplied(s.fill));
        return;
    case P::Rects:
        rect(painter, s);
        return;
    case P::Segments:
    case P::Waves:
        segment(painter, s, program == P::Waves, ground);
        return;
    case P::Circles:
        circle(painter, s, ground);
        return;
    case P::Triangles:
        triangle(painter, s);
        return;
    case P::Glyphs:
        return;
    }
}

} // namespace

void paintBatch(QPainter &painter, const ShapeBatch &batch)
{
    const bool outlines = batch.glyphSources().size() == batch.glyphs().size();
    const QColor ground = themed(batch.theme(), style::kSlateField);
    for (const ShapeBatch::Run &run : batch.runs()) {
        GlyphRuns glyphs(painter);
        for (int i = run.first; i < run.first + run.count; ++i) {
            if (run.program != ShapeBatch::Program::Glyphs)
                paintShape(painter, run.program, batch.shapes()[std::size_t(i)], ground);
            else if (outlines)
                glyphs.add(batch.glyphs()[std::size_t(i)], batch.glyphSources()[std::size_t(i)]);
        }
    }
}

void paint(QPainter &painter, const QRectF &target, const FieldScene &scene, const QSizeF &logical)
{
    if (logical.isEmpty() || target.isEmpty())
        return;
    paint(painter, target, scene, fitSceneView(scene, logical, kLayoutRatio));
}

void paint(QPainter &painter, const QRectF &target, const FieldScene &scene,
           const ViewTransform &view)
{
    if (!view.isValid() || target.isEmpty())
        return;
    const QSizeF logical = view.viewport();
    const SceneLayout layout = SceneLayout::compute(scene, view.viewport(), kLayoutRatio);
    // No glyph atlas: the text is drawn from the glyphs' outlines, so
    // nothing needs rasterising (the pens are the GL renderer's all the same).
    ShapeBatch board(nullptr, kLayoutRatio);
    ShapeBatch underlay(nullptr, kLayoutRatio);
    ShapeBatch dynamic(nullptr, kLayoutRatio);
    for (ShapeBatch *b : {&board, &underlay, &dynamic}) {
        b->setTheme(scene.theme);
        b->setKeepGlyphSources(true);
    }
    boardpainter::paintBoard(board, scene, view);
    scenepainter::paintUnderlay(underlay, scene, view);
    scenepainter::paintScene(dynamic, scene, view, layout);

    painter.save();
    painter.setClipRect(target, Qt::IntersectClip);
    painter.translate(target.topLeft());
    painter.scale(target.width() / (logical.width() * kLayoutRatio),
                  target.height() / (logical.height() * kLayoutRatio));
    painter.setRenderHint(QPainter::Antialiasing);
    // The slate, and the playing surface a shade lighter, as the GL renderer clears them.
    const QRectF all(0, 0, logical.width() * kLayoutRatio, logical.height() * kLayoutRatio);
    painter.fillRect(all, themed(scene.theme, style::kSlate));
    const Field &f = scene.field;
    const QRectF surface(view.fieldToView(Vec2(-f.length / 2, f.width / 2)) * kLayoutRatio,
                         view.fieldToView(Vec2(f.length / 2, -f.width / 2)) * kLayoutRatio);
    painter.fillRect(surface.normalized().intersected(all),
                     themed(scene.theme, style::kSlateField));
    paintBatch(painter, underlay);
    paintBatch(painter, board);
    paintBatch(painter, dynamic);
    painter.restore();
}

} // namespace sc::vectorpainter
