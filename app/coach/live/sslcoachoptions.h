// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"
#include "app/coach/sessionoptions.h"

#include "engine/selection/coach.h"
#include "ssl/livecoach.h"

#include <QCommandLineOption>

#include <memory>

namespace sc::cli {

/// The options `coach replay` and `coach live` both take: our colour, the
/// planbase, the memory and the seed. Each command adds them to its parser
/// where its --help lists them.
struct SslCoachOptions
{
    /// @p memoryUse ends the --memory help: what the command does with it.
    explicit SslCoachOptions(const QString &memoryUse);

    QCommandLineOption team{QStringLiteral("team"), QStringLiteral("Our colour: blue or yellow."),
                            QStringLiteral("COLOR")};
    QCommandLineOption planbase{QStringLiteral("planbase"), QStringLiteral("The planbase."),
                                QStringLiteral("P")};
    QCommandLineOption memory;
    QCommandLineOption seed{QStringLiteral("seed"),
                            QStringLiteral("Seed of the Coach's draws (default 0)."),
                            QStringLiteral("N")};
    QCommandLineOption stepTimeout{
        QStringLiteral("step-timeout"),
        QStringLiteral("Abort a plan whose step lasts longer than S seconds (default 10)."),
        QStringLiteral("S")};
    QCommandLineOption violationTimeout{
        QStringLiteral("violation-timeout"),
        QStringLiteral("Abort a plan once its next step has been violated for S seconds (the "
                       "ball carrier there, the others not; default: the time the current "
                       "step's actions need at the robots' speeds)."),
        QStringLiteral("S")};
    QCommandLineOption planbaseField{
        QStringLiteral("planbase-field"),
        QStringLiteral("Take the field from the planbase instead of waiting for the first "
                       "geometry packet (a later geometry still replaces it).")};
    QCommandLineOption playOn{
        QStringLiteral("play-on-after-free-kick"),
        QStringLiteral("Running play once a free kick is taken (the ball moved 50 mm), as the "
                       "league's rules have it; by default only after NORMAL_START or "
                       "FORCE_START (docs/ssl.md, \"Game state: set plays in a game\").")};
    /// The factors and the adaptive options (--selection, --adaptive, ...),
    /// as `assess` and `simulate` take them.
    SessionOptions coaching;
};

/// What they say, checked.
struct SslCoachArgs
{
    ssl::TeamColor team = ssl::TeamColor::Blue;
    QString planbase;
    QString memory;             ///< empty: none
    bool planbaseField = false; ///< --planbase-field
    CoachOptions options;       ///< the paper's unless the adaptive options say otherwise
};

/// Reads --team and --planbase (both required), --memory and the Coach's
/// options (which the command added with coaching.addCoachingOptions()) into @p a.
/// Returns the exit code to return at once, or -1 to go on.
int readCoachArgs(const QCommandLineParser &parser, const SslCoachOptions &o, const Command &self,
                  Io &io, SslCoachArgs &a);

/// Reads --seed, --step-timeout and --violation-timeout into @p live; false, with @p error, on a
/// bad one.
bool readLiveOptions(const QCommandLineParser &parser, const SslCoachOptions &o,
                     ssl::LiveCoachOptions &live, QString *error);

/// The value of @p o as seconds >= 0; nullopt, with @p error, for anything else.
std::optional<double> readSeconds(const QCommandLineParser &parser, const QCommandLineOption &o,
                                  QString *error);

/// The Coach on the planbase, with the memory (missing file = empty) and the options;
/// null when either cannot be read, after saying why on io.err.
std::unique_ptr<Coach> loadCoach(const SslCoachArgs &a, Io &io);

} // namespace sc::cli
