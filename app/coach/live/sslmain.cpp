// SPDX-License-Identifier: GPL-3.0-or-later
// coach-ssl: `coach` with the SSL connection (protobuf, zlib, Qt Network),
// which `coach` runs for `coach replay` and `coach live`.
#include "app/coach/coachmain.h"
#include "app/coach/live/sslcommands.h"
#include "app/coach/live/sslruns.h"

#include <QCoreApplication>

int main(int argc, char *argv[])
{
    const QCoreApplication app(argc, argv);
    sc::cli::installSslCommands({sc::cli::runReplay, sc::cli::runLive});
    return sc::cli::runCoach();
}
