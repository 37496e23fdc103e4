// SPDX-License-Identifier: GPL-3.0-or-later
// `coach replay` and `coach live` as the command table lists them; what
// they do is in coach-ssl (replaycommand.cpp, livecommand.cpp).
#include "app/coach/live/sslcommands.h"

#include "app/coach/commands.h"

namespace sc::cli {

namespace {

int speaksNoSsl(const Command &self, const QStringList &, Io &io)
{
    io.err << "coach " << self.name << ": this program does not speak SSL; " << self.name
           << " runs in " << kSslProgram << '\n';
    return InvalidInput;
}

SslCommands &installed()
{
    static SslCommands c{speaksNoSsl, speaksNoSsl};
    return c;
}

/// A command that runs in coach-ssl, as @p run (of the installed ones) does.
Command sslCommand(QString name, QString synopsis, QString summary,
                   SslCommands::Run SslCommands::*run)
{
    Command c{std::move(name), std::move(synopsis), std::move(summary), {}, {}};
    c.run = [c, run](const QStringList &args, Io &io) { return (installed().*run)(c, args, io); };
    c.program = [](const QStringList &) { return QString::fromLatin1(kSslProgram); };
    return c;
}

/// The options every command that runs the Coach takes (SessionOptions).
QString coachingSynopsis()
{
    return QStringLiteral(
        "[--success-factor F] [--failure-factor F] [--selection proportional|thompson|greedy-mode] "
        "[--context] [--discount G] [--detect-change] [--sharpen N] [--samples N] [--adaptive]");
}

} // namespace

const SslCommands &sslCommands()
{
    return installed();
}

void installSslCommands(SslCommands commands)
{
    installed() = std::move(commands);
}

Command replayCommand()
{
    return sslCommand(
        QStringLiteral("replay"),
        QStringLiteral("LOG --team blue|yellow --planbase P [--memory M] [--from S] [--to S] "
                       "[--json] [--seed N] [--step-timeout S] [--violation-timeout S] "
                       "[--every-frame] [--play-on-after-free-kick] [--tracker] [--planbase-field] "
                       "[--situation-at T [--output FILE]] ") +
            coachingSynopsis() +
            QStringLiteral("\n       coach replay LOG --send VISION_ADDR:PORT,REFEREE_ADDR:PORT "
                           "[--speed F] [--from S] [--to S]"),
        QStringLiteral("Run the Coach over a recorded SSL game and write its timeline, or send "
                       "the game as UDP datagrams."),
        &SslCommands::replay);
}

Command liveCommand()
{
    return sslCommand(
        QStringLiteral("live"),
        QStringLiteral("--team blue|yellow --planbase P [--vision ADDR:PORT] "
                       "[--referee ADDR:PORT] [--tracker ADDR:PORT] [--filter] "
                       "[--memory M | --memory-dir DIR] [--decisions -|[udp:|tcp:]ADDR:PORT] "
                       "[--max-clients N] [--every-frame] [--duration S] [--seed N] "
                       "[--step-timeout S] [--violation-timeout S] "
                       "[--play-on-after-free-kick] [--planbase-field] ") +
            coachingSynopsis(),
        QStringLiteral("Run the Coach on a game's vision and referee packets."),
        &SslCommands::live);
}

} // namespace sc::cli
