// SPDX-License-Identifier: GPL-3.0-or-later
#include "replaytimeline.h"
#include "sslcoachoptions.h"
#include "sslruns.h"

#include "engine/savefile.h"
#include "engine/situationio.h"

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
    QCommandLineOption json{QStringLiteral("json"), QStringLiteral("Write JSON lines.")};
    QCommandLineOption everyFrame{everyFrameOption()};
    QCommandLineOption situationAt{
        QStringLiteral("situation-at"),
        QStringLiteral("Write the first frame at or after T seconds as a situation file."),
        QStringLiteral("T")};
    QCommandLineOption output{QStringLiteral("output"),
                              QStringLiteral("With --situation-at: the file (default stdout)."),
                              QStringLiteral("FILE")};
};

int writeSituationAt(ssl::Replay &replay, double at, const QString &log, const QString &output,
                     Io &io)
{
    std::optional<Situation> found;
    replay.run({at, std::numeric_limits<double>::infinity()}, [&](const ssl::ReplayFrame &f) {
        found = f.situation;
        found->gameState = f.decision.gameState.value_or(GameState::Running);
        return false;
    });
    if (!found) {
        io.err << log << ": error: no vision frame at or after " << at << " s\n";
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

} // namespace

int runReplay(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    const ReplayOptions o;
    for (const auto &option : {o.coach.team, o.coach.planbase, o.coach.memory, o.from, o.to, o.json,
                               o.situationAt, o.output, o.coach.seed, o.coach.stepTimeout,
                               o.coach.violationTimeout, o.coach.playOn, o.everyFrame})
        parser.addOption(option);
    parser.addPositionalArgument(QStringLiteral("LOG"),
                                 QStringLiteral("An SSL_LOG_FILE (gzip when it ends in gz)."));
    if (const int code = parseArguments(parser, self, args, io, 1, 1); code >= 0)
        return code;
    SslCoachArgs coachArgs;
    if (const int code = readCoachArgs(parser, o.coach, self, io, coachArgs); code >= 0)
        return code;
    QString error;
    ssl::Replay::Window window;
    // --situation-at T starts the replay at T, like --from T.
    const std::pair<const QCommandLineOption *, double *> times[] = {
        {&o.from, &window.from}, {&o.to, &window.to}, {&o.situationAt, &window.from}};
    for (const auto &[option, into] : times) {
        if (!parser.isSet(*option))
            continue;
        const auto s = readSeconds(parser, *option, &error);
        if (!s)
            return usageError(self, error, io);
        *into = *s;
    }
    ssl::LiveCoachOptions live;
    if (!readLiveOptions(parser, o.coach, live, &error))
        return usageError(self, error, io);

    const std::unique_ptr<Coach> coach = loadCoach(coachArgs, io);
    if (!coach)
        return InvalidInput;
    ssl::Replay replay(*coach, coachArgs.team, live);
    const QString log = parser.positionalArguments().constFirst();
    if (!replay.open(log, &error)) {
        io.err << log << ":1:1: error: " << error << '\n';
        return InvalidInput;
    }
    if (parser.isSet(o.situationAt))
        return writeSituationAt(replay, window.from, log, parser.value(o.output), io);

    ReplayTimeline timeline(coach->planbase(), parser.isSet(o.json), io);
    timeline.setEveryFrame(parser.isSet(o.everyFrame));
    replay.run(window, [&](const ssl::ReplayFrame &f) {
        timeline.frame(f);
        return true;
    });
    timeline.summary(replay);
    for (const QString &problem : replay.problems())
        io.err << log << ": warning: " << problem << '\n';
    return Done;
}

} // namespace sc::cli
