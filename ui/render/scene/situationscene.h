// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "engine/model/situation.h"
#include "ui/render/scene/fieldscene.h"

#include <QString>

namespace sc {

/// The scene of a situation on its own: every own robot and opponent with
/// its id, the ball, and the ball carrier marked, on @p field. The title is
/// @p title; the subtitle says who holds the ball and why (ballCarrierText())
/// and, in a set piece, the game state.
FieldScene buildSituationScene(const Situation &situation, const Field &field,
                               const QString &title = {});

/// Who holds the ball and by which rule, in words: "ball carrier: robot 3
/// (set explicitly)", "ball carrier: robot 3 (automatic: nearest the ball,
/// within 200 mm)", or why there is none.
QString ballCarrierText(const Situation &situation);

} // namespace sc
