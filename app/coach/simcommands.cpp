// SPDX-License-Identifier: GPL-3.0-or-later
// `coach play` as the command table lists it; what it does is in coach-sim
// (app/coach/sim/playcommand.cpp).
#include "app/coach/simcommands.h"

#include "app/coach/commands.h"

namespace sc::cli {

namespace {

int hasNoPhysics(const Command &self, const QStringList &, Io &io)
{
    io.err << "coach " << self.name << ": this program has no physics; " << self.name << " runs in "
           << kSimProgram << '\n';
    return InvalidInput;
}

SimCommands &installed()
{
    static SimCommands c{hasNoPhysics, {}};
    return c;
}

} // namespace

const SimCommands &simCommands()
{
    return installed();
}

void installSimCommands(SimCommands commands)
{
    installed() = std::move(commands);
}

Command playCommand()
{
    Command c{QStringLiteral("play"),
              QStringLiteral(
                  "PLANBASE SITUATION [--opponent PROFILE] [--plan NAME] "
                  "[--policy coach|uniform] [--episodes N] [--seed S] [--memory M [--learn]] "
                  "[--record LOG] [--step-timeout S] [--success-factor F] [--failure-factor F] "
                  "[--selection proportional|thompson|greedy-mode] [--context] [--discount G] "
                  "[--detect-change] [--sharpen N] [--samples N] [--adaptive] [--json]"),
              QStringLiteral("Play plans in a physics simulation, judging and learning each "
                             "episode as in a game."),
              {},
              {}};
    c.run = [c](const QStringList &args, Io &io) { return installed().play(c, args, io); };
    c.program = [](const QStringList &) { return QString::fromLatin1(kSimProgram); };
    return c;
}

} // namespace sc::cli
