// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/canvas/fieldcanvas.h"

#include "ui/canvas/glcanvasview.h"
#include "ui/render/gl/offscreenrenderer.h"
#include "ui/render/scene/scenelayout.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <cmath>

namespace sc {

namespace {

constexpr double kMinZoom = 0.25; // relative to the fitted view
constexpr double kMaxZoom = 12;

bool osMesaForced()
{
    return qEnvironmentVariable("SC_CANVAS_BACKEND")
               .compare(QLatin1String("osmesa"), Qt::CaseInsensitive) == 0;
}

} // namespace

FieldCanvas::FieldCanvas(QWidget *parent) : QWidget(parent)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    if (!osMesaForced() && GlCanvasView::isAvailable()) {
        mGlView = new GlCanvasView([this]() -> const FieldScene & { return mScene; },
                                   [this] { return mView; }, this);
        connect(mGlView, &GlCanvasView::failed, this, [this](const QString &reason) {
            qWarning("FieldCanvas: OpenGL unavailable (%s); drawing through OSMesa",
                     qPrintable(reason));
            // Not now: the failing widget is in the middle of its own paint.
            QMetaObject::invokeMethod(this, &FieldCanvas::useOsMesa, Qt::QueuedConnection);
        });
    }
    fitToWindow();
}

FieldCanvas::~FieldCanvas() = default;

void FieldCanvas::useOsMesa()
{
    if (!mGlView)
        return;
    mGlView->hide();
    mGlView->deleteLater();
    mGlView = nullptr;
    requestFrame();
}

void FieldCanvas::requestFrame()
{
    mFrameStale = true;
    if (mGlView)
        mGlView->update();
    else
        update();
}

void FieldCanvas::setScene(const FieldScene &scene)
{
    const bool fieldChanged = !(scene.field == mScene.field);
    mScene = scene;
    if (!mPointerInside)
        clearHover(mScene);
    if (mFollowWindow || fieldChanged)
        fitToWindow();
    requestFrame();
}

void FieldCanvas::setViewTransform(const ViewTransform &view)
{
    mView = view.resized(QSizeF(size()));
    mFollowWindow = false;
    requestFrame();
    emit viewChanged();
}

void FieldCanvas::fitToWindow()
{
    mView = fitSceneView(mScene, QSizeF(size()), devicePixelRatioF());
    mFollowWindow = true;
    requestFrame();
    emit viewChanged();
}

void FieldCanvas::zoomAt(const QPointF &widgetPos, double factor)
{
    const double fitted = fitSceneView(mScene, QSizeF(size()), devicePixelRatioF()).scale();
    const double wanted = std::clamp(mView.scale() * factor, fitted * kMinZoom, fitted * kMaxZoom);
    if (mView.scale() <= 0 || wanted == mView.scale())
        return;
    mView = mView.zoomedAt(widgetPos, wanted / mView.scale());
    mFollowWindow = false;
    requestFrame();
    emit viewChanged();
}

void FieldCanvas::panBy(const QPointF &delta)
{
    mView = mView.panned(delta);
    mFollowWindow = false;
    requestFrame();
    emit viewChanged();
}

Vec2 FieldCanvas::widgetToField(const QPointF &pos) const
{
    return mView.viewToField(pos);
}

QPointF FieldCanvas::fieldToWidget(const Vec2 &p) const
{
    return mView.fieldToView(p);
}

int FieldCanvas::regionAt(const QPointF &pos) const
{
    const Vec2 p = widgetToField(pos);
    const Field &f = mScene.field;
    if (std::abs(p.x()) > f.length / 2 || std::abs(p.y()) > f.width / 2)
        return 0;
    return f.regionAt(p);
}

QImage FieldCanvas::renderOsMesaFrame()
{
    if (!mOffscreen)
        mOffscreen = std::make_unique<OffscreenRenderer>();
    if (mFrameStale || mFrame.isNull()) {
        mFrame = mOffscreen->render(mScene, mView, devicePixelRatioF());
        mFrameStale = false;
    }
    return mFrame;
}

QImage FieldCanvas::grabFrame()
{
    if (mGlView)
        return mGlView->grabFramebuffer();
    return renderOsMesaFrame();
}

void FieldCanvas::paintEvent(QPaintEvent *)
{
    if (mGlView)
        return; // the child draws
    const QImage frame = renderOsMesaFrame();
    QPainter painter(this);
    if (frame.isNull()) {
        painter.fillRect(rect(), QColor(0x1d, 0x29, 0x23));
        return;
    }
    painter.drawImage(QPointF(0, 0), frame);
}

void FieldCanvas::resizeEvent(QResizeEvent *)
{
    if (mGlView)
        mGlView->setGeometry(rect());
    if (mFollowWindow) {
        fitToWindow();
    } else {
        mView = mView.resized(QSizeF(size()));
        requestFrame();
        emit viewChanged();
    }
}

CanvasMouseEvent FieldCanvas::mapEvent(const QMouseEvent *event) const
{
    CanvasMouseEvent e;
    e.widgetPos = event->position();
    e.field = widgetToField(e.widgetPos);
    e.region = regionAt(e.widgetPos);
    e.button = event->button();
    e.buttons = event->buttons();
    e.modifiers = event->modifiers();
    return e;
}

void FieldCanvas::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::MiddleButton) {
        mPanning = true;
        mPanLast = event->position();
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (mHandler)
        mHandler->mousePressed(mapEvent(event));
}

void FieldCanvas::mouseMoveEvent(QMouseEvent *event)
{
    if (mPanning) {
        panBy(event->position() - mPanLast);
        mPanLast = event->position();
        return;
    }
    mPointerInside = true;
    const CanvasMouseEvent e = mapEvent(event);
    if (mHandler)
        mHandler->mouseMoved(e);
    emit fieldHovered(e.field, e.region);
}

void FieldCanvas::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() == Qt::MiddleButton && mPanning) {
        mPanning = false;
        unsetCursor();
        return;
    }
    if (mHandler)
        mHandler->mouseReleased(mapEvent(event));
}

void FieldCanvas::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (event->button() == Qt::MiddleButton)
        return;
    if (mHandler)
        mHandler->mouseDoubleClicked(mapEvent(event));
}

void FieldCanvas::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0) {
        event->ignore();
        return;
    }
    zoomAt(event->position(), std::pow(1.2, steps));
    event->accept();
}

void FieldCanvas::keyPressEvent(QKeyEvent *event)
{
    if (mHandler && mHandler->keyPressed(event))
        return;
    switch (event->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoomAt(rect().center(), 1.25);
        break;
    case Qt::Key_Minus:
        zoomAt(rect().center(), 1 / 1.25);
        break;
    case Qt::Key_0:
    case Qt::Key_Home:
        fitToWindow();
        break;
    default:
        QWidget::keyPressEvent(event);
    }
}

void FieldCanvas::keyReleaseEvent(QKeyEvent *event)
{
    if (mHandler && mHandler->keyReleased(event))
        return;
    QWidget::keyReleaseEvent(event);
}

void FieldCanvas::leaveEvent(QEvent *event)
{
    mPointerInside = false;
    if (mHandler)
        mHandler->hoverLeft();
    QWidget::leaveEvent(event);
}

} // namespace sc
