// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QCommandLineParser>
#include <QStringList>
#include <QTextStream>

#include <functional>
#include <vector>

namespace sc::cli {

/// Exit statuses of every `coach` command (contract §6).
enum ExitCode
{
    Done = 0,
    InvalidInput = 1,
    UsageError = 2
};

/// Where a command writes: stdout for results, stderr for diagnostics.
struct Io
{
    QTextStream &out;
    QTextStream &err;
};

/// One `coach` subcommand.
struct Command
{
    QString name;
    QString synopsis; ///< e.g. "PLANBASE SITUATION [--json]"
    QString summary;
    std::function<int(const QStringList &args, Io &io)> run;
};

/// Every command, in the order `coach --help` lists them.
const std::vector<Command> &commands();

/// Parses @p args (without the program and command names) with the
/// options the command set up. Handles --help. Returns -1 to go on, or
/// the exit code to return right away.
int parseArguments(QCommandLineParser &parser, const Command &command, const QStringList &args,
                   Io &io, int minPositional, int maxPositional);

/// Reports a usage error for @p command and returns UsageError.
int usageError(const Command &command, const QString &message, Io &io);

} // namespace sc::cli
