// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/live/logsender.h"
#include "app/coach/live/replaytimeline.h"
#include "app/coach/live/sslcoachoptions.h"
#include "app/coach/live/sslruns.h"

#include "engine/io/savefile.h"
#include "engine/io/situationio.h"

#include <cmath>
#include <limits>

namespace sc::cli {

namespace {

struct ReplayOptions
{
    SslCoachOptions coach{QStringLiteral("read, not written: the replay learns in memory only.")};
    QCommandLineOption from{QStringLiteral("from"),
                            QStringLiteral("Start at S seconds after the first record."),
                            QStringLiteral("S")};
    QCommandLineOption to{QStringLiteral("to"),
                          QStringLiteral("Stop at S seconds after the first record."),
                          QStringLiteral("S")};
    QCommandLineOption json{jsonOption(QStringLiteral("Write JSON lines."))};
    QCommandLineOption everyFrame{everyFrameOption()};
    QCommandLineOption tracker{QStringLiteral("tracker"),
                               QStringLiteral("Frames from the log's tracker records (type 5); "
                                              "vision records give the geometry only.")};
    QCommandLineOption situationAt{
        QStringLiteral("situation-at"),
        QStringLiteral("Write the first frame at or after T seconds as a situation file."),
        QStringLiteral("T")};
    QCommandLineOption output{QStringLiteral("output"),
                              QStringLiteral("With --situation-at: the file (default stdout)."),
                              QStringLiteral("FILE")};
    QCommandLineOption send{
        QStringLiteral("send"),
        QStringLiteral("Instead of running the Coach, send the log's vision and referee records "
                       "as UDP datagrams to these addresses, at the times they were received."),
        QStringLiteral("VISION_ADDR:PORT,REFEREE_ADDR:PORT")};
    QCommandLineOption speed{QStringLiteral("speed"),
                             QStringLiteral("With --send: F times real time (default 1)."),
                             QStringLiteral("F")};
};

int writeSituationAt(ssl::Replay &replay, double at, const QString &log, const QString &output,
                     Io &io)
{
    std::optional<Situation> found;
    replay.run({at, std::numeric_limits<double>::infinity()}, [&](const ssl::Frame &f) {
        found = f.situation;
        found->gameState = f.decision.gameState.value_or(GameState::Running);
        return false;
    });
    if (!found) {
        io.err << log << ":1:1: error: no vision frame at or after " << at << " s\n";
        return InvalidInput;
    }
    const QByteArray xml = writeSituation(*found);
    if (output.isEmpty()) {
        io.out << QString::fromUtf8(xml);
        return Done;
    }
    QString error;
    if (!writeFileAtomically(output, xml, &error)) {
        io.err << output << ": error: " << error << '\n';
        return InvalidInput;
    }
    return Done;
}

/// `coach replay LOG --send ...`: plays the log to the addresses, then says
/// on stderr what it sent.
int sendLog(const QString &log, const LogSendOptions &options, Io &io)
{
    LogSender sender(options);
    QString error;
    if (!sender.send(log, &error)) {
        io.err << log << ":1:1: error: " << error << '\n';
        return InvalidInput;
    }
    const LogSendCounts &n = sender.counts();
    io.err << "coach replay: sent " << n.vision << " vision datagrams to "
           << options.vision.toString() << " and " << n.referee << " referee datagrams to "
           << options.referee.toString() << " in " << QString::number(n.seconds, 'f', 3) << " s ("
           << n.skipped << " records skipped, " << n.bad << " bad)\n";
    return Done;
}

/// The command line, checked.
struct ReplayArgs
{
    SslCoachArgs coach;
    ssl::Replay::Window window;
    ssl::LiveCoachOptions live;
    QString log;
    bool json = false;
    bool everyFrame = false;
    bool tracker = false;
    bool situationAt = false;           ///< write the situation at window.from instead
    QString output;                     ///< of --situation-at; empty: stdout
    std::optional<LogSendOptions> send; ///< --send: play the log, run no Coach
};

/// Reads --send and --speed (and the window) into @p a; the other options
/// do not go with --send. Returns an exit code to return at once, or -1.
int parseSend(const QCommandLineParser &parser, const ReplayOptions &o, const Command &self, Io &io,
              ReplayArgs &a)
{
    const QStringList allowed{o.send.names().constFirst(), o.speed.names().constFirst(),
                              o.from.names().constFirst(), o.to.names().constFirst()};
    for (const QString &name : parser.optionNames())
        if (!allowed.contains(name))
            return usageError(self, QStringLiteral("--%1 does not go with --send").arg(name), io);
    const QStringList to = parser.value(o.send).split(u',');
    if (to.size() != 2)
        return usageError(
            self,
            QStringLiteral("--send takes VISION_ADDR:PORT,REFEREE_ADDR:PORT, not '%1'")
                .arg(parser.value(o.send)),
            io);
    QString error;
    const auto vision = ssl::Endpoint::parse(to[0], &error);
    const auto referee = vision ? ssl::Endpoint::parse(to[1], &error) : vision;
    if (!referee)
        return usageError(self, error, io);
    LogSendOptions send{*vision, *referee};
    if (parser.isSet(o.speed)) {
        bool ok = false;
        send.speed = parser.value(o.speed).toDouble(&ok);
        if (!ok || !std::isfinite(send.speed) || send.speed <= 0)
            return usageError(
                self,
                QStringLiteral("--speed takes a number F > 0, not '%1'").arg(parser.value(o.speed)),
                io);
    }
    send.from = a.window.from;
    send.to = a.window.to;
    a.send = send;
    return -1;
}

/// Parses @p args into @p a; returns an exit code to return at once, or -1.
int parse(const Command &self, const QStringList &args, Io &io, ReplayArgs &a)
{
    QCommandLineParser parser;
    const ReplayOptions o;
    for (const auto &option :
         {o.coach.team, o.coach.planbase, o.coach.memory, o.from, o.to, o.json, o.situationAt,
          o.output, o.coach.seed, o.coach.stepTimeout, o.coach.violationTimeout,
          o.coach.planbaseField, o.coach.playOn, o.everyFrame, o.tracker, o.send, o.speed})
        parser.addOption(option);
    o.coach.coaching.addCoachingOptions(parser);
    parser.addPositionalArgument(QStringLiteral("LOG"),
                                 QStringLiteral("An SSL_LOG_FILE (gzip when it ends in gz)."));
    if (const int code = parseArguments(parser, self, args, io, 1, 1); code >= 0)
        return code;
    if (!parser.isSet(o.send) && parser.isSet(o.speed))
        return usageError(self, QStringLiteral("--speed goes with --send only"), io);
    if (!parser.isSet(o.send))
        if (const int code = readCoachArgs(parser, o.coach, self, io, a.coach); code >= 0)
            return code;
    QString error;
    // --situation-at T starts the replay at T, like --from T.
    const std::pair<const QCommandLineOption *, double *> times[] = {
        {&o.from, &a.window.from}, {&o.to, &a.window.to}, {&o.situationAt, &a.window.from}};
    for (const auto &[option, into] : times) {
        if (!parser.isSet(*option))
            continue;
        const auto s = readSeconds(parser, *option, &error);
        if (!s)
            return usageError(self, error, io);
        *into = *s;
    }
    a.log = parser.positionalArguments().constFirst();
    if (parser.isSet(o.send))
        return parseSend(parser, o, self, io, a);
    if (!readLiveOptions(parser, o.coach, a.live, &error))
        return usageError(self, error, io);
    a.json = parser.isSet(o.json);
    a.everyFrame = parser.isSet(o.everyFrame);
    a.tracker = parser.isSet(o.tracker);
    a.situationAt = parser.isSet(o.situationAt);
    a.output = parser.value(o.output);
    return -1;
}

} // namespace

int runReplay(const Command &self, const QStringList &args, Io &io)
{
    ReplayArgs a;
    if (const int code = parse(self, args, io, a); code >= 0)
        return code;
    if (a.send)
        return sendLog(a.log, *a.send, io);
    const std::unique_ptr<Coach> coach = loadCoach(a.coach, io);
    if (!coach)
        return InvalidInput;
    ssl::Replay replay(*coach, a.coach.team, a.live);
    if (a.coach.planbaseField)
        replay.setField(coach->planbase().effectiveField());
    replay.useTracker(a.tracker);
    QString error;
    if (!replay.open(a.log, &error)) {
        io.err << a.log << ":1:1: error: " << error << '\n';
        return InvalidInput;
    }
    if (a.situationAt)
        return writeSituationAt(replay, a.window.from, a.log, a.output, io);

    ReplayTimeline timeline(coach->planbase(), a.json, io);
    timeline.setEveryFrame(a.everyFrame);
    replay.run(a.window, [&](const ssl::Frame &f) {
        timeline.frame(f);
        return true;
    });
    timeline.summary(replay);
    for (const QString &problem : replay.problems())
        io.err << a.log << ": warning: " << problem << '\n';
    // Still a log, so not an error; but a replay that saw nothing should say so.
    if (replay.counts().visionFrames == 0)
        io.err << a.log << ": warning: no vision frames\n";
    return Done;
}

} // namespace sc::cli
