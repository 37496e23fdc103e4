// SPDX-License-Identifier: GPL-3.0-or-later
// The Strategist: draw offensive plays on the 8x10 board.
#include "engine/version.h"
#include "ui/editor/live/livecontroller.h"
#include "ui/editor/shell/mainwindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QIcon>
#include <QTimer>

#include <cstdio>
#include <string_view>

namespace {

/// The command line the Strategist understands: the same for the
/// text-only answers (--help, --version) and for the GUI.
struct CommandLine
{
    QCommandLineParser parser;
    QCommandLineOption team{
        QStringLiteral("team"),
        QCoreApplication::translate("main", "Our colour in Live mode: blue (default) or yellow."),
        QStringLiteral("blue|yellow"), QStringLiteral("blue")};

    CommandLine()
    {
        parser.setApplicationDescription(
            QCoreApplication::translate("main", "Draw robot-soccer plays on a tactics board."));
        parser.addHelpOption();
        parser.addVersionOption();
        parser.addPositionalArgument(
            QStringLiteral("files"),
            QCoreApplication::translate("main",
                                        "Planbases, situations (*.situation.xml) and SSL logs "
                                        "(*.log, *.log.gz: Live mode) to open."),
            QStringLiteral("[file...]"));
        parser.addOption(team);
    }
};

void setIdentity()
{
    QCoreApplication::setApplicationName(QStringLiteral("strategist"));
    QCoreApplication::setOrganizationName(QStringLiteral("strategist-coach"));
    QCoreApplication::setApplicationVersion(sc::versionWithCommit());
}

/// Whether the command line asks only for text (help or version): those are
/// answered without a QApplication, which aborts where there is no display.
bool asksForTextOnly(int argc, char *argv[])
{
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg(argv[i]);
        if (arg == "--")
            return false;
        if (arg == "-h" || arg == "-?" || arg == "--help" || arg == "--help-all" || arg == "-v" ||
            arg == "--version")
            return true;
    }
    return false;
}

} // namespace

int main(int argc, char *argv[])
{
    if (asksForTextOnly(argc, argv)) {
        QCoreApplication app(argc, argv);
        setIdentity();
        CommandLine commandLine;
        commandLine.parser.process(app); // prints and exits
        return 0;
    }

    QApplication app(argc, argv);
    setIdentity();
    QApplication::setApplicationDisplayName(QStringLiteral("Strategist"));
    QApplication::setDesktopFileName(QStringLiteral("strategist"));
    // Installed with the .desktop file into the hicolor theme.
    QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("strategist")));

    CommandLine commandLine;
    commandLine.parser.process(app);
    const std::optional<sc::ssl::TeamColor> ours =
        sc::ssl::parseTeamColor(commandLine.parser.value(commandLine.team));
    if (!ours) {
        std::fputs("strategist: --team is blue or yellow\n", stderr);
        return 2;
    }

    sc::MainWindow window;
    window.liveController()->setTeam(*ours);
    window.show();
    const QStringList files = commandLine.parser.positionalArguments();
    // Once the window is up: first what a crash left behind, then the files asked for.
    QTimer::singleShot(0, &window, [&window, files] {
        window.offerRecovery();
        window.openFiles(files);
    });
    return app.exec();
}
