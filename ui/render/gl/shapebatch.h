// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/gl/bundledfont.h"
#include "ui/render/scene/theme.h"

#include <QColor>
#include <QPointF>
#include <QRectF>

#include <vector>

namespace sc {

class GlyphAtlas;

/// How a line is stroked: solid, dashed (lengths in logical pixels) or wavy.
struct LineStyle
{
    double dash = 0; ///< 0 = solid
    double gap = 0;
    double dashPhase = 0;
    double waveAmplitude = 0; ///< 0 = straight
    double waveLength = 0;
    double grain = 0; ///< chalk grain, 0..1
};

/// The CPU side of one frame: every shape as an instance for one of the
/// renderer's GL programs (rectangles, other analytic-antialiased shapes,
/// atlas glyphs), in drawing order. Callers work in logical pixels; the batch stores device
/// pixels (logical x device-pixel ratio), so frames are crisp at any ratio.
class ShapeBatch
{
public:
    enum class Kind : int
    {
        Segment = 0,
        Circle = 1,
        Rect = 2,
        Triangle = 3
    };

    /// One shape instance; the layout matches the rect and shape programs' attributes.
    struct Shape
    {
        float a[4]; ///< segment p0,p1 | circle centre,r,inner r | rect centre,half size | tri p0,p1
        float b[4]; ///< segment half width,dash,gap,phase | circle dash,gap | rect corner | tri p2
        float fill[4];   ///< premultiplied RGBA
        float stroke[4]; ///< premultiplied RGBA
        float c[4];      ///< kind (informative: the program decides), stroke width
                         ///< (segment: wave amplitude), grain, wave length
    };
    struct Glyph
    {
        float rect[4]; ///< x, y, w, h in device pixels
        float uv[4];   ///< atlas texels: x0, y0, x1, y1
        float color[4];
    };
    /// One program per kind of shape: llvmpipe runs every branch of a
    /// shader, so one program for all kinds would make every pixel pay for
    /// all of them.
    enum class Program
    {
        Fills,
        Rects,
        Segments,
        Waves,
        Circles,
        Triangles,
        Glyphs
    };
    static constexpr int kProgramCount = 7;
    /// Consecutive instances of one program: one draw call.
    struct Run
    {
        Program program;
        int first;
        int count;
    };

    /// Where a glyph quad came from, for drawing it as an outline instead
    /// (vectorpainter.h): the glyph, its size and its pen on the baseline.
    struct GlyphSource
    {
        quint32 index = 0;
        FontWeight weight = FontWeight::Regular;
        int pixelSize = 0; ///< device pixels
        QPointF pen;       ///< device pixels
    };

    ShapeBatch(GlyphAtlas *atlas, double devicePixelRatio);

    void clear();

    /// Every colour added from now on is shown as @p theme shows it.
    void setTheme(Theme theme) { mTheme = theme; }
    Theme theme() const { return mTheme; }
    /// Keeps a GlyphSource per glyph (glyphSources(), same order as
    /// glyphs()); off by default, the screen does not need them. Without an
    /// atlas the glyphs are then kept unrasterised, for vectorpainter.h.
    void setKeepGlyphSources(bool keep) { mKeepSources = keep; }
    const std::vector<GlyphSource> &glyphSources() const { return mSources; }
    double devicePixelRatio() const { return mDpr; }

    /// Within a group, what is added is drawn by program: fills and
    /// rectangles, then segments, circles, triangles and last all text,
    /// each in the order added. A layer of many small things (robots and their labels)
    /// then costs a few draw calls instead of two per robot. Groups do not
    /// nest.
    void beginGroup();
    void endGroup();

    void segment(const QPointF &p0, const QPointF &p1, double width, const QColor &color,
                 const LineStyle &style = {});
    void disc(const QPointF &center, double radius, const QColor &fill, double strokeWidth = 0,
              const QColor &stroke = {});
    /// A ring between radius - width and radius, optionally dashed.
    void ring(const QPointF &center, double radius, double width, const QColor &color,
              double dash = 0, double gap = 0);
    /// A flat fill of an axis-aligned rectangle snapped to device pixels:
    /// no antialiasing needed, and the cheapest thing to draw, for the big
    /// areas (region shades, heatmap cells, band backdrops).
    void fill(const QRectF &rect, const QColor &color);
    /// A rectangle with rounded corners and an inner stroke, antialiased.
    void rect(const QRectF &rect, const QColor &fill, double cornerRadius = 0,
              double strokeWidth = 0, const QColor &stroke = {});
    void triangle(const QPointF &p0, const QPointF &p1, const QPointF &p2, const QColor &fill);

    /// One line of text; @p anchor is placed by @p alignment (any of
    /// left/right/hcenter with top/bottom/vcenter/baseline, where vcenter
    /// centres digits and capitals). Returns the text's box (logical px).
    QRectF text(const QPointF &anchor, QStringView text, double pixelSize, const QColor &color,
                FontWeight weight = FontWeight::Regular,
                Qt::Alignment alignment = Qt::AlignLeft | Qt::AlignBaseline);
    /// Width in logical pixels of @p text as text() would draw it.
    double textWidth(QStringView text, double pixelSize,
                     FontWeight weight = FontWeight::Regular) const;
    /// @p text shortened with an ellipsis to fit @p maxWidth logical pixels.
    QString elided(const QString &text, double maxWidth, double pixelSize,
                   FontWeight weight = FontWeight::Regular) const;
    /// The device pixel size text() rasterises @p pixelSize at.
    int devicePixelSize(double pixelSize) const;

    /// True if a glyph did not fit into the atlas: clear the atlas and
    /// build the frame again.
    bool atlasOverflowed() const { return mAtlasOverflow; }

    const std::vector<Shape> &shapes() const { return mShapes; }
    const std::vector<Glyph> &glyphs() const { return mGlyphs; }
    const std::vector<Run> &runs() const { return mRuns; }

private:
    void addShape(const Shape &shape, Program program);
    void addGlyph(const Glyph &glyph, const GlyphSource &source);
    void extendRun(Program program, int index);
    void premultiplied(const QColor &color, float out[4]) const;
    float d(double logical) const { return float(logical * mDpr); }

    GlyphAtlas *mAtlas;
    double mDpr;
    bool mAtlasOverflow = false;
    std::vector<Shape> mShapes;
    std::vector<Glyph> mGlyphs;
    std::vector<Run> mRuns;
    bool mGrouping = false;
    std::vector<Shape> mGroupShapes[kProgramCount - 1]; ///< by program, glyphs apart
    std::vector<Glyph> mGroupGlyphs;
    Theme mTheme = Theme::Board;
    bool mKeepSources = false;
    std::vector<GlyphSource> mSources;
    std::vector<GlyphSource> mGroupSources;
};

} // namespace sc
