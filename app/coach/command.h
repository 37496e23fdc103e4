// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QCommandLineParser>
#include <QStringList>
#include <QTextStream>

#include <functional>
#include <vector>

namespace sc::cli {

/// Exit statuses of every `coach` command (docs/cli.md, "Exit status").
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
    /// The helper program that runs the command line @p args (after the
    /// command name) in place of `coach`, because it links what `coach`
    /// leaves out: kRenderProgram for drawing (drawing.h), kSslProgram for
    /// SSL (sslcommands.h). Empty, or no function: `coach` runs it itself.
    std::function<QString(const QStringList &args)> program;
};

/// What runs a command: given the command itself (its name and synopsis
/// for messages), its arguments after the command name, and where to write.
using RunCommand = int (*)(const Command &self, const QStringList &args, Io &io);

/// The command @p run runs.
Command makeCommand(QString name, QString synopsis, QString summary, RunCommand run);

/// Every command, in the order `coach --help` lists them.
const std::vector<Command> &commands();

/// The helper program of the command line @p args (without the program
/// name: the command, then its arguments), or empty when `coach` runs it
/// itself or knows no such command.
QString helperProgram(const QStringList &args);

/// Parses @p args (without the program and command names) with the
/// options the command set up. Handles --help. Returns -1 to go on, or
/// the exit code to return right away.
int parseArguments(QCommandLineParser &parser, const Command &command, const QStringList &args,
                   Io &io, int minPositional, int maxPositional);

/// The --json option every command that prints results has; @p help is
/// the command's own --help text for it.
QCommandLineOption jsonOption(const QString &help = QStringLiteral("Print the result as JSON."));

/// Reports a usage error for @p command and returns UsageError.
int usageError(const Command &command, const QString &message, Io &io);

} // namespace sc::cli
