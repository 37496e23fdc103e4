// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/scene/viewtransform.h"

#include <algorithm>

namespace sc {

ViewTransform::ViewTransform(const Vec2 &center, double pixelsPerMm, const QSizeF &viewport)
    : mCenter(center), mScale(pixelsPerMm), mViewport(viewport)
{
}

ViewTransform ViewTransform::fit(const QRectF &fieldRect, const QRectF &viewRect,
                                 const QSizeF &viewport)
{
    const QRectF f = fieldRect.normalized();
    if (f.isEmpty() || viewRect.isEmpty())
        return {Vec2(f.center().x(), f.center().y()), 0, viewport};
    const double scale = std::min(viewRect.width() / f.width(), viewRect.height() / f.height());
    // The view rect's centre must show the field rect's centre; shift the
    // transform's centre (which sits at the viewport centre) accordingly.
    const QPointF offset = viewRect.center() - QPointF(viewport.width() / 2, viewport.height() / 2);
    const Vec2 center(f.center().x() - offset.x() / scale, f.center().y() + offset.y() / scale);
    return {center, scale, viewport};
}

QPointF ViewTransform::fieldToView(const Vec2 &p) const
{
    return {mViewport.width() / 2 + (p.x() - mCenter.x()) * mScale,
            mViewport.height() / 2 - (p.y() - mCenter.y()) * mScale};
}

Vec2 ViewTransform::viewToField(const QPointF &p) const
{
    if (mScale <= 0)
        return mCenter;
    return {mCenter.x() + (p.x() - mViewport.width() / 2) / mScale,
            mCenter.y() - (p.y() - mViewport.height() / 2) / mScale};
}

QRectF ViewTransform::visibleFieldRect() const
{
    const Vec2 a = viewToField(QPointF(0, mViewport.height()));
    const Vec2 b = viewToField(QPointF(mViewport.width(), 0));
    return QRectF(QPointF(a.x(), a.y()), QPointF(b.x(), b.y()));
}

ViewTransform ViewTransform::zoomedAt(const QPointF &viewPos, double factor) const
{
    if (mScale <= 0 || factor <= 0)
        return *this;
    const Vec2 anchor = viewToField(viewPos);
    ViewTransform t = *this;
    t.mScale = mScale * factor;
    // Keep the anchor under the cursor: solve fieldToView(anchor) == viewPos.
    t.mCenter = {anchor.x() - (viewPos.x() - mViewport.width() / 2) / t.mScale,
                 anchor.y() + (viewPos.y() - mViewport.height() / 2) / t.mScale};
    return t;
}

ViewTransform ViewTransform::panned(const QPointF &viewDelta) const
{
    if (mScale <= 0)
        return *this;
    ViewTransform t = *this;
    t.mCenter = {mCenter.x() - viewDelta.x() / mScale, mCenter.y() + viewDelta.y() / mScale};
    return t;
}

ViewTransform ViewTransform::resized(const QSizeF &viewport) const
{
    ViewTransform t = *this;
    t.mViewport = viewport;
    return t;
}

} // namespace sc
