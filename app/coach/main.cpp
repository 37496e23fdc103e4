// SPDX-License-Identifier: GPL-3.0-or-later
// coach: the Coach engine on the command line (docs/cli.md), with Qt Core
// and the engine only. Command lines that draw run in coach-render, the
// SSL ones (replay, live) in coach-ssl: Command::program says which.
#include "app/coach/coachmain.h"
#include "app/coach/command.h"
#include "app/coach/helperprogram.h"

#include <QCoreApplication>

int main(int argc, char *argv[])
{
    const QCoreApplication app(argc, argv);
    const QString helper = sc::cli::helperProgram(QCoreApplication::arguments().mid(1));
    if (!helper.isEmpty())
        return sc::cli::execHelper(helper, argv);
    return sc::cli::runCoach();
}
