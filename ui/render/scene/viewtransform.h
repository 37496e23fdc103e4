// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"

#include <QPointF>
#include <QRectF>
#include <QSizeF>

namespace sc {

/// Maps field millimetres (y up) to view pixels (logical, y down) and back:
/// a centre in the field, a uniform scale and the viewport it fills. Zoom
/// and pan make new transforms; nothing here knows about widgets or GL.
class ViewTransform
{
public:
    ViewTransform() = default;
    ViewTransform(const Vec2 &center, double pixelsPerMm, const QSizeF &viewport);

    /// Shows all of @p fieldRect (mm, any orientation) as large as fits,
    /// centred in @p viewRect (logical pixels) of a @p viewport.
    static ViewTransform fit(const QRectF &fieldRect, const QRectF &viewRect,
                             const QSizeF &viewport);

    QPointF fieldToView(const Vec2 &p) const;
    Vec2 viewToField(const QPointF &p) const;
    /// Length in view pixels of @p mm millimetres.
    double toView(double mm) const { return mm * mScale; }

    Vec2 center() const { return mCenter; }
    double scale() const { return mScale; } ///< logical pixels per mm
    QSizeF viewport() const { return mViewport; }
    bool isValid() const { return mScale > 0 && !mViewport.isEmpty(); }
    /// The part of the field plane that the viewport shows (mm, y up:
    /// top() is the lowest y).
    QRectF visibleFieldRect() const;

    /// Scales by @p factor keeping the field point under @p viewPos in place.
    ViewTransform zoomedAt(const QPointF &viewPos, double factor) const;
    /// Moves the picture by @p viewDelta pixels.
    ViewTransform panned(const QPointF &viewDelta) const;
    /// The same centre and scale in a viewport of another size.
    ViewTransform resized(const QSizeF &viewport) const;

    bool operator==(const ViewTransform &) const = default;

private:
    Vec2 mCenter = Vec2::Zero();
    double mScale = 0;
    QSizeF mViewport;
};

} // namespace sc
