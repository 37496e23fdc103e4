// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/canvas/glcanvasview.h"

#include "ui/render/scene/fieldscene.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>

namespace sc {

GlCanvasView::GlCanvasView(SceneSource scene, ViewSource view, QWidget *parent)
    : QOpenGLWidget(parent), mScene(std::move(scene)), mView(std::move(view))
{
    setFormat(requiredFormat());
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setFocusPolicy(Qt::NoFocus);
}

GlCanvasView::~GlCanvasView()
{
    // QOpenGLWidget's destructor, which runs after this one, destroys the
    // context and so emits aboutToBeDestroyed: by then this object is only
    // a QOpenGLWidget, and calling release() on it is undefined (a Debug
    // build of Qt aborts: "class destructor may have already run"). So cut
    // the connection first and release here, with the context made current
    // while the renderer still exists.
    if (QOpenGLContext *c = context())
        disconnect(c, &QOpenGLContext::aboutToBeDestroyed, this, &GlCanvasView::release);
    release();
}

QSurfaceFormat GlCanvasView::requiredFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(0);
    format.setStencilBufferSize(0);
    return format;
}

bool GlCanvasView::isAvailable()
{
    static const bool available = [] {
        const QString platform = QGuiApplication::platformName();
        // QOpenGLWidget crashes on these; they have no GL worth asking.
        if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal") ||
            platform == QLatin1String("vnc") || platform.isEmpty())
            return false;
        QOpenGLContext context;
        context.setFormat(requiredFormat());
        if (!context.create())
            return false;
        const QSurfaceFormat got = context.format();
        if (got.majorVersion() * 10 + got.minorVersion() < 33)
            return false;
        QOffscreenSurface surface;
        surface.setFormat(context.format());
        surface.create();
        if (!surface.isValid() || !context.makeCurrent(&surface))
            return false;
        const bool hasEntryPoints = context.getProcAddress("glDrawArraysInstanced") != nullptr;
        context.doneCurrent();
        return hasEntryPoints;
    }();
    return available;
}

void GlCanvasView::initializeGL()
{
    QOpenGLContext *context = QOpenGLContext::currentContext();
    connect(context, &QOpenGLContext::aboutToBeDestroyed, this, &GlCanvasView::release,
            Qt::DirectConnection);
    QString error;
    const auto resolve = [context](const char *name) { return context->getProcAddress(name); };
    if (!mRenderer.initialize(resolve, &error)) {
        mFailed = true;
        emit failed(error);
    }
}

void GlCanvasView::paintGL()
{
    if (mFailed || !mRenderer.isInitialized())
        return;
    const ViewTransform view = mView();
    if (view.isValid())
        mRenderer.render(mScene(), view, devicePixelRatioF());
}

void GlCanvasView::release()
{
    if (!mRenderer.isInitialized() || !context())
        return;
    makeCurrent();
    mRenderer.releaseResources();
    doneCurrent();
}

} // namespace sc
