// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"
#include "inputs.h"
#include "replaytimeline.h"

#include "engine/memoryio.h"
#include "engine/savefile.h"
#include "ssl/livesession.h"

#include <QCoreApplication>
#include <QTimer>

#include <cmath>

namespace sc::cli {

namespace {

struct LiveOptions
{
    QCommandLineOption team{QStringLiteral("team"), QStringLiteral("Our colour: blue or yellow."),
                            QStringLiteral("COLOR")};
    QCommandLineOption planbase{QStringLiteral("planbase"), QStringLiteral("The planbase."),
                                QStringLiteral("P")};
    QCommandLineOption vision{QStringLiteral("vision"),
                              QStringLiteral("Vision address (default 224.5.23.2:10006)."),
                              QStringLiteral("ADDR:PORT"), QStringLiteral("224.5.23.2:10006")};
    QCommandLineOption referee{QStringLiteral("referee"),
                               QStringLiteral("Referee address (default 224.5.23.1:10003)."),
                               QStringLiteral("ADDR:PORT"), QStringLiteral("224.5.23.1:10003")};
    QCommandLineOption memory{QStringLiteral("memory"),
                              QStringLiteral("Coach memory file (missing = empty); saved "
                                             "atomically after every outcome."),
                              QStringLiteral("M")};
    QCommandLineOption decisions{
        QStringLiteral("decisions"),
        QStringLiteral("Where the decision lines go: - (stdout, default) or ADDR:PORT (UDP)."),
        QStringLiteral("ADDR:PORT|-"), QStringLiteral("-")};
    QCommandLineOption duration{QStringLiteral("duration"),
                                QStringLiteral("Stop after S seconds (default: run until killed)."),
                                QStringLiteral("S")};
    QCommandLineOption seed{QStringLiteral("seed"),
                            QStringLiteral("Seed of the Coach's draws (default 0)."),
                            QStringLiteral("N")};
};

/// Sends what the timeline wrote, one datagram per line.
void sendLines(QString &buffer, QUdpSocket &socket, const ssl::Endpoint &to)
{
    for (const QStringView line : QStringView(buffer).split(u'\n', Qt::SkipEmptyParts)) {
        const QByteArray bytes = line.toUtf8();
        socket.writeDatagram(bytes, to.address, to.port);
    }
    buffer.clear();
}

int run(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const LiveOptions o;
    for (const auto &option :
         {o.team, o.planbase, o.vision, o.referee, o.memory, o.decisions, o.duration, o.seed})
        parser.addOption(option);
    if (const int code = parseArguments(parser, self, args, io, 0, 0); code >= 0)
        return code;
    const std::optional<ssl::TeamColor> team = ssl::parseTeamColor(parser.value(o.team));
    if (!team)
        return usageError(self, QStringLiteral("--team blue or --team yellow is required"), io);
    if (!parser.isSet(o.planbase))
        return usageError(self, QStringLiteral("--planbase is required"), io);
    QString error;
    const auto vision = ssl::Endpoint::parse(parser.value(o.vision), &error);
    const auto referee = vision ? ssl::Endpoint::parse(parser.value(o.referee), &error) : vision;
    const bool toStdout = parser.value(o.decisions) == u"-";
    const auto decisions =
        toStdout || !referee ? referee : ssl::Endpoint::parse(parser.value(o.decisions), &error);
    if (!decisions)
        return usageError(self, error, io);
    ssl::LiveCoachOptions live;
    if (parser.isSet(o.seed)) {
        const auto seed = parseSeed(parser.value(o.seed), &error);
        if (!seed)
            return usageError(self, error, io);
        live.seed = *seed;
    }
    double duration = -1;
    if (parser.isSet(o.duration)) {
        bool ok = false;
        duration = parser.value(o.duration).toDouble(&ok);
        if (!ok || !std::isfinite(duration) || duration <= 0)
            return usageError(self, QStringLiteral("--duration takes seconds > 0"), io);
    }

    std::optional<Planbase> planbase = loadPlanbase(parser.value(o.planbase), io);
    const QString memoryPath = parser.value(o.memory);
    std::optional<CoachMemory> memory =
        memoryPath.isEmpty() ? CoachMemory{} : loadMemory(memoryPath, io);
    if (!planbase || !memory)
        return InvalidInput;
    Coach coach(std::move(*planbase));
    coach.setMemory(std::move(*memory));
    ssl::LiveSession session(coach, *team, live);
    if (!session.listen(*vision, *referee, &error)) {
        io.err << "coach live: error: " << error << '\n';
        return InvalidInput;
    }

    QString buffer;
    QTextStream bufferStream(&buffer);
    Io lineIo{toStdout ? io.out : bufferStream, io.err};
    ReplayTimeline timeline(coach.planbase(), true, lineIo);
    timeline.setDetails(true);
    QUdpSocket out;
    session.onFrame = [&](const ssl::ReplayFrame &f) {
        timeline.frame(f);
        lineIo.out.flush();
        if (!toStdout)
            sendLines(buffer, out, *decisions);
        if (f.decision.finished && !memoryPath.isEmpty() &&
            !writeFileAtomically(memoryPath, writeMemory(coach.memory()), &error))
            io.err << memoryPath << ": error: " << error << '\n';
    };
    io.err << "coach live: listening for vision on " << vision->toString() << " and referee on "
           << referee->toString() << '\n';
    io.err.flush();
    if (duration > 0)
        QTimer::singleShot(int(duration * 1000), QCoreApplication::instance(),
                           &QCoreApplication::quit);
    QCoreApplication::exec();
    io.err << "coach live: " << session.counts().visionFrames << " vision and "
           << session.counts().referee << " referee datagrams, " << session.counts().bad << " bad, "
           << session.counts().mergedFrames << " frames\n";
    return Done;
}

} // namespace

Command liveCommand()
{
    Command c{QStringLiteral("live"),
              QStringLiteral("--team blue|yellow --planbase P [--vision ADDR:PORT] "
                             "[--referee ADDR:PORT] [--memory M] [--decisions ADDR:PORT|-] "
                             "[--duration S]"),
              QStringLiteral("Run the Coach on a game's vision and referee packets."),
              {}};
    c.run = [c](const QStringList &args, Io &io) { return run(c, args, io); };
    return c;
}

} // namespace sc::cli
