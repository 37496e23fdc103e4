// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"

#include "engine/execution/simulator.h"

#include <functional>

namespace sc::cli {

/// The helper program that plays plans in physics: `coach` with `play` and
/// `simulate --physics`.
inline constexpr char kSimProgram[] = "coach-sim";

/// What runs in coach-sim. The physics (ODE) and the SSL log writer of
/// `--record` are linked by coach-sim alone (app/coach/sim/simmain.cpp);
/// `coach` hands these command lines to it (Command::program) and keeps
/// only their entries in the command table.
struct SimCommands
{
    using Run = std::function<int(const Command &self, const QStringList &args, Io &io)>;
    /// `coach play`.
    Run play;
    /// `coach simulate --physics`: the outcome source that plays the
    /// episodes of @p simulator in physics against @p opponent's defence,
    /// from @p situation. Empty: this program has no physics.
    std::function<OutcomeSource(Coach &coach, const Situation &situation,
                                const OpponentProfile &opponent, const Simulator &simulator)>
        physics;
};

/// The installed commands; without them, each says it runs in coach-sim.
const SimCommands &simCommands();
void installSimCommands(SimCommands commands);

} // namespace sc::cli
