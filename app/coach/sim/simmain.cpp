// SPDX-License-Identifier: GPL-3.0-or-later
// coach-sim: `coach` with the physics simulator (ODE) and the SSL log
// writer, which `coach` runs for `coach play` and `coach simulate --physics`.
#include "app/coach/coachmain.h"
#include "app/coach/sim/playcommand.h"
#include "app/coach/simcommands.h"

#include <QCoreApplication>

int main(int argc, char *argv[])
{
    const QCoreApplication app(argc, argv);
    sc::cli::installSimCommands({sc::cli::runPlay, sc::cli::physicsSource});
    return sc::cli::runCoach();
}
