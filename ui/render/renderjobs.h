// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/binding.h"
#include "engine/coachmap.h"
#include "engine/planbase.h"
#include "engine/situation.h"

#include <QImage>
#include <QSize>
#include <QString>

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
                       OffscreenRenderer *renderer = nullptr);

/// The Coach map (buildCoachMapScene()) as an image, through OSMesa; a null
/// image on failure, with the reason in @p error.
QImage renderCoachMapImage(const Planbase &planbase, const CoachMap &map, QSize size,
                           QString *error = nullptr);

/// A printable playbook of the whole planbase (A4 landscape): one page per
/// plan with the whole plan and each of its steps as panels drawn by the
/// same renderer, its variants' conditions and its steps listed in words.
/// Written atomically; on failure returns false and says why in @p error.
bool writePlaybookPdf(const Planbase &planbase, const QString &path, QString *error = nullptr);

} // namespace sc
