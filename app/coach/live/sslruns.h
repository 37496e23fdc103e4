// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"

namespace sc::cli {

/// What `coach replay` and `coach live` do (replaycommand.cpp,
/// livecommand.cpp): coach-ssl installs them as the SslCommands
/// (sslcommands.h). @p self is the command's entry in the command table.
int runReplay(const Command &self, const QStringList &args, Io &io);
int runLive(const Command &self, const QStringList &args, Io &io);

} // namespace sc::cli
