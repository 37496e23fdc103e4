// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/scene/fieldscene.h"
#include "ui/render/scene/viewtransform.h"

#include <QString>

#include <functional>
#include <memory>

namespace sc {

/// The one renderer of the field: draws a FieldScene with OpenGL 3.3 core
/// into whatever framebuffer is bound when render() is called (OSMesa's,
/// a QOpenGLWidget's). Every GL entry point comes from one table loaded
/// through the context's getProcAddress; nothing here calls a linked GL
/// symbol.
///
/// Shapes are antialiased analytically in the shaders (no multisampling
/// needed), text comes from the bundled font through a glyph atlas. The
/// board under the scene (field markings, grid, region numbers) is built
/// once into an instance buffer of its own and kept until the field, the
/// toggles or the view change; a frame is two clears (slate, playing
/// surface) and about a dozen instanced draw calls, one per kind of shape
/// and layer.
class FieldRenderer
{
public:
    using ProcResolver = std::function<void (*(const char *))()>;

    struct Stats
    {
        int drawCalls = 0;
        int shapes = 0;
        int glyphs = 0;
        bool boardRebuilt = false; ///< the board's instances were built again this frame
    };

    FieldRenderer();
    ~FieldRenderer();
    FieldRenderer(const FieldRenderer &) = delete;
    FieldRenderer &operator=(const FieldRenderer &) = delete;

    /// Loads the GL functions and creates programs and buffers. The
    /// context must be current and offer OpenGL 3.3 core (or compatible).
    bool initialize(const ProcResolver &resolve, QString *error = nullptr);
    bool isInitialized() const;

    /// Draws one frame into the bound framebuffer, which must be
    /// view.viewport() x devicePixelRatio pixels large.
    void render(const FieldScene &scene, const ViewTransform &view, qreal devicePixelRatio);

    /// Frees the GL objects; the context must be current. The destructor
    /// does not touch GL: whoever owns the context calls this first.
    void releaseResources();

    Stats lastStats() const;

private:
    class Private;
    std::unique_ptr<Private> d;
};

} // namespace sc
