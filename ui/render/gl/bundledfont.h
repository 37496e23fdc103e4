// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPainterPath>
#include <QRawFont>
#include <QString>

#include <unordered_map>
#include <vector>

namespace sc {

enum class FontWeight
{
    Regular,
    Bold
};

/// A glyph placed by text layout: its index in the font and the pen
/// position (pixels from the start of the run, on the baseline).
struct PlacedGlyph
{
    quint32 index = 0;
    double x = 0;
};

/// DejaVu Sans, compiled into sc_render as a Qt resource, so that text looks
/// the same on every machine whatever fonts it has. Glyphs come from the
/// font's outlines, never from platform rasterisation or hinting; advances
/// are the unhinted design advances scaled to the pixel size.
///
/// Needs a QGuiApplication (QRawFont asks the platform integration for a
/// font engine); see ensureGuiApplication(). Not thread-safe: use it from
/// the thread that renders.
class BundledFont
{
public:
    /// The loaded font of @p weight; loaded once per process from the resource.
    static const BundledFont &get(FontWeight weight);
    /// Registers the bundled faces with QFontDatabase (for QPainter text,
    /// e.g. in the playbook) and returns their family name.
    static QString familyName();

    bool isValid() const { return mRaw.isValid(); }

    /// Lays out one line of @p text at @p pixelSize; @p width receives the
    /// advance of the whole run.
    std::vector<PlacedGlyph> layout(QStringView text, double pixelSize,
                                    double *width = nullptr) const;
    double textWidth(QStringView text, double pixelSize) const;
    /// The font at @p pixelSize, for QPainter::drawGlyphRun (vector output
    /// embeds it once and writes glyph numbers).
    QRawFont rawFont(double pixelSize) const;
    /// Outline of a glyph at @p pixelSize, origin on the baseline, y down.
    QPainterPath glyphPath(quint32 index, double pixelSize) const;

    double ascent(double pixelSize) const { return mAscent * pixelSize; }
    double descent(double pixelSize) const { return mDescent * pixelSize; }
    /// Height of a capital letter or digit above the baseline.
    double capHeight(double pixelSize) const { return mCapHeight * pixelSize; }

private:
    explicit BundledFont(const QString &resource);

    QRawFont mRaw; ///< at kReferenceSize; everything scales linearly from it
    double mAscent = 0.9;
    double mDescent = 0.25;
    double mCapHeight = 0.73;
    mutable std::unordered_map<quint32, QPainterPath> mPaths; ///< at 1 px
};

} // namespace sc
