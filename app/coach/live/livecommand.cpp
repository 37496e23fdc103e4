// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/inputs.h"
#include "app/coach/live/decisionoutput.h"
#include "app/coach/live/livememory.h"
#include "app/coach/live/replaytimeline.h"
#include "app/coach/live/signalwatcher.h"
#include "app/coach/live/sslcoachoptions.h"
#include "app/coach/live/sslruns.h"

#include "ssl/livesession.h"

#include <QCoreApplication>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace sc::cli {

namespace {

struct LiveOptions
{
    SslCoachOptions coach{QStringLiteral("saved atomically after every outcome.")};
    QCommandLineOption vision{QStringLiteral("vision"),
                              QStringLiteral("Vision address (default 224.5.23.2:10006)."),
                              QStringLiteral("ADDR:PORT"), QStringLiteral("224.5.23.2:10006")};
    QCommandLineOption referee{QStringLiteral("referee"),
                               QStringLiteral("Referee address (default 224.5.23.1:10003)."),
                               QStringLiteral("ADDR:PORT"), QStringLiteral("224.5.23.1:10003")};
    QCommandLineOption tracker{
        QStringLiteral("tracker"),
        QStringLiteral("Tracked vision (TrackerWrapperPacket, e.g. 224.5.23.2:10010): the frames "
                       "come from it, --vision gives the geometry only."),
        QStringLiteral("ADDR:PORT")};
    QCommandLineOption filter{
        QStringLiteral("filter"),
        QStringLiteral("Smooth raw vision (a Kalman filter per robot and the ball, false balls "
                       "ignored; docs/ssl.md).")};
    QCommandLineOption memoryDir{
        QStringLiteral("memory-dir"),
        QStringLiteral("One memory per opponent in DIR (made if missing), named after the "
                       "opponent's team name from the referee; saved after every outcome."),
        QStringLiteral("DIR")};
    QCommandLineOption decisions{
        QStringLiteral("decisions"),
        QStringLiteral("Where the decision lines go: - (stdout, default), ADDR:PORT or "
                       "udp:ADDR:PORT (a datagram per line), tcp:ADDR:PORT (listen; every client "
                       "gets the latest line, then each new one)."),
        QStringLiteral("-|[udp:|tcp:]ADDR:PORT"), QStringLiteral("-")};
    QCommandLineOption maxClients{
        QStringLiteral("max-clients"),
        QStringLiteral("With --decisions tcp:..., how many clients are served at once "
                       "(default %1); more are closed at once.")
            .arg(DecisionOutput::kDefaultMaxClients),
        QStringLiteral("N")};
    QCommandLineOption everyFrame{everyFrameOption()};
    QCommandLineOption duration{QStringLiteral("duration"),
                                QStringLiteral("Stop after S seconds (default: run until killed)."),
                                QStringLiteral("S")};
};

/// The command line, checked.
struct LiveArgs
{
    SslCoachArgs coach;
    ssl::Endpoint vision;
    ssl::Endpoint referee;
    std::optional<ssl::Endpoint> tracker;
    bool filter = false;
    DecisionTarget decisions;
    int maxClients = DecisionOutput::kDefaultMaxClients;
    bool everyFrame = false;
    ssl::LiveCoachOptions live;
    double duration = -1; ///< s; -1: until killed
    QString memoryDir;
};

/// Parses @p args into @p a; returns an exit code to return at once, or -1.
int parse(const Command &self, const QStringList &args, Io &io, LiveArgs &a)
{
    QCommandLineParser parser;
    const LiveOptions o;
    for (const auto &option :
         {o.coach.team, o.coach.planbase, o.vision, o.referee, o.tracker, o.filter, o.coach.memory,
          o.memoryDir, o.decisions, o.maxClients, o.everyFrame, o.duration, o.coach.seed,
          o.coach.stepTimeout, o.coach.violationTimeout, o.coach.planbaseField, o.coach.playOn})
        parser.addOption(option);
    o.coach.coaching.addCoachingOptions(parser);
    if (const int code = parseArguments(parser, self, args, io, 0, 0); code >= 0)
        return code;
    if (const int code = readCoachArgs(parser, o.coach, self, io, a.coach); code >= 0)
        return code;
    a.memoryDir = parser.value(o.memoryDir);
    if (!a.coach.memory.isEmpty() && !a.memoryDir.isEmpty())
        return usageError(self, QStringLiteral("--memory and --memory-dir exclude each other"), io);
    QString error;
    const auto vision = ssl::Endpoint::parse(parser.value(o.vision), &error);
    const auto referee = vision ? ssl::Endpoint::parse(parser.value(o.referee), &error) : vision;
    if (!referee)
        return usageError(self, error, io);
    a.vision = *vision;
    a.referee = *referee;
    if (parser.isSet(o.tracker) &&
        !(a.tracker = ssl::Endpoint::parse(parser.value(o.tracker), &error)))
        return usageError(self, error, io);
    const auto decisions = DecisionTarget::parse(parser.value(o.decisions), &error);
    if (!decisions)
        return usageError(self, error, io);
    a.decisions = *decisions;
    if (parser.isSet(o.maxClients)) {
        const auto n =
            parseCount(parser.value(o.maxClients), QStringLiteral("max-clients"), 1, &error);
        if (!n)
            return usageError(self, error, io);
        a.maxClients = int(std::min<qint64>(*n, 1 << 20));
    }
    a.everyFrame = parser.isSet(o.everyFrame);
    a.filter = parser.isSet(o.filter);
    if (!readLiveOptions(parser, o.coach, a.live, &error))
        return usageError(self, error, io);
    if (parser.isSet(o.duration)) {
        bool ok = false;
        a.duration = parser.value(o.duration).toDouble(&ok);
        if (!ok || !std::isfinite(a.duration) || a.duration <= 0)
            return usageError(self, QStringLiteral("--duration takes seconds > 0"), io);
    }
    return -1;
}

/// Binds the vision and referee sockets and opens the decision output;
/// false after saying why.
bool openSockets(ssl::LiveSession &session, DecisionOutput &out, const LiveArgs &a, Io &io)
{
    QString error;
    if (!session.listen(a.vision, a.referee, &error, a.tracker) || !out.open(&error)) {
        io.err << "coach live: error: " << error << '\n';
        return false;
    }
    io.err << "coach live: listening for vision on " << a.vision.toString() << " and referee on "
           << a.referee.toString();
    if (a.tracker)
        io.err << " (geometry only), tracker on " << a.tracker->toString();
    io.err << ", decisions to " << a.decisions.toString() << '\n';
    io.err.flush();
    return true;
}

/// Turns each merged frame into decision lines on @p out, following and
/// saving the opponent's memory as it goes.
class FrameWriter
{
public:
    FrameWriter(Coach &coach, const LiveArgs &a, DecisionOutput &out, LiveMemory &memory, Io &io)
        : mArgs(a), mOut(out), mMemory(memory), mIo(io), mBufferStream(&mBuffer),
          mTimeline(coach.planbase(), true, mLineIo)
    {
        mTimeline.setDetails(true);
        mTimeline.setEveryFrame(a.everyFrame);
    }

    void frame(const ssl::Frame &f)
    {
        if (f.referee) {
            const ssl::TeamColor them = mArgs.coach.team == ssl::TeamColor::Blue
                                            ? ssl::TeamColor::Yellow
                                            : ssl::TeamColor::Blue;
            mMemory.follow(f.referee->team(them).name);
        }
        mTimeline.frame(f);
        mBufferStream.flush();
        mOut.send(mBuffer);
        mBuffer.clear();
        if (f.decision.ended && f.decision.ended->learned())
            mMemory.learnt();
    }

private:
    const LiveArgs &mArgs;
    DecisionOutput &mOut;
    LiveMemory &mMemory;
    Io &mIo;
    QString mBuffer;
    QTextStream mBufferStream;
    Io mLineIo{mBufferStream, mIo.err};
    ReplayTimeline mTimeline;
};

/// The memory to learn into, checked before the sockets open; false after saying why.
bool openMemory(LiveMemory &memory, const LiveArgs &a)
{
    if (!a.memoryDir.isEmpty())
        return memory.openDirectory(a.memoryDir);
    return a.coach.memory.isEmpty() || memory.openFile(a.coach.memory);
}

/// Listens and writes decisions until the duration is over or SIGTERM or
/// SIGINT comes; then finishes the memory's saves and says what it did.
int serve(Coach &coach, const LiveArgs &a, Io &io)
{
    LiveMemory memory(coach, io.err);
    if (!openMemory(memory, a))
        return InvalidInput;
    SignalWatcher watcher;
    QObject::connect(&watcher, &SignalWatcher::received, [&io](int signal) {
        io.err << "coach live: " << SignalWatcher::name(signal) << ", stopping\n";
        QCoreApplication::quit();
    });
    ssl::LiveSession session(coach, a.coach.team, a.live);
    if (a.coach.planbaseField)
        session.setField(coach.planbase().effectiveField());
    session.setFiltering(a.filter);
    DecisionOutput out(a.decisions, io.out, io.err, a.maxClients);
    if (!openSockets(session, out, a, io))
        return InvalidInput;
    FrameWriter writer(coach, a, out, memory, io);
    session.onFrame = [&](const ssl::Frame &f) { writer.frame(f); };
    session.onWarning = [&io](const QString &w) { io.err << "coach live: warning: " << w << '\n'; };
    if (a.duration > 0)
        QTimer::singleShot(int(a.duration * 1000), QCoreApplication::instance(),
                           &QCoreApplication::quit);
    QCoreApplication::exec();
    const ssl::ReplayCounts &n = session.counts();
    io.err << "coach live: " << n.visionFrames << " vision and " << n.referee
           << " referee datagrams, " << n.bad << " bad, " << n.mergedFrames << " frames\n";
    if (a.decisions.kind == DecisionTarget::Kind::Tcp)
        io.err << "coach live: decision clients: " << out.clients() << " connected, "
               << out.refused() << " refused, " << out.dropped() << " dropped\n";
    return memory.finish() ? Done : InvalidInput;
}

} // namespace

int runLive(const Command &self, const QStringList &args, Io &io)
{
    LiveArgs a;
    if (const int code = parse(self, args, io, a); code >= 0)
        return code;
    const std::unique_ptr<Coach> coach = loadCoach(a.coach, io);
    if (!coach)
        return InvalidInput;
    return serve(*coach, a, io);
}

} // namespace sc::cli
