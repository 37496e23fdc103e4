// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/gl/glyphatlas.h"

#include <QImage>
#include <QPainter>

#include <cmath>

namespace sc {

namespace {
constexpr int kPadding = 1; // keeps linear sampling from bleeding between glyphs
}

GlyphAtlas::GlyphAtlas(int size) : mSize(size), mPixels(std::size_t(size) * std::size_t(size), 0) {}

void GlyphAtlas::clear()
{
    std::fill(mPixels.begin(), mPixels.end(), 0);
    mEntries.clear();
    mShelfX = mShelfY = mShelfHeight = 0;
    mDirty = QRect(0, 0, mSize, mSize);
    ++mGeneration;
}

std::optional<QRect> GlyphAtlas::allocate(int w, int h)
{
    if (w + kPadding > mSize || h + kPadding > mSize)
        return std::nullopt;
    if (mShelfX + w + kPadding > mSize) {
        mShelfY += mShelfHeight;
        mShelfX = 0;
        mShelfHeight = 0;
    }
    if (mShelfY + h + kPadding > mSize)
        return std::nullopt;
    const QRect rect(mShelfX + kPadding, mShelfY + kPadding, w, h);
    mShelfX += w + kPadding;
    mShelfHeight = std::max(mShelfHeight, h + kPadding);
    return rect;
}

std::optional<GlyphAtlas::Entry> GlyphAtlas::glyph(FontWeight weight, quint32 index, int pixelSize)
{
    const std::uint64_t k = key(weight, index, pixelSize);
    if (auto it = mEntries.find(k); it != mEntries.end())
        return it->second;

    const QPainterPath path = BundledFont::get(weight).glyphPath(index, pixelSize);
    const QRectF box = path.boundingRect();
    Entry entry;
    if (path.isEmpty() || box.isEmpty()) {
        mEntries.emplace(k, entry);
        return entry;
    }
    // Rasterise with the pen origin on a whole pixel, so that a glyph drawn
    // at a whole-pixel pen position lands exactly as rasterised.
    const int left = int(std::floor(box.left()));
    const int top = int(std::floor(box.top()));
    const int w = int(std::ceil(box.right())) - left + 1;
    const int h = int(std::ceil(box.bottom())) - top + 1;
    const std::optional<QRect> rect = allocate(w, h);
    if (!rect)
        return std::nullopt;

    QImage image(w, h, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.translate(-left, -top);
        painter.fillPath(path, Qt::white);
    }
    for (int y = 0; y < h; ++y) {
        const auto *src = reinterpret_cast<const QRgb *>(image.constScanLine(y));
        std::uint8_t *dst = mPixels.data() + std::size_t(rect->y() + y) * std::size_t(mSize) +
                            std::size_t(rect->x());
        for (int x = 0; x < w; ++x)
            dst[x] = std::uint8_t(qAlpha(src[x]));
    }
    entry.rect = *rect;
    entry.bearing = QPoint(left, top);
    mEntries.emplace(k, entry);
    mDirty |= QRect(0, rect->y(), mSize, rect->height());
    return entry;
}

} // namespace sc
