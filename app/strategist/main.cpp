// SPDX-License-Identifier: GPL-3.0-or-later
// The Strategist: draw offensive plays on the 8x10 board.
#include "engine/version.h"
#include "ui/editor/livecontroller.h"
#include "ui/editor/mainwindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTimer>

#include <cstdio>

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("strategist"));
    QApplication::setApplicationDisplayName(QStringLiteral("Strategist"));
    QApplication::setOrganizationName(QStringLiteral("strategist-coach"));
    QApplication::setApplicationVersion(sc::versionWithCommit());
    QApplication::setDesktopFileName(QStringLiteral("strategist"));
    // Installed with the .desktop file into the hicolor theme.
    QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("strategist")));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QApplication::translate("main", "Draw robot-soccer plays on a tactics board."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        QStringLiteral("files"),
        QApplication::translate("main", "Planbases, situations (*.situation.xml) and SSL logs "
                                        "(*.log, *.log.gz: Live mode) to open."),
        QStringLiteral("[file...]"));
    const QCommandLineOption team(
        QStringLiteral("team"),
        QApplication::translate("main", "Our colour in Live mode: blue (default) or yellow."),
        QStringLiteral("blue|yellow"), QStringLiteral("blue"));
    parser.addOption(team);
    parser.process(app);
    const std::optional<sc::ssl::TeamColor> ours = sc::ssl::parseTeamColor(parser.value(team));
    if (!ours) {
        std::fputs("strategist: --team is blue or yellow\n", stderr);
        return 2;
    }

    sc::MainWindow window;
    window.liveController()->setTeam(*ours);
    window.show();
    const QStringList files = parser.positionalArguments();
    // Once the window is up: first what a crash left behind, then the files asked for.
    QTimer::singleShot(0, &window, [&window, files] {
        window.offerRecovery();
        window.openFiles(files);
    });
    return app.exec();
}
