// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace sc::cli {

/// Replaces this process with coach-render, the same command line and
/// environment: its output, errors and exit code are `coach`'s. Looks
/// for it in $SC_COACH_RENDER, next to this program, then in the
/// installed libexec directory. Returns only when it cannot be run, with
/// the reason on stderr and InvalidInput.
int execCoachRender(char *argv[]);

} // namespace sc::cli
