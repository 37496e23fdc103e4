// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"

#include <functional>

namespace sc::cli {

/// The helper program that speaks SSL: `coach` with `replay` and `live`.
inline constexpr char kSslProgram[] = "coach-ssl";

/// What `coach replay` and `coach live` run. They read SSL logs and
/// packets, which brings protobuf, zlib and Qt Network with it, so only
/// coach-ssl links them and installs these (sslmain.cpp); `coach` hands
/// their command lines to coach-ssl (Command::program) and keeps only their
/// entries in the command table, for `coach --help`. Each gets its Command
/// (for its name and usage) and the arguments after the command name, and
/// returns the exit code.
struct SslCommands
{
    using Run = std::function<int(const Command &self, const QStringList &args, Io &io)>;
    Run replay;
    Run live;
};

/// The installed SSL commands; without them (a `coach` run straight into
/// `replay` or `live`, which main() never does), each says so and fails.
const SslCommands &sslCommands();
void installSslCommands(SslCommands commands);

} // namespace sc::cli
