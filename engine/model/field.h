// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/regionset.h"

#include <Eigen/Core>

namespace sc {

using Vec2 = Eigen::Vector2d;

/// Field geometry in millimetres, origin at the centre, +x towards the
/// opponent goal, +y towards the top touchline. Defaults: SSL Division B.
struct Field
{
    /// Readers accept field lengths and widths within [kMinSize, kMaxSize]
    /// mm, other field dimensions within (0, kMaxSize], and positions with
    /// |x|, |y| <= kMaxCoordinate mm; anything else (NaN and infinities
    /// included) is an error in the document, so no later arithmetic sees
    /// an absurd number.
    static constexpr double kMinSize = 100;
    static constexpr double kMaxSize = 1e5;
    static constexpr double kMaxCoordinate = 1e6;

    double length = 9000;
    double width = 6000;
    double goalWidth = 1000;
    double goalDepth = 180;
    double defenseDepth = 1000; ///< along x, from the goal line
    double defenseWidth = 2000; ///< along y
    double centerRadius = 500;

    double regionLength() const { return length / kColumns; }
    double regionWidth() const { return width / kRows; }

    /// 0-based column and row of a point, clamped to the grid.
    int columnAt(const Vec2 &p) const;
    int rowAt(const Vec2 &p) const;
    /// Region 1..80 of a point; points outside the field belong to the
    /// nearest border region.
    int regionAt(const Vec2 &p) const { return rowAt(p) * kColumns + columnAt(p) + 1; }

    /// Centre of region 1..80, the position used wherever a region stands for one.
    Vec2 regionCenter(int region) const;
    /// Lower-left and upper-right corners (min x/y, max x/y) of a region.
    Vec2 regionMin(int region) const;
    Vec2 regionMax(int region) const;

    /// Centre of the opponent goal mouth (on the goal line at +x).
    Vec2 opponentGoal() const { return {length / 2, 0}; }

    bool operator==(const Field &) const = default;
};

/// 0-based row and column of a region number 1..80.
inline int regionRow(int region)
{
    return (region - 1) / kColumns;
}
inline int regionColumn(int region)
{
    return (region - 1) % kColumns;
}

/// Squared distance from point p to the segment a-b.
double squaredDistanceToSegment(const Vec2 &p, const Vec2 &a, const Vec2 &b);

} // namespace sc
