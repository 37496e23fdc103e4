// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/coachmain.h"

#include "app/coach/command.h"

#include "engine/model/planbase.h"
#include "engine/selection/memory.h"
#include "engine/version.h"

#include <QCoreApplication>
#include <QFile>

namespace sc::cli {

namespace {

void printOverview(QTextStream &out)
{
    out << "Usage: coach COMMAND [ARGS...]\n\n"
           "The Coach of Strategist & Coach: find, assess, pick and learn robot-soccer plans.\n\n"
           "Commands:\n";
    for (const Command &c : commands())
        out << "  " << c.name.leftJustified(11) << c.summary << '\n';
    out << "\nRun 'coach COMMAND --help' for a command's arguments.\n"
           "Exit status: 0 done, 1 invalid input, 2 usage error.\n";
}

void printVersion(QTextStream &out)
{
    out << "coach " << versionString() << '\n'
        << "commit: " << gitCommit() << '\n'
        << "planbase format: " << Planbase::kFormat << '\n'
        << "memory format: " << CoachMemory::kFormat << '\n';
}

/// The SC_COACH_MAPS diagnostic (coachmain.h): on its way out, a copy of
/// the libraries and files the process has mapped.
struct MapsAtExit
{
    ~MapsAtExit()
    {
        const QString path = qEnvironmentVariable("SC_COACH_MAPS");
        if (path.isEmpty())
            return;
        QFile maps(QStringLiteral("/proc/self/maps"));
        QFile copy(path);
        if (maps.open(QIODevice::ReadOnly) && copy.open(QIODevice::WriteOnly | QIODevice::Truncate))
            copy.write(maps.readAll());
    }
};

int runCommand(QStringList args, Io &io)
{
    if (args.isEmpty()) {
        printOverview(io.err);
        return UsageError;
    }
    const QString name = args.takeFirst();
    if (name == u"--help" || name == u"-h" || name == u"help") {
        printOverview(io.out);
        return Done;
    }
    if (name == u"--version") {
        printVersion(io.out);
        return Done;
    }
    for (const Command &c : commands())
        if (c.name == name)
            return c.run(args, io);
    io.err << "coach: unknown command '" << name << "'\n\n";
    printOverview(io.err);
    return UsageError;
}

} // namespace

int runCoach()
{
    const MapsAtExit maps;
    QCoreApplication::setApplicationName(QStringLiteral("coach"));
    QCoreApplication::setApplicationVersion(versionString());
    QTextStream out(stdout);
    QTextStream err(stderr);
    Io io{out, err};
    const int code = runCommand(QCoreApplication::arguments().mid(1), io);
    out.flush();
    err.flush();
    return code;
}

} // namespace sc::cli
