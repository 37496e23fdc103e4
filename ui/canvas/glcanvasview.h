// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/gl/fieldrenderer.h"

#include <QOpenGLWidget>

#include <functional>

namespace sc {

struct FieldScene;

/// The desktop target of FieldCanvas: a QOpenGLWidget child filling the
/// canvas, drawing with FieldRenderer through the widget context's
/// getProcAddress. It takes no input (the canvas does) and asks the canvas
/// for the scene and view at every paint.
class GlCanvasView : public QOpenGLWidget
{
    Q_OBJECT

public:
    using SceneSource = std::function<const FieldScene &()>;
    using ViewSource = std::function<ViewTransform()>;

    GlCanvasView(SceneSource scene, ViewSource view, QWidget *parent);
    ~GlCanvasView() override;

    /// The format the renderer needs: OpenGL 3.3 core.
    static QSurfaceFormat requiredFormat();
    /// True if this platform can give the canvas an OpenGL 3.3 core
    /// context: not the offscreen or minimal platform, and a context and
    /// an offscreen surface can be made current. Tried once per process.
    static bool isAvailable();

signals:
    /// The context or the renderer could not be set up; the canvas falls
    /// back to OSMesa.
    void failed(const QString &reason);

protected:
    void initializeGL() override;
    void paintGL() override;

private:
    void release();

    SceneSource mScene;
    ViewSource mView;
    FieldRenderer mRenderer;
    bool mFailed = false;
};

} // namespace sc
