// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/field.h"

#include <algorithm>
#include <cmath>

namespace sc {

int Field::columnAt(const Vec2 &p) const
{
    const int col = int(std::floor((p.x() + length / 2) / regionLength()));
    return std::clamp(col, 0, kColumns - 1);
}

int Field::rowAt(const Vec2 &p) const
{
    const int row = int(std::floor((width / 2 - p.y()) / regionWidth()));
    return std::clamp(row, 0, kRows - 1);
}

Vec2 Field::regionCenter(int region) const
{
    return (regionMin(region) + regionMax(region)) / 2;
}

Vec2 Field::regionMin(int region) const
{
    const int col = regionColumn(region);
    const int row = regionRow(region);
    return {-length / 2 + col * regionLength(), width / 2 - (row + 1) * regionWidth()};
}

Vec2 Field::regionMax(int region) const
{
    const int col = regionColumn(region);
    const int row = regionRow(region);
    return {-length / 2 + (col + 1) * regionLength(), width / 2 - row * regionWidth()};
}

double squaredDistanceToSegment(const Vec2 &p, const Vec2 &a, const Vec2 &b)
{
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    if (len2 <= 0)
        return (p - a).squaredNorm();
    const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    return (p - (a + t * ab)).squaredNorm();
}

} // namespace sc
