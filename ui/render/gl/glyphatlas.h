// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/gl/bundledfont.h"

#include <QPoint>
#include <QRect>

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace sc {

/// Glyph coverage rasterised from the bundled font's outlines into one
/// 8-bit texture image, packed in shelves. Each glyph is rasterised once per
/// integer pixel size and kept until the atlas is full; the renderer then
/// clears it and lays the frame out again. The GPU copy is the renderer's:
/// it uploads dirtyRect() and calls markClean().
class GlyphAtlas
{
public:
    struct Entry
    {
        QRect rect;     ///< in the atlas image; empty for blank glyphs (space)
        QPoint bearing; ///< top-left of rect relative to the pen on the baseline
    };

    explicit GlyphAtlas(int size = 1024);

    /// The glyph's entry, rasterising it if needed; nullopt when the atlas is full.
    std::optional<Entry> glyph(FontWeight weight, quint32 index, int pixelSize);

    void clear();
    int size() const { return mSize; }
    const std::uint8_t *pixels() const { return mPixels.data(); }
    /// Rows touched since markClean(); empty when the GPU copy is current.
    QRect dirtyRect() const { return mDirty; }
    void markClean() { mDirty = {}; }
    /// Increases on every clear(), so that cached layouts know they are stale.
    int generation() const { return mGeneration; }

private:
    static std::uint64_t key(FontWeight weight, quint32 index, int pixelSize)
    {
        return (std::uint64_t(weight == FontWeight::Bold) << 63) |
               (std::uint64_t(pixelSize) << 32) | index;
    }
    std::optional<QRect> allocate(int w, int h);

    int mSize;
    std::vector<std::uint8_t> mPixels;
    std::unordered_map<std::uint64_t, Entry> mEntries;
    QRect mDirty;
    int mShelfX = 0;
    int mShelfY = 0;
    int mShelfHeight = 0;
    int mGeneration = 0;
};

} // namespace sc
