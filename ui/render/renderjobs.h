// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/binding.h"
#include "engine/model/planbase.h"
#include "engine/model/situation.h"
#include "engine/selection/coachmap.h"
#include "ui/render/scene/theme.h"

#include <QImage>
#include <QSize>
#include <QString>

#include <functional>
#include <optional>

namespace sc {

class OffscreenRenderer;

/// One plan (or the board at one of its steps) as an image, through OSMesa:
/// buildPlanScene() drawn by the one renderer. @p binding and
/// @p variantIndex say which robots play which role (the first consistent
/// variant's binding, as `coach render` passes it). A null image on
/// failure, with the reason in @p error. Makes an OSMesa context for the
/// call; pass a @p renderer to reuse one.
QImage renderPlanImage(const Planbase &planbase, int plan, std::optional<int> step,
                       const Situation *situation, QSize size, const Binding *binding = nullptr,
                       int variantIndex = 0, QString *error = nullptr,
                       OffscreenRenderer *renderer = nullptr, Theme theme = Theme::Board);

/// The plan played on the board (PlanTimeline::at: one second a step,
/// roles and ball moving along the actions), frame by frame at @p fps:
/// @p onFrame gets each frame and its number (0-based) and returns false
/// to stop. Returns the number of frames drawn, or -1 with @p error set.
int renderPlanAnimation(const Planbase &planbase, int plan, const Situation *situation,
                        const Binding *binding, int variantIndex, QSize size, Theme theme, int fps,
                        const std::function<bool(const QImage &, int)> &onFrame,
                        QString *error = nullptr);

/// The Coach map (buildCoachMapScene()) as an image, through OSMesa; a null
/// image on failure, with the reason in @p error.
QImage renderCoachMapImage(const Planbase &planbase, const CoachMap &map, QSize size,
                           QString *error = nullptr);

/// A printable playbook of the whole planbase (A4 landscape): a title page
/// with the index of the plans and their pages, then one page per plan with
/// its boards (each variant's whole plan, each step of a plan of more than
/// one) as vector drawing of the same scenes the renderer draws, its
/// variants' conditions and its steps listed in words. In the print theme
/// unless told otherwise. Written atomically; on failure returns false and
/// says why in @p error. @p pages receives the number of pages written.
/// @p progress, when set, hears of each page once it is drawn (1-based,
/// and the page count) and returns false to stop: then nothing is written
/// and the error says the playbook was cancelled.
using PlaybookProgress = std::function<bool(int page, int pages)>;
bool writePlaybookPdf(const Planbase &planbase, const QString &path, QString *error = nullptr,
                      Theme theme = Theme::Print, int *pages = nullptr,
                      const PlaybookProgress &progress = {});

} // namespace sc
