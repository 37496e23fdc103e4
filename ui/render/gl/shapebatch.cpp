// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/gl/shapebatch.h"

#include "ui/render/gl/glyphatlas.h"

#include <algorithm>
#include <cmath>

namespace sc {

namespace {

} // namespace

void ShapeBatch::premultiplied(const QColor &original, float out[4]) const
{
    if (!original.isValid()) {
        std::fill(out, out + 4, 0.0f);
        return;
    }
    const QColor color = themed(mTheme, original);
    const float a = color.alphaF();
    out[0] = color.redF() * a;
    out[1] = color.greenF() * a;
    out[2] = color.blueF() * a;
    out[3] = a;
}

namespace {

ShapeBatch::Shape emptyShape(ShapeBatch::Kind kind)
{
    ShapeBatch::Shape s{};
    s.c[0] = float(int(kind));
    return s;
}

} // namespace

ShapeBatch::ShapeBatch(GlyphAtlas *atlas, double devicePixelRatio)
    : mAtlas(atlas), mDpr(devicePixelRatio > 0 ? devicePixelRatio : 1)
{
}

void ShapeBatch::clear()
{
    mShapes.clear();
    mGlyphs.clear();
    mRuns.clear();
    for (auto &shapes : mGroupShapes)
        shapes.clear();
    mGroupGlyphs.clear();
    mSources.clear();
    mGroupSources.clear();
    mGrouping = false;
    mAtlasOverflow = false;
}

void ShapeBatch::beginGroup()
{
    mGrouping = true;
}

void ShapeBatch::endGroup()
{
    mGrouping = false;
    for (int p = 0; p < kProgramCount - 1; ++p) {
        for (const Shape &s : mGroupShapes[p])
            addShape(s, Program(p));
        mGroupShapes[p].clear();
    }
    for (std::size_t i = 0; i < mGroupGlyphs.size(); ++i)
        addGlyph(mGroupGlyphs[i], mKeepSources ? mGroupSources[i] : GlyphSource{});
    mGroupGlyphs.clear();
    mGroupSources.clear();
}

void ShapeBatch::extendRun(Program program, int index)
{
    if (!mRuns.empty() && mRuns.back().program == program)
        ++mRuns.back().count;
    else
        mRuns.push_back({program, index, 1});
}

void ShapeBatch::addShape(const Shape &shape, Program program)
{
    if (mGrouping) {
        mGroupShapes[int(program)].push_back(shape);
        return;
    }
    mShapes.push_back(shape);
    extendRun(program, int(mShapes.size()) - 1);
}

void ShapeBatch::addGlyph(const Glyph &glyph, const GlyphSource &source)
{
    if (mGrouping) {
        mGroupGlyphs.push_back(glyph);
        if (mKeepSources)
            mGroupSources.push_back(source);
        return;
    }
    mGlyphs.push_back(glyph);
    if (mKeepSources)
        mSources.push_back(source);
    extendRun(Program::Glyphs, int(mGlyphs.size()) - 1);
}

void ShapeBatch::segment(const QPointF &p0, const QPointF &p1, double width, const QColor &color,
                         const LineStyle &style)
{
    Shape s = emptyShape(Kind::Segment);
    QColor c = color;
    double halfWidth = width * mDpr / 2;
    // Lines thinner than a device pixel keep a pixel's width and fade
    // instead, which reads as thinner without breaking into dots.
    if (halfWidth < 0.5) {
        c.setAlphaF(c.alphaF() * float(halfWidth * 2));
        halfWidth = 0.5;
    }
    s.a[0] = d(p0.x());
    s.a[1] = d(p0.y());
    s.a[2] = d(p1.x());
    s.a[3] = d(p1.y());
    s.b[0] = float(halfWidth);
    s.b[1] = d(style.dash);
    s.b[2] = d(style.gap);
    s.b[3] = d(style.dashPhase);
    s.c[1] = d(style.waveAmplitude);
    s.c[2] = float(style.grain);
    s.c[3] = d(style.waveLength);
    premultiplied(c, s.fill);
    addShape(s,
             style.waveAmplitude > 0 && style.waveLength > 0 ? Program::Waves : Program::Segments);
}

void ShapeBatch::disc(const QPointF &center, double radius, const QColor &fill, double strokeWidth,
                      const QColor &stroke)
{
    Shape s = emptyShape(Kind::Circle);
    s.a[0] = d(center.x());
    s.a[1] = d(center.y());
    s.a[2] = d(radius);
    s.c[1] = d(strokeWidth);
    premultiplied(fill, s.fill);
    premultiplied(stroke, s.stroke);
    addShape(s, Program::Circles);
}

void ShapeBatch::ring(const QPointF &center, double radius, double width, const QColor &color,
                      double dash, double gap)
{
    Shape s = emptyShape(Kind::Circle);
    s.a[0] = d(center.x());
    s.a[1] = d(center.y());
    s.a[2] = d(radius);
    s.a[3] = std::max(0.0f, d(radius - width));
    s.b[0] = d(dash);
    s.b[1] = d(gap);
    premultiplied(color, s.fill);
    addShape(s, Program::Circles);
}

void ShapeBatch::fill(const QRectF &rect, const QColor &color)
{
    const QRectF r = rect.normalized();
    Shape s = emptyShape(Kind::Rect);
    s.a[0] = std::round(d(r.left()));
    s.a[1] = std::round(d(r.top()));
    s.a[2] = std::round(d(r.right()));
    s.a[3] = std::round(d(r.bottom()));
    if (s.a[2] <= s.a[0] || s.a[3] <= s.a[1])
        return;
    premultiplied(color, s.fill);
    addShape(s, Program::Fills);
}

void ShapeBatch::rect(const QRectF &rect, const QColor &fill, double cornerRadius,
                      double strokeWidth, const QColor &stroke)
{
    const QRectF r = rect.normalized();
    Shape s = emptyShape(Kind::Rect);
    s.a[0] = d(r.center().x());
    s.a[1] = d(r.center().y());
    s.a[2] = d(r.width() / 2);
    s.a[3] = d(r.height() / 2);
    s.b[0] = d(std::min({cornerRadius, r.width() / 2, r.height() / 2}));
    s.c[1] = d(strokeWidth);
    premultiplied(fill, s.fill);
    premultiplied(stroke, s.stroke);
    addShape(s, Program::Rects);
}

void ShapeBatch::triangle(const QPointF &p0, const QPointF &p1, const QPointF &p2,
                          const QColor &fill)
{
    Shape s = emptyShape(Kind::Triangle);
    s.a[0] = d(p0.x());
    s.a[1] = d(p0.y());
    s.a[2] = d(p1.x());
    s.a[3] = d(p1.y());
    s.b[0] = d(p2.x());
    s.b[1] = d(p2.y());
    premultiplied(fill, s.fill);
    addShape(s, Program::Triangles);
}

int ShapeBatch::devicePixelSize(double pixelSize) const
{
    return std::max(4, int(std::lround(pixelSize * mDpr)));
}

double ShapeBatch::textWidth(QStringView text, double pixelSize, FontWeight weight) const
{
    return BundledFont::get(weight).textWidth(text, devicePixelSize(pixelSize)) / mDpr;
}

QString ShapeBatch::elided(const QString &text, double maxWidth, double pixelSize,
                           FontWeight weight) const
{
    if (textWidth(text, pixelSize, weight) <= maxWidth)
        return text;
    const QString ellipsis = QStringLiteral("\u2026");
    QString cut = text;
    while (!cut.isEmpty() && textWidth(cut + ellipsis, pixelSize, weight) > maxWidth)
        cut.chop(1);
    return cut.isEmpty() ? QString() : cut.trimmed() + ellipsis;
}

QRectF ShapeBatch::text(const QPointF &anchor, QStringView text, double pixelSize,
                        const QColor &color, FontWeight weight, Qt::Alignment alignment)
{
    const BundledFont &font = BundledFont::get(weight);
    const int px = devicePixelSize(pixelSize);
    double width = 0;
    const std::vector<PlacedGlyph> glyphs = font.layout(text, px, &width);

    // Everything below is in device pixels.
    double x = anchor.x() * mDpr;
    double baseline = anchor.y() * mDpr;
    if (alignment & Qt::AlignRight)
        x -= width;
    else if (alignment & Qt::AlignHCenter)
        x -= width / 2;
    if (alignment & Qt::AlignTop)
        baseline += font.ascent(px);
    else if (alignment & Qt::AlignBottom)
        baseline -= font.descent(px);
    else if (alignment & Qt::AlignVCenter)
        baseline += font.capHeight(px) / 2;
    // Whole-pixel pens: glyphs land exactly as the atlas rasterised them.
    x = std::round(x);
    baseline = std::round(baseline);

    float rgba[4];
    premultiplied(color, rgba);
    for (const PlacedGlyph &g : glyphs) {
        const GlyphSource source{g.index, weight, px, QPointF(std::round(x + g.x), baseline)};
        if (!mAtlas) {
            // Nothing to rasterise: only an outline painter (vectorpainter.h)
            // draws this batch, from the sources and the colour.
            if (mKeepSources) {
                Glyph q{};
                std::copy(rgba, rgba + 4, q.color);
                addGlyph(q, source);
            }
            continue;
        }
        const std::optional<GlyphAtlas::Entry> entry = mAtlas->glyph(weight, g.index, px);
        if (!entry) {
            mAtlasOverflow = true;
            break;
        }
        if (entry->rect.isEmpty())
            continue;
        Glyph q{};
        q.rect[0] = float(std::round(x + g.x) + entry->bearing.x());
        q.rect[1] = float(baseline + entry->bearing.y());
        q.rect[2] = float(entry->rect.width());
        q.rect[3] = float(entry->rect.height());
        q.uv[0] = float(entry->rect.x());
        q.uv[1] = float(entry->rect.y());
        q.uv[2] = float(entry->rect.x() + entry->rect.width());
        q.uv[3] = float(entry->rect.y() + entry->rect.height());
        std::copy(rgba, rgba + 4, q.color);
        addGlyph(q, source);
    }
    const double top = baseline - font.ascent(px);
    return QRectF(x / mDpr, top / mDpr, width / mDpr, (font.ascent(px) + font.descent(px)) / mDpr);
}

} // namespace sc
