// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/gl/fieldrenderer.h"
#include "ui/render/scene/fieldscene.h"
#include "ui/render/scene/viewtransform.h"

#include <QImage>
#include <QSize>
#include <QString>

#include <memory>

namespace sc {

/// Renders field scenes without any display: FieldRenderer on an OSMesa
/// (llvmpipe) OpenGL 3.3 core context drawing straight into a QImage.
/// Works with DISPLAY and QT_QPA_PLATFORM unset; text needs a
/// QGuiApplication (ensureGuiApplication() makes an offscreen one).
///
/// Keep one instance for many frames: the context, the compiled shaders,
/// the glyph atlas and the cached board live as long as it does.
class OffscreenRenderer
{
public:
    OffscreenRenderer();
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer &) = delete;
    OffscreenRenderer &operator=(const OffscreenRenderer &) = delete;

    /// False if no OSMesa GL 3.3 core context could be created; see errorString().
    bool isValid() const;
    QString errorString() const;

    /// The whole scene fitted into @p size logical pixels. The image has
    /// size x devicePixelRatio pixels and carries that ratio; it is opaque
    /// (Format_ARGB32_Premultiplied). A null image on failure.
    QImage render(const FieldScene &scene, QSize size, qreal devicePixelRatio = 1);
    /// The scene as @p view shows it (the canvas's zoom and pan).
    QImage render(const FieldScene &scene, const ViewTransform &view, qreal devicePixelRatio = 1);

    FieldRenderer::Stats lastStats() const;

private:
    class Private;
    std::unique_ptr<Private> d;
};

} // namespace sc
