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
    /// The JSON keys that say how a non-default selection was shown
    /// ({"selection", "samples"}); none for the paper's proportional draw,
    /// so its output stays as it was.
    void addSelectionJson(QJsonObject &object) const;
    /// ", selection thompson (probabilities from 1000 draws)" or empty.
    QString selectionText() const;

    /// {"plan", "variant" (1-based), "binding"} of an applicable plan.
    QJsonObject applicableJson(const ApplicablePlan &plan) const;
    QString planName(const ApplicablePlan &plan) const
    {
        return coach->planbase().plans[plan.plan].name;
    }
};

/// The options --memory, --success-factor and --failure-factor, and the
/// adaptive options (CoachOptions): --selection, --context, --discount,
/// --detect-change, --samples and the preset --adaptive.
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
    QCommandLineOption selection{
        QStringLiteral("selection"),
        QStringLiteral("How the Coach chooses: proportional (the paper, default), thompson "
                       "(Thompson sampling of the Beta 2-2 records) or greedy-mode (always the "
                       "best score)."),
        QStringLiteral("RULE")};
    QCommandLineOption context{
        QStringLiteral("context"),
        QStringLiteral("Context-aware records: dribble, pass and goalshot also learn by region "
                       "(kind@REGION, pass@FROM>TO), backing off to the kind-wide record while "
                       "a context has few observations (memory format 2).")};
    QCommandLineOption discount{
        QStringLiteral("discount"),
        QStringLiteral("Forgetting: at each update a record's counts are multiplied by G first, "
                       "0 < G <= 1 (default 1: keep every count, the paper)."),
        QStringLiteral("G")};
    QCommandLineOption detectChange{
        QStringLiteral("detect-change"),
        QStringLiteral("Change detection: when a plan's outcomes fall far below its record "
                       "(a CUSUM test), every record is shrunk to 2 observations so the Coach "
                       "explores again.")};
    QCommandLineOption samples{
        QStringLiteral("samples"),
        QStringLiteral("Thompson draws behind each probability shown (default %1).")
            .arg(CoachOptions::kDefaultSamples),
        QStringLiteral("N")};
    QCommandLineOption adaptive{
        QStringLiteral("adaptive"),
        QStringLiteral("The preset the adaptation benchmark found best: stands for --selection "
                       "thompson --context --detect-change (explicit flags override it).")};

    /// Adds --memory and, @p withFactors, the factors and the adaptive options.
    void addTo(QCommandLineParser &parser, bool withFactors);
    /// The factors given; nullopt, with @p error set, when one is malformed.
    std::optional<Factors> factors(const QCommandLineParser &parser, QString *error) const;
    /// The factors and the adaptive options given; nullopt, with @p error
    /// set, when one is malformed.
    std::optional<CoachOptions> options(const QCommandLineParser &parser, QString *error) const;
    /// What `assess`, `pick` and `map` share: adds these options and
    /// PLANBASE SITUATION, parses @p args and reads the options. Returns an
    /// exit code to return at once (help, usage error), or -1 with
    /// @p options set.
    int parse(QCommandLineParser &parser, const Command &self, const QStringList &args, Io &io,
              CoachOptions &options);
};

} // namespace sc::cli
