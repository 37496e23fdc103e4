// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/plan/thumbnailrenderer.h"

#include "ui/render/gl/offscreenrenderer.h"
#include "ui/render/scene/planscene.h"

#include <QGuiApplication>

namespace sc {

ThumbnailRenderer::ThumbnailRenderer() = default;

ThumbnailRenderer::~ThumbnailRenderer() = default;

QImage ThumbnailRenderer::render(const Planbase &planbase, int plan, int variant, int step,
                                 QSize size)
{
    // Made on first use: a window that never shows a step never pays for a context.
    if (!mRenderer)
        mRenderer = std::make_unique<OffscreenRenderer>();
    if (!mRenderer->isValid())
        return {};
    FieldScene scene = buildPlanScene(planbase, plan, step + 1, nullptr, nullptr, variant);
    scene.showRegionNumbers = false;
    scene.title.clear();
    scene.subtitle.clear();
    scene.legend.clear();
    scene.note.clear(); // a note box would cover a thumbnail; the board shows it
    const qreal ratio = qGuiApp ? qGuiApp->devicePixelRatio() : 1;
    return mRenderer->render(scene, size, ratio);
}

} // namespace sc
