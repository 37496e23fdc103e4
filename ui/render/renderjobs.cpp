// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/renderjobs.h"

#include "ui/render/gl/offscreenrenderer.h"
#include "ui/render/scene/coachmapscene.h"
#include "ui/render/scene/planscene.h"

#include <memory>

namespace sc {

namespace {

/// Why a plan's picture cannot be drawn, or empty when it can.
QString pictureProblem(const Planbase &planbase, int plan, std::optional<int> step, QSize size)
{
    if (plan < 0 || plan >= int(planbase.plans.size()))
        return QStringLiteral("no plan number %1 in the planbase").arg(plan + 1);
    const int steps = int(planbase.plans[std::size_t(plan)].steps.size());
    if (step && (*step < 1 || *step > steps))
        return QStringLiteral("step %1 is out of range: plan \"%2\" has %3 step(s)")
            .arg(*step)
            .arg(planbase.plans[std::size_t(plan)].name)
            .arg(steps);
    if (size.width() < 16 || size.height() < 16)
        return QStringLiteral("image size %1x%2 is too small").arg(size.width()).arg(size.height());
    return {};
}

} // namespace

QImage renderPlanImage(const Planbase &planbase, int plan, std::optional<int> step,
                       const Situation *situation, QSize size, const Binding *binding,
                       int variantIndex, QString *error, OffscreenRenderer *renderer, Theme theme)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return QImage();
    };
    if (const QString why = pictureProblem(planbase, plan, step, size); !why.isEmpty())
        return fail(why);

    std::unique_ptr<OffscreenRenderer> own;
    if (!renderer) {
        own = std::make_unique<OffscreenRenderer>();
        renderer = own.get();
    }
    if (!renderer->isValid())
        return fail(renderer->errorString());
    FieldScene scene = buildPlanScene(planbase, plan, step, situation, binding, variantIndex);
    scene.theme = theme;
    QImage image = renderer->render(scene, size);
    if (image.isNull())
        return fail(renderer->errorString());
    return image;
}

int renderPlanAnimation(const Planbase &planbase, int plan, const Situation *situation,
                        const Binding *binding, int variantIndex, QSize size, Theme theme, int fps,
                        const std::function<bool(const QImage &, int)> &onFrame, QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return -1;
    };
    if (const QString why = pictureProblem(planbase, plan, std::nullopt, size); !why.isEmpty())
        return fail(why);
    OffscreenRenderer renderer;
    if (!renderer.isValid())
        return fail(renderer.errorString());
    const int steps = int(planbase.plans[std::size_t(plan)].steps.size());
    const int frames = steps * fps + 1;
    for (int i = 0; i < frames; ++i) {
        const double t = double(i) / fps;
        // Step k plays during [k-1, k]; the last frame shows the last step done.
        const int step = std::min(steps, int(t) + 1);
        FieldScene scene =
            buildPlanScene(planbase, plan, step, situation, binding, variantIndex, t);
        scene.theme = theme;
        const QImage image = renderer.render(scene, size);
        if (image.isNull())
            return fail(renderer.errorString());
        if (!onFrame(image, i))
            return i + 1;
    }
    return frames;
}

QImage renderCoachMapImage(const Planbase &planbase, const CoachMap &map, QSize size,
                           QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return QImage();
    };
    if (size.width() < 16 || size.height() < 16)
        return fail(
            QStringLiteral("image size %1x%2 is too small").arg(size.width()).arg(size.height()));
    OffscreenRenderer renderer;
    if (!renderer.isValid())
        return fail(renderer.errorString());
    QImage image = renderer.render(buildCoachMapScene(planbase, map), size);
    if (image.isNull())
        return fail(renderer.errorString());
    return image;
}

} // namespace sc
