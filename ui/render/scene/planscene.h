// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/binding.h"
#include "engine/model/planbase.h"
#include "engine/model/situation.h"
#include "ui/render/scene/fieldscene.h"

#include <QColor>

#include <optional>

namespace sc {

/// The scene of a plan, for the editor, `coach render` and the playbook.
///
/// Without @p step: the condition regions of variant @p variantIndex, every
/// role at the centre of its regions' bounding cell (or on its bound robot),
/// every action as an arrow labelled with its step number, and faint marks
/// where dribbles and moves will take the roles.
///
/// With @p step k (1-based): the board at step k, every role where the
/// steps before k left it, step k's actions highlighted and the others
/// dimmed, step k's condition regions shaded (the variant's for step 1).
///
/// With a @p situation: its robots (own and opponent) and ball; with a
/// @p binding as well, role letters on the bound robots. An invalid plan
/// index or a step out of range gives the plain field with the plan's
/// (or the planbase's) name as title.
///
/// With a playback @p time (see PlanTimeline::at): the roles and the ball
/// where they are at that moment, for animation; @p step says which
/// step's actions are highlighted.
FieldScene buildPlanScene(const Planbase &planbase, int planIndex,
                          std::optional<int> step = std::nullopt,
                          const Situation *situation = nullptr, const Binding *binding = nullptr,
                          int variantIndex = 0, std::optional<double> time = std::nullopt);

/// The colour of @p role in @p plan: the fixed palette by the order in
/// which roles first appear (invalid if the plan has no such role).
QColor planRoleColor(const Plan &plan, const QString &role);

} // namespace sc
