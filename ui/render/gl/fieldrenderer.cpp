// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/gl/fieldrenderer.h"

#include "ui/render/gl/glfunctions.h"
#include "ui/render/gl/glprogram.h"
#include "ui/render/gl/glyphatlas.h"
#include "ui/render/gl/shaders.h"
#include "ui/render/gl/shapebatch.h"
#include "ui/render/paint/boardpainter.h"
#include "ui/render/paint/scenepainter.h"
#include "ui/render/scene/renderstyle.h"
#include "ui/render/scene/scenelayout.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace sc {

namespace {

/// What the board's instances depend on; a change builds them again.
struct BoardKey
{
    Field field;
    bool showGrid = true;
    bool showRegionNumbers = true;
    ViewTransform view;
    double dpr = 1;
    Theme theme = Theme::Board;
    int atlasGeneration = 0; ///< the board's glyphs point into the atlas
    bool operator==(const BoardKey &) const = default;
};

/// Instance buffers of one batch on the GPU.
struct GpuBatch
{
    GLuint shapes = 0;
    GLuint glyphs = 0;
};

} // namespace

class FieldRenderer::Private
{
public:
    GlFunctions gl;
    bool initialized = false;
    GlProgram programs[ShapeBatch::kProgramCount]; ///< by ShapeBatch::Program
    GLuint shapeVao = 0, glyphVao = 0;
    GLuint atlasTexture = 0;
    GpuBatch underlayGpu, boardGpu, dynamicGpu;
    GlyphAtlas atlas;
    ShapeBatch board{&atlas, 1};
    std::optional<BoardKey> boardKey;
    Stats stats;

    bool createObjects(QString *error);
    void uploadAtlas();
    void upload(const ShapeBatch &batch, GpuBatch &gpu);
    void drawBackground(const FieldScene &scene, const ViewTransform &view, double dpr, int w,
                        int h);
    void draw(const ShapeBatch &batch, const GpuBatch &gpu, int w, int h);
    void pointAttributes(GLuint count, GLsizei stride, int first);
};

bool FieldRenderer::Private::createObjects(QString *error)
{
    using P = ShapeBatch::Program;
    const struct
    {
        P program;
        const char *vertex;
        const char *fragment;
        const char *defines = nullptr;
    } sources[] = {
        {P::Fills, shaders::kFillVertex, shaders::kFillFragment},
        {P::Rects, shaders::kRectVertex, shaders::kRectFragment},
        {P::Segments, shaders::kSegmentVertex, shaders::kSegmentFragment},
        {P::Waves, shaders::kSegmentVertex, shaders::kSegmentFragment, shaders::kWaveDefine},
        {P::Circles, shaders::kCircleVertex, shaders::kCircleFragment},
        {P::Triangles, shaders::kTriangleVertex, shaders::kTriangleFragment},
        {P::Glyphs, shaders::kGlyphVertex, shaders::kGlyphFragment},
    };
    for (const auto &s : sources)
        if (!programs[int(s.program)].build(gl, s.vertex, s.fragment, error, s.defines))
            return false;

    gl.GenVertexArrays(1, &shapeVao);
    gl.GenVertexArrays(1, &glyphVao);
    for (GpuBatch *b : {&underlayGpu, &boardGpu, &dynamicGpu}) {
        gl.GenBuffers(1, &b->shapes);
        gl.GenBuffers(1, &b->glyphs);
    }
    auto perInstance = [this](GLuint vao, GLuint count) {
        gl.BindVertexArray(vao);
        for (GLuint i = 0; i < count; ++i) {
            gl.EnableVertexAttribArray(i);
            gl.VertexAttribDivisor(i, 1);
        }
    };
    perInstance(shapeVao, 5);
    perInstance(glyphVao, 3);
    gl.BindVertexArray(0);

    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.GenTextures(1, &atlasTexture);
    gl.BindTexture(GL_TEXTURE_2D, atlasTexture);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.size(), atlas.size(), 0, GL_RED, GL_UNSIGNED_BYTE,
                  atlas.pixels());
    gl.BindTexture(GL_TEXTURE_2D, 0);
    atlas.markClean();
    if (const GLenum e = gl.GetError(); e != GL_NO_ERROR) {
        if (error)
            *error = QStringLiteral("OpenGL error 0x%1 while creating the renderer").arg(e, 0, 16);
        return false;
    }
    return true;
}

void FieldRenderer::Private::uploadAtlas()
{
    const QRect dirty = atlas.dirtyRect();
    if (dirty.isEmpty())
        return;
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.BindTexture(GL_TEXTURE_2D, atlasTexture);
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, dirty.y(), atlas.size(), dirty.height(), GL_RED,
                     GL_UNSIGNED_BYTE, atlas.pixels() + std::size_t(dirty.y()) * atlas.size());
    atlas.markClean();
}

void FieldRenderer::Private::upload(const ShapeBatch &batch, GpuBatch &gpu)
{
    gl.BindBuffer(GL_ARRAY_BUFFER, gpu.shapes);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(batch.shapes().size() * sizeof(ShapeBatch::Shape)),
                  batch.shapes().data(), GL_STREAM_DRAW);
    gl.BindBuffer(GL_ARRAY_BUFFER, gpu.glyphs);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(batch.glyphs().size() * sizeof(ShapeBatch::Glyph)),
                  batch.glyphs().data(), GL_STREAM_DRAW);
}

void FieldRenderer::Private::drawBackground(const FieldScene &scene, const ViewTransform &view,
                                            double dpr, int w, int h)
{
    // Slate, and the playing surface a shade lighter: two clears, which
    // llvmpipe fills at memset speed where a shader pass would cost more
    // than everything else of the frame together.
    const auto clear = [this, &scene](const QColor &original) {
        const QColor c = themed(scene.theme, original);
        gl.ClearColor(c.redF(), c.greenF(), c.blueF(), 1.0f);
        gl.Clear(GL_COLOR_BUFFER_BIT);
    };
    clear(style::kSlate);
    const Field &f = scene.field;
    const QPointF a = view.fieldToView(Vec2(-f.length / 2, f.width / 2)) * dpr;
    const QPointF b = view.fieldToView(Vec2(f.length / 2, -f.width / 2)) * dpr;
    // Scissor boxes count from the bottom row; ours from the top.
    const int x0 = std::clamp(int(std::lround(a.x())), 0, w);
    const int x1 = std::clamp(int(std::lround(b.x())), 0, w);
    const int y0 = std::clamp(int(std::lround(a.y())), 0, h);
    const int y1 = std::clamp(int(std::lround(b.y())), 0, h);
    if (x1 > x0 && y1 > y0) {
        gl.Enable(GL_SCISSOR_TEST);
        gl.Scissor(x0, h - y1, x1 - x0, y1 - y0);
        clear(style::kSlateField);
        gl.Disable(GL_SCISSOR_TEST);
    }
}

void FieldRenderer::Private::pointAttributes(GLuint count, GLsizei stride, int first)
{
    // GL 3.3 has no base instance: each run points the attributes at its
    // first instance instead.
    const auto base = std::uintptr_t(first) * std::uintptr_t(stride);
    for (GLuint i = 0; i < count; ++i) {
        const std::uintptr_t offset = base + std::uintptr_t(i) * 4 * sizeof(float);
        // GL takes a buffer offset as a pointer.
        const auto *pointer =
            reinterpret_cast<const void *>(offset); // NOLINT(performance-no-int-to-ptr)
        gl.VertexAttribPointer(i, 4, GL_FLOAT, GL_FALSE, stride, pointer);
    }
}

void FieldRenderer::Private::draw(const ShapeBatch &batch, const GpuBatch &gpu, int w, int h)
{
    for (GlProgram &p : programs) {
        gl.UseProgram(p.id());
        gl.Uniform2f(p.uniform("uViewport"), float(w), float(h));
    }
    GlProgram &glyphs = programs[int(ShapeBatch::Program::Glyphs)];
    gl.UseProgram(glyphs.id());
    gl.Uniform1i(glyphs.uniform("uAtlas"), 0);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, atlasTexture);

    for (const ShapeBatch::Run &run : batch.runs()) {
        gl.UseProgram(programs[int(run.program)].id());
        if (run.program == ShapeBatch::Program::Glyphs) {
            gl.BindVertexArray(glyphVao);
            gl.BindBuffer(GL_ARRAY_BUFFER, gpu.glyphs);
            pointAttributes(3, sizeof(ShapeBatch::Glyph), run.first);
        } else {
            gl.BindVertexArray(shapeVao);
            gl.BindBuffer(GL_ARRAY_BUFFER, gpu.shapes);
            pointAttributes(5, sizeof(ShapeBatch::Shape), run.first);
        }
        gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, run.count);
        ++stats.drawCalls;
    }
    stats.shapes += int(batch.shapes().size());
    stats.glyphs += int(batch.glyphs().size());
}

FieldRenderer::FieldRenderer() : d(std::make_unique<Private>()) {}

FieldRenderer::~FieldRenderer() = default;

bool FieldRenderer::initialize(const ProcResolver &resolve, QString *error)
{
    if (d->initialized)
        return true;
    const char *missing = nullptr;
    if (!d->gl.load([&resolve](const char *name) { return GlProc(resolve(name)); }, &missing)) {
        if (error)
            *error = QStringLiteral("OpenGL function %1 is not available")
                         .arg(QString::fromLatin1(missing));
        return false;
    }
    d->initialized = d->createObjects(error);
    return d->initialized;
}

bool FieldRenderer::isInitialized() const
{
    return d->initialized;
}

FieldRenderer::Stats FieldRenderer::lastStats() const
{
    return d->stats;
}

void FieldRenderer::render(const FieldScene &scene, const ViewTransform &view,
                           qreal devicePixelRatio)
{
    if (!d->initialized || !view.isValid())
        return;
    GlFunctions &gl = d->gl;
    const double dpr = devicePixelRatio > 0 ? devicePixelRatio : 1;
    const int w = std::max(1, int(std::lround(view.viewport().width() * dpr)));
    const int h = std::max(1, int(std::lround(view.viewport().height() * dpr)));
    d->stats = {};

    const SceneLayout layout = SceneLayout::compute(scene, view.viewport(), dpr);
    BoardKey key{scene.field, scene.showGrid, scene.showRegionNumbers, view,
                 dpr,         scene.theme,    d->atlas.generation()};
    bool boardChanged = false;
    ShapeBatch underlay(&d->atlas, dpr);
    ShapeBatch dynamic(&d->atlas, dpr);
    underlay.setTheme(scene.theme);
    dynamic.setTheme(scene.theme);
    for (int attempt = 0; attempt < 2; ++attempt) {
        if (!d->boardKey || *d->boardKey != key) {
            d->board = ShapeBatch(&d->atlas, dpr);
            d->board.setTheme(scene.theme);
            boardpainter::paintBoard(d->board, scene, view);
            boardChanged = true;
        }
        underlay.clear();
        dynamic.clear();
        scenepainter::paintUnderlay(underlay, scene, view);
        scenepainter::paintScene(dynamic, scene, view, layout);
        if (!d->board.atlasOverflowed() && !dynamic.atlasOverflowed())
            break;
        // The atlas is full of glyphs of earlier frames: start it afresh
        // and lay the frame out again.
        d->atlas.clear();
        key.atlasGeneration = d->atlas.generation();
        d->boardKey.reset();
    }
    d->boardKey = key;

    d->uploadAtlas();
    if (boardChanged)
        d->upload(d->board, d->boardGpu);
    d->upload(underlay, d->underlayGpu);
    d->upload(dynamic, d->dynamicGpu);

    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA); // premultiplied colours
    gl.Viewport(0, 0, w, h);
    d->drawBackground(scene, view, dpr, w, h);
    gl.Enable(GL_BLEND);
    d->draw(underlay, d->underlayGpu, w, h);
    d->draw(d->board, d->boardGpu, w, h);
    d->draw(dynamic, d->dynamicGpu, w, h);
    d->stats.boardRebuilt = boardChanged;

    gl.BindVertexArray(0);
    gl.UseProgram(0);
    gl.BindTexture(GL_TEXTURE_2D, 0);
}

void FieldRenderer::releaseResources()
{
    if (!d->initialized)
        return;
    GlFunctions &gl = d->gl;
    for (GLuint *vao : {&d->shapeVao, &d->glyphVao})
        gl.DeleteVertexArrays(1, vao);
    for (GpuBatch *b : {&d->underlayGpu, &d->boardGpu, &d->dynamicGpu}) {
        gl.DeleteBuffers(1, &b->shapes);
        gl.DeleteBuffers(1, &b->glyphs);
    }
    gl.DeleteTextures(1, &d->atlasTexture);
    for (GlProgram &p : d->programs)
        p.release(gl);
    d->boardKey.reset();
    d->atlas.clear();
    d->initialized = false;
}

} // namespace sc
