// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace sc::cli {

/// What `coach` and coach-render do once their application exists: the
/// overview, --help, --version, or the command the first argument names.
/// Returns the exit code.
///
/// Diagnostic: with SC_COACH_MAPS=FILE in the environment, the process
/// copies its /proc/self/maps into FILE when the command is done, so that a
/// test (tst_lean) can see which libraries a command really loaded.
int runCoach();

} // namespace sc::cli
