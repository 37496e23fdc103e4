// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "command.h"

#include "engine/coach.h"

#include <QJsonObject>

#include <memory>

namespace sc::cli {

/// A planbase, a situation and, optionally, a memory, loaded and ready for
/// the Coach: what `applicable`, `assess`, `pick` and `bench` share.
struct Session
{
    Situation situation;
    std::unique_ptr<Coach> coach;
    World world;
    qint64 loadMicroseconds = 0; ///< reading, validating and compiling the planbase

    /// Prints diagnostics and returns null when an input is invalid.
    static std::unique_ptr<Session> open(const QString &planbasePath, const QString &situationPath,
                                         const QString &memoryPath, Io &io,
                                         CheckOptions options = {});

    /// {"plan", "variant" (1-based), "binding"} of an applicable plan.
    QJsonObject applicableJson(const ApplicablePlan &plan) const;
    QString planName(const ApplicablePlan &plan) const
    {
        return coach->planbase().plans[plan.plan].name;
    }
};

/// The options --memory, --success-factor and --failure-factor.
struct MemoryOptions
{
    QCommandLineOption memory{QStringLiteral("memory"),
                              QStringLiteral("Coach memory file (missing = empty)."),
                              QStringLiteral("M")};
    QCommandLineOption successFactor{QStringLiteral("success-factor"),
                                     QStringLiteral("Weight of an observed success (default 1)."),
                                     QStringLiteral("F")};
    QCommandLineOption failureFactor{QStringLiteral("failure-factor"),
                                     QStringLiteral("Weight of an observed failure (default 1)."),
                                     QStringLiteral("F")};
    void addTo(QCommandLineParser &parser, bool withFactors);
    /// The factors given; nullopt, with @p error set, when one is malformed.
    std::optional<Factors> factors(const QCommandLineParser &parser, QString *error) const;
    /// What `assess`, `pick` and `map` share: adds these options (with the
    /// factors) and PLANBASE SITUATION, parses @p args and reads the
    /// factors. Returns an exit code to return at once (help, usage error),
    /// or -1 with @p factors set.
    int parse(QCommandLineParser &parser, const Command &self, const QStringList &args, Io &io,
              Factors &factors);
};

} // namespace sc::cli
