// SPDX-License-Identifier: GPL-3.0-or-later
// coach: the Coach engine on the command line (contract §6), with Qt Core
// and the engine only. Command lines that draw run in coach-render.
#include "coachmain.h"
#include "drawing.h"
#include "renderprocess.h"

#include <QCoreApplication>

int main(int argc, char *argv[])
{
    const QCoreApplication app(argc, argv);
    if (sc::cli::drawsPicture(QCoreApplication::arguments().mid(1)))
        return sc::cli::execCoachRender(argv);
    return sc::cli::runCoach();
}
