// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/gl/bundledfont.h"

#include <cmath>
#include <QFont>

#include <QFile>
#include <QFontDatabase>
#include <QTransform>

namespace sc {

namespace {

// Outlines and advances are taken at this size and scaled: with hinting off
// they scale linearly, so one font object serves every pixel size.
constexpr double kReferenceSize = 256;

const QString kRegularResource = QStringLiteral(":/sc/fonts/DejaVuSans.ttf");
const QString kBoldResource = QStringLiteral(":/sc/fonts/DejaVuSans-Bold.ttf");

QByteArray readResource(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

} // namespace

BundledFont::BundledFont(const QString &resource)
{
    const QByteArray data = readResource(resource);
    if (data.isEmpty())
        return;
    mRaw = QRawFont(data, kReferenceSize, QFont::PreferNoHinting);
    if (!mRaw.isValid())
        return;
    mAscent = mRaw.ascent() / kReferenceSize;
    mDescent = mRaw.descent() / kReferenceSize;
    const quint32 digit = mRaw.glyphIndexesForString(QStringLiteral("8")).value(0);
    const QRectF box = mRaw.pathForGlyph(digit).boundingRect();
    if (!box.isEmpty())
        mCapHeight = -box.top() / kReferenceSize;
}

const BundledFont &BundledFont::get(FontWeight weight)
{
    static const BundledFont regular(kRegularResource);
    static const BundledFont bold(kBoldResource);
    return weight == FontWeight::Bold ? bold : regular;
}

QString BundledFont::familyName()
{
    static const QString family = [] {
        QString name;
        for (const QString &resource : {kRegularResource, kBoldResource}) {
            const int id = QFontDatabase::addApplicationFontFromData(readResource(resource));
            const QStringList families = QFontDatabase::applicationFontFamilies(id);
            if (name.isEmpty() && !families.isEmpty())
                name = families.first();
        }
        return name.isEmpty() ? QStringLiteral("DejaVu Sans") : name;
    }();
    return family;
}

std::vector<PlacedGlyph> BundledFont::layout(QStringView text, double pixelSize,
                                             double *width) const
{
    std::vector<PlacedGlyph> glyphs;
    double pen = 0;
    if (mRaw.isValid() && !text.isEmpty()) {
        const QString string = text.toString();
        const QList<quint32> indexes = mRaw.glyphIndexesForString(string);
        const QList<QPointF> advances =
            mRaw.advancesForGlyphIndexes(indexes, QRawFont::KernedAdvances);
        const double scale = pixelSize / kReferenceSize;
        glyphs.reserve(std::size_t(indexes.size()));
        for (qsizetype i = 0; i < indexes.size(); ++i) {
            glyphs.push_back({indexes[i], pen});
            pen += advances.value(i).x() * scale;
        }
    }
    if (width)
        *width = pen;
    return glyphs;
}

double BundledFont::textWidth(QStringView text, double pixelSize) const
{
    double width = 0;
    layout(text, pixelSize, &width);
    return width;
}

QRawFont BundledFont::rawFont(double pixelSize) const
{
    // Through the font database, where familyName() registered the same
    // files: a raw font made from bytes has no face a PDF could embed, and
    // Qt would write every glyph as an outline.
    QFont font(familyName());
    font.setBold(this == &get(FontWeight::Bold));
    font.setHintingPreference(QFont::PreferNoHinting);
    font.setPixelSize(std::max(1, int(std::lround(pixelSize))));
    QRawFont raw = QRawFont::fromFont(font);
    raw.setPixelSize(pixelSize);
    return raw;
}

QPainterPath BundledFont::glyphPath(quint32 index, double pixelSize) const
{
    if (!mRaw.isValid())
        return {};
    auto it = mPaths.find(index);
    if (it == mPaths.end()) {
        const QPainterPath path = mRaw.pathForGlyph(index);
        it = mPaths
                 .emplace(index,
                          QTransform::fromScale(1 / kReferenceSize, 1 / kReferenceSize).map(path))
                 .first;
    }
    return QTransform::fromScale(pixelSize, pixelSize).map(it->second);
}

} // namespace sc
