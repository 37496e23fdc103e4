// SPDX-License-Identifier: GPL-3.0-or-later
// coach: the Coach engine on the command line (contract §6).
#include "command.h"

#include "ui/render/guiapplication.h"

#include <QCoreApplication>

#include <cstdio>
#include <cstring>
#include <memory>

using namespace sc::cli;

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

/// `render`, and `map` with --output, draw text.
bool drawsText(int argc, char *argv[])
{
    if (argc < 2)
        return false;
    if (std::strcmp(argv[1], "render") == 0)
        return true;
    if (std::strcmp(argv[1], "map") != 0)
        return false;
    for (int i = 2; i < argc; ++i)
        if (std::strncmp(argv[i], "--output", 8) == 0 || std::strncmp(argv[i], "-output", 7) == 0)
            return true;
    return false;
}

} // namespace

int main(int argc, char *argv[])
{
    // Text needs a QGuiApplication: an offscreen one,
    // so that it runs with no display whatever DISPLAY and QT_QPA_PLATFORM say.
    std::unique_ptr<QCoreApplication> app;
    if (drawsText(argc, argv))
        app = sc::ensureGuiApplication(argc, argv);
    if (!app)
        app = std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("coach"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SC_VERSION));
    QTextStream out(stdout);
    QTextStream err(stderr);
    Io io{out, err};

    QStringList args = QCoreApplication::arguments().mid(1);
    if (args.isEmpty()) {
        printOverview(err);
        return UsageError;
    }
    const QString name = args.takeFirst();
    if (name == u"--help" || name == u"-h" || name == u"help") {
        printOverview(out);
        return Done;
    }
    if (name == u"--version") {
        out << "coach " << QCoreApplication::applicationVersion() << '\n';
        return Done;
    }
    for (const Command &c : commands()) {
        if (c.name == name) {
            const int code = c.run(args, io);
            out.flush();
            err.flush();
            return code;
        }
    }
    err << "coach: unknown command '" << name << "'\n\n";
    printOverview(err);
    return UsageError;
}
