// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/gl/offscreenrenderer.h"

#include "ui/render/scene/scenelayout.h"

#include <GL/osmesa.h>

#include <QOpenGLContext>
#include <QSurface>

#include <cmath>

namespace sc {

namespace {

/// Makes the OSMesa context current for one frame and afterwards gives
/// the thread back the Qt context it had (the editor may export a
/// playbook between two frames of its QOpenGLWidget).
class CurrentScope
{
public:
    CurrentScope() : mQtContext(QOpenGLContext::currentContext())
    {
        if (mQtContext)
            mQtSurface = mQtContext->surface();
    }
    ~CurrentScope()
    {
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        if (mQtContext && mQtSurface) {
            mQtContext->doneCurrent();
            mQtContext->makeCurrent(mQtSurface);
        }
    }
    CurrentScope(const CurrentScope &) = delete;
    CurrentScope &operator=(const CurrentScope &) = delete;

private:
    QOpenGLContext *mQtContext;
    QSurface *mQtSurface = nullptr;
};

// OSMesa writes bytes in the order its format names; on a little-endian
// machine BGRA bytes are exactly QImage's 32-bit ARGB words.
#if Q_BYTE_ORDER == Q_LITTLE_ENDIAN
constexpr GLenum kOsMesaFormat = OSMESA_BGRA;
constexpr QImage::Format kImageFormat = QImage::Format_ARGB32_Premultiplied;
#else
constexpr GLenum kOsMesaFormat = OSMESA_RGBA;
constexpr QImage::Format kImageFormat = QImage::Format_RGBA8888_Premultiplied;
#endif

using FinishFunction = void (*)();

constexpr int kMaxSize = 16384; // llvmpipe's largest framebuffer

} // namespace

class OffscreenRenderer::Private
{
public:
    OSMesaContext context = nullptr;
    FieldRenderer renderer;
    FinishFunction finish = nullptr;
    QString error;
    QImage image; ///< reused while no caller holds on to the last frame
    unsigned dummy[4] = {};

    bool makeCurrent(void *buffer, int w, int h)
    {
        if (!OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, w, h)) {
            error = QStringLiteral("OSMesaMakeCurrent failed for %1x%2").arg(w).arg(h);
            return false;
        }
        // Row 0 at the top, as QImage stores it: OSMesa flips while it
        // copies the finished frame into our buffer, for free.
        OSMesaPixelStore(OSMESA_Y_UP, 0);
        return true;
    }
};

OffscreenRenderer::OffscreenRenderer() : d(std::make_unique<Private>())
{
    const int attribs[] = {OSMESA_FORMAT,
                           int(kOsMesaFormat),
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    d->context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!d->context)
        d->error = QStringLiteral("cannot create an OSMesa OpenGL 3.3 core context");
}

OffscreenRenderer::~OffscreenRenderer()
{
    if (!d->context)
        return;
    {
        CurrentScope scope;
        if (d->renderer.isInitialized() && d->makeCurrent(d->dummy, 1, 1))
            d->renderer.releaseResources();
    }
    OSMesaDestroyContext(d->context);
}

bool OffscreenRenderer::isValid() const
{
    return d->context != nullptr;
}

QString OffscreenRenderer::errorString() const
{
    return d->error;
}

FieldRenderer::Stats OffscreenRenderer::lastStats() const
{
    return d->renderer.lastStats();
}

QImage OffscreenRenderer::render(const FieldScene &scene, QSize size, qreal devicePixelRatio)
{
    const qreal dpr = devicePixelRatio > 0 ? devicePixelRatio : 1;
    return render(scene, fitSceneView(scene, QSizeF(size), dpr), dpr);
}

QImage OffscreenRenderer::render(const FieldScene &scene, const ViewTransform &view,
                                 qreal devicePixelRatio)
{
    if (!d->context || !view.isValid())
        return {};
    const qreal dpr = devicePixelRatio > 0 ? devicePixelRatio : 1;
    const int w = std::max(1, int(std::lround(view.viewport().width() * dpr)));
    const int h = std::max(1, int(std::lround(view.viewport().height() * dpr)));
    if (w > kMaxSize || h > kMaxSize) {
        d->error = QStringLiteral("%1x%2 pixels is larger than OSMesa can render").arg(w).arg(h);
        return {};
    }
    // Draw straight into the image the caller gets: no copy, no flip.
    if (d->image.size() != QSize(w, h) || !d->image.isDetached())
        d->image = QImage(w, h, kImageFormat);
    if (d->image.isNull()) {
        d->error = QStringLiteral("out of memory for a %1x%2 image").arg(w).arg(h);
        return {};
    }

    CurrentScope scope;
    if (!d->makeCurrent(d->image.bits(), w, h))
        return {};
    if (!d->renderer.isInitialized()) {
        const auto resolve = [](const char *name) { return OSMesaGetProcAddress(name); };
        if (!d->renderer.initialize(resolve, &d->error))
            return {};
        d->finish = reinterpret_cast<FinishFunction>(OSMesaGetProcAddress("glFinish"));
    }
    d->renderer.render(scene, view, dpr);
    d->finish(); // OSMesa copies the frame into the image here
    // While we hold the only reference, so that this does not copy pixels.
    d->image.setDevicePixelRatio(dpr);
    return d->image;
}

} // namespace sc
