// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/field.h"

#include <algorithm>
#include <cmath>

namespace sc {

namespace {

/// floor(@p cell) clamped to [0, @p count - 1] in floating point before it
/// becomes an int: a huge, infinite or NaN cell (a robot far away, a
/// degenerate field) must not reach the conversion, which would be
/// undefined. NaN goes to 0.
int clampedCell(double cell, int count)
{
    const double c = std::floor(cell);
    if (!(c >= 0))
        return 0;
    return c >= count - 1 ? count - 1 : int(c);
}

} // namespace

int Field::columnAt(const Vec2 &p) const
{
    return clampedCell((p.x() + length / 2) / regionLength(), kColumns);
}

int Field::rowAt(const Vec2 &p) const
{
    return clampedCell((width / 2 - p.y()) / regionWidth(), kRows);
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
