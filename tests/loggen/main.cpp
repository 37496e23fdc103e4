// SPDX-License-Identifier: GPL-3.0-or-later
// sc-loggen: writes a synthetic SSL log file (a scripted game) for tests
// and benchmarks of `coach replay`.
#include "syntheticgame.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTextStream>

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Writes a scripted SSL game as an SSL_LOG_FILE (gzip when OUT ends in gz)."));
    parser.addHelpOption();
    const QCommandLineOption seconds(QStringLiteral("seconds"),
                                     QStringLiteral("Length of the game (default 13)."),
                                     QStringLiteral("S"), QStringLiteral("13"));
    const QCommandLineOption cameras(QStringLiteral("cameras"),
                                     QStringLiteral("Cameras, 1 to 8 (default 2)."),
                                     QStringLiteral("N"), QStringLiteral("2"));
    const QCommandLineOption index(QStringLiteral("index"),
                                   QStringLiteral("Append an index (uncompressed files)."));
    parser.addOptions({seconds, cameras, index});
    parser.addPositionalArgument(QStringLiteral("OUT"), QStringLiteral("The log file to write."));
    parser.process(app);
    QTextStream err(stderr);
    bool okSeconds = false;
    bool okCameras = false;
    sc::loggen::GameOptions o;
    o.seconds = parser.value(seconds).toDouble(&okSeconds);
    o.cameras = parser.value(cameras).toInt(&okCameras);
    o.index = parser.isSet(index);
    if (parser.positionalArguments().size() != 1 || !okSeconds || o.seconds <= 0 ||
        o.seconds > 36000 || !okCameras || o.cameras < 1 || o.cameras > 8) {
        err << "usage: sc-loggen OUT [--seconds S] [--cameras N] [--index]\n";
        return 2;
    }
    QString error;
    if (!sc::loggen::writeSyntheticGame(parser.positionalArguments().at(0), o, &error)) {
        err << "sc-loggen: " << error << '\n';
        return 1;
    }
    return 0;
}
