// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/sessionoptions.h"

#include "engine/execution/simulator.h"

#include <QCommandLineOption>
#include <QCommandLineParser>

#include <cstdint>

namespace sc::cli {

/// The command line of `coach play`, read and checked.
struct PlayArgs
{
    qint64 episodes = 10;
    std::uint64_t seed = 0;
    SimulationPolicy policy = SimulationPolicy::Coach;
    QString opponent; ///< profile file, empty: the default defence
    QString plan;     ///< --plan NAME, empty: the policy chooses
    QString record;   ///< --record LOG
    double stepTimeout = 10;
    bool learn = false;
    bool json = false;
};

/// The options of `coach play` but the shared ones (SessionOptions), in --help order.
struct PlayOptionSet
{
    QCommandLineOption opponent{
        QStringLiteral("opponent"),
        QStringLiteral("The opponent profile whose <defence> the opponents play (default: the "
                       "robot in its penalty area keeps goal, the others stand)."),
        QStringLiteral("PROFILE")};
    QCommandLineOption plan{QStringLiteral("plan"),
                            QStringLiteral("Always play this plan (it must be applicable)."),
                            QStringLiteral("NAME")};
    QCommandLineOption policy{QStringLiteral("policy"),
                              QStringLiteral("coach (default: the Coach picks and learns) or "
                                             "uniform (every applicable plan alike)."),
                              QStringLiteral("POLICY")};
    QCommandLineOption episodes{QStringLiteral("episodes"),
                                QStringLiteral("Episodes to play (default 10)."),
                                QStringLiteral("N")};
    QCommandLineOption seed{QStringLiteral("seed"),
                            QStringLiteral("Seed of every random choice (default 0)."),
                            QStringLiteral("S")};
    QCommandLineOption learn{QStringLiteral("learn"),
                             QStringLiteral("Write the memory back to --memory after every "
                                            "episode (atomically, under its lock).")};
    QCommandLineOption record{
        QStringLiteral("record"),
        QStringLiteral("Write the episodes as an SSL log (gzip when LOG ends in gz)."),
        QStringLiteral("LOG")};
    QCommandLineOption stepTimeout{
        QStringLiteral("step-timeout"),
        QStringLiteral("Seconds of game time a step may last (default 10)."), QStringLiteral("S")};

    void addTo(QCommandLineParser &parser, SessionOptions &session) const;
    /// Reads the command line into @p args (the Coach's options into
    /// @p session); the usage error's message, or empty.
    QString read(const QCommandLineParser &parser, SessionOptions &session, PlayArgs &args) const;
};

} // namespace sc::cli
