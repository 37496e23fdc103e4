// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "ui/canvas/canvasinputhandler.h"
#include "ui/render/scene/fieldscene.h"
#include "ui/render/scene/viewtransform.h"

#include <QImage>
#include <QWidget>

#include <memory>

namespace sc {

class GlCanvasView;
class OffscreenRenderer;

/// The field on screen, for the editor's blackboard and the simulation
/// panel. It draws a FieldScene with the one FieldRenderer, choosing at run
/// time where the frames go: a QOpenGLWidget child on a desktop with
/// OpenGL 3.3, else (the offscreen or minimal platform, where
/// QOpenGLWidget crashes, or when no context can be made) OSMesa into an
/// image painted in paintEvent(). Both look and behave the same.
///
/// The canvas maps mouse positions to field coordinates and regions, zooms
/// with the wheel around the cursor and pans with the middle button; left
/// and right buttons, moves and keys go to the input handler (the active
/// tool). Until the user zooms or pans, the view follows the window size.
/// Set SC_CANVAS_BACKEND=osmesa to force the OSMesa path.
class FieldCanvas : public QWidget
{
    Q_OBJECT

public:
    explicit FieldCanvas(QWidget *parent = nullptr);
    ~FieldCanvas() override;

    void setScene(const FieldScene &scene);
    const FieldScene &scene() const { return mScene; }

    Vec2 widgetToField(const QPointF &pos) const;
    QPointF fieldToWidget(const Vec2 &p) const;
    /// Region 1..80 under a widget position, 0 outside the field lines.
    int regionAt(const QPointF &pos) const;

    ViewTransform viewTransform() const { return mView; }
    void setViewTransform(const ViewTransform &view);
    /// Shows the whole field again and follows the window size from now on.
    void fitToWindow();
    /// Zooms by @p factor keeping the field point under @p widgetPos in place.
    void zoomAt(const QPointF &widgetPos, double factor);
    void panBy(const QPointF &delta);

    /// The frame as the canvas shows it (with its device pixel ratio).
    QImage grabFrame();
    bool isUsingOsMesa() const { return mGlView == nullptr; }

    /// The tool that receives mouse and key input; not owned, may be null.
    void setInputHandler(CanvasInputHandler *handler) { mHandler = handler; }
    CanvasInputHandler *inputHandler() const { return mHandler; }

    QSize sizeHint() const override { return {900, 620}; }
    QSize minimumSizeHint() const override { return {240, 170}; }

signals:
    /// The pointer is over @p field (mm), in @p region (0 outside the field).
    void fieldHovered(const sc::Vec2 &field, int region);
    /// Zoom, pan or a resize changed the view.
    void viewChanged();

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void keyReleaseEvent(QKeyEvent *event) override;
    void leaveEvent(QEvent *event) override;

private:
    void useOsMesa();
    void requestFrame();
    CanvasMouseEvent mapEvent(const QMouseEvent *event) const;
    QImage renderOsMesaFrame();

    FieldScene mScene;
    ViewTransform mView;
    bool mFollowWindow = true;
    /// False after the pointer left: the tools' hover marks are not drawn.
    bool mPointerInside = true;
    CanvasInputHandler *mHandler = nullptr;
    GlCanvasView *mGlView = nullptr;
    std::unique_ptr<OffscreenRenderer> mOffscreen;
    QImage mFrame;
    bool mFrameStale = true;
    bool mPanning = false;
    QPointF mPanLast;
};

} // namespace sc
