// SPDX-License-Identifier: GPL-3.0-or-later
// `coach play` (docs/cli.md): plans played in physics, each episode judged
// by PlanRun as in a game, the policy choosing and learning through the
// Simulator's one loop.
#include "app/coach/sim/playcommand.h"

#include "app/coach/sim/playargs.h"
#include "app/coach/sim/playoutput.h"

#include "engine/io/memorystore.h"
#include "sim/episode/episodesource.h"
#include "sim/episode/recorder.h"

#include <QElapsedTimer>

#include <memory>

namespace sc::cli {

namespace {

/// The applicable plan named @p name as an index into @p simulator's
/// applicable plans; -1, after saying why, when there is none.
int applicableNamed(const Simulator &simulator, const Session &session, const QString &name, Io &io)
{
    const Planbase &pb = session.coach->planbase();
    const auto known = std::find_if(pb.plans.begin(), pb.plans.end(),
                                    [&](const Plan &p) { return p.name == name; });
    if (known == pb.plans.end()) {
        io.err << "coach play: error: the planbase has no plan '" << name << "'\n";
        return -1;
    }
    const auto &applicable = simulator.applicable();
    for (int i = 0; i < int(applicable.size()); ++i)
        if (applicable[std::size_t(i)].plan == int(known - pb.plans.begin()))
            return i;
    io.err << "coach play: error: plan '" << name << "' is not applicable in the situation\n";
    return -1;
}

std::optional<std::optional<OpponentProfile>> loadOpponent(const QString &path, Io &io)
{
    if (path.isEmpty())
        return std::optional<OpponentProfile>();
    OpponentReadResult read = readOpponentFile(path);
    for (const Diagnostic &d : read.diagnostics)
        io.err << d.toString() << '\n';
    if (!read.value)
        return std::nullopt;
    return std::optional<OpponentProfile>(std::move(*read.value));
}

/// Plays the episodes with @p source and prints them; the exit code.
int playEpisodes(Simulator &simulator, sim::EpisodeSource &source, Session &session,
                 const PlayArgs &a, const QString &memoryPath, Io &io)
{
    std::unique_ptr<sim::Recorder> recorder;
    QString error;
    if (!a.record.isEmpty()) {
        recorder = std::make_unique<sim::Recorder>();
        if (!recorder->open(a.record, source.field(), &error)) {
            io.err << error << '\n';
            return InvalidInput;
        }
        source.onStart = [&] { recorder->startEpisode(); };
        source.onFrame = [&](const sim::WorldView &v) { recorder->frame(v); };
    }
    const PlayOutput output(session.coach->planbase(), a.json, io);
    source.onEnd = [&](const sim::PlayedEpisode &p) {
        if (recorder)
            recorder->endEpisode();
        output.episode(int(source.played().size()), p);
    };
    simulator.setOutcomeSource(source.sourceFor(simulator));
    // With --learn the memory is saved after every episode, under its lock.
    bool saved = true;
    const auto save = [&](int) {
        if (!a.learn)
            return true;
        saved = updateMemoryFile(
            memoryPath, [&](CoachMemory &m) { m = session.coach->memory(); }, &error);
        return saved;
    };
    QElapsedTimer wall;
    wall.start();
    simulator.run(a.policy, int(a.episodes), a.seed, save, 1);
    const double wallSeconds = double(wall.nsecsElapsed()) * 1e-9;
    if (recorder && !recorder->close(&error))
        saved = false;
    if (!saved) {
        io.err << error << '\n';
        return InvalidInput;
    }
    output.summary(source.played(), wallSeconds);
    return Done;
}

} // namespace

int runPlay(const Command &self, const QStringList &args, Io &io)
{
    QCommandLineParser parser;
    SessionOptions options;
    const PlayOptionSet o;
    o.addTo(parser, options);
    if (const int code = options.parsePlanbaseAndSituation(
            parser, self, args, io, QStringLiteral("The situation every episode starts from."));
        code >= 0)
        return code;
    PlayArgs a;
    if (const QString error = o.read(parser, options, a); !error.isEmpty())
        return usageError(self, error, io);
    const auto session = options.open(parser, io);
    const auto opponent = loadOpponent(a.opponent, io);
    if (!session || !opponent)
        return InvalidInput;
    Simulator simulator(*session->coach, session->situation, opponent->value_or(OpponentProfile{}));
    if (simulator.applicable().empty()) {
        io.err << "coach play: error: no plan is applicable in the situation\n";
        return InvalidInput;
    }
    if (!a.plan.isEmpty()) {
        const int only = applicableNamed(simulator, *session, a.plan, io);
        if (only < 0)
            return InvalidInput;
        simulator.setOnlyPlan(only);
    }
    sim::EpisodeOptions episode;
    episode.play.stepTimeout = a.stepTimeout;
    sim::EpisodeSource source(*session->coach, session->situation, *opponent, episode);
    return playEpisodes(simulator, source, *session, a, parser.value(options.memory), io);
}

OutcomeSource physicsSource(Coach &coach, const Situation &situation,
                            const OpponentProfile &opponent, const Simulator &simulator)
{
    auto source =
        std::make_shared<sim::EpisodeSource>(coach, situation, opponent, sim::EpisodeOptions{});
    OutcomeSource play = source->sourceFor(simulator);
    // The source lives as long as the function that plays through it.
    return [source, play](int i, Rng &rng) { return play(i, rng); };
}

} // namespace sc::cli
