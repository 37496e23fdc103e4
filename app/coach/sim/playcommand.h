// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"

#include "engine/execution/simulator.h"

namespace sc::cli {

/// `coach play` (SimCommands::play).
int runPlay(const Command &self, const QStringList &args, Io &io);
/// `coach simulate --physics` (SimCommands::physics): each episode played
/// as `coach play` plays it, with @p opponent's defence.
OutcomeSource physicsSource(Coach &coach, const Situation &situation,
                            const OpponentProfile &opponent, const Simulator &simulator);

} // namespace sc::cli
