// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace sc::cli {

/// Replaces this process with @p program, a helper program of `coach`
/// that links what `coach` leaves out (kRenderProgram, kSslProgram; see
/// Command::program), with the same command line and environment: its
/// output, errors and exit code are `coach`'s. Looks for it in the
/// environment variable named after it (SC_COACH_RENDER, SC_COACH_SSL),
/// next to this program, then in the installed libexec directory. Returns
/// only when it cannot be run, with the reason on stderr and InvalidInput.
int execHelper(const QString &program, char *argv[]);

} // namespace sc::cli
