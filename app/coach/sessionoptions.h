// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"
#include "app/coach/session.h"

#include <QCommandLineOption>

#include <memory>
#include <optional>

namespace sc::cli {

/// What the commands on PLANBASE SITUATION (`applicable`, `assess`, `pick`,
/// `map`, `bench`, `simulate`) share: --json, --memory, the factors
/// (--success-factor, --failure-factor) and the adaptive options
/// (--selection, --context, --discount, --detect-change, --sharpen,
/// --samples, --adaptive), reading
/// them, and the Session they open. One place, so that a bad value gets
/// the same words from every command and a new command gets them all by
/// adding one object.
///
/// A command adds json and the memory options where its --help lists
/// them (addOption(json), addMemoryOptions()), its own options, then
/// calls parse() and, after its own checks, open().
class SessionOptions
{
public:
    /// The Coach's options a command takes besides --memory.
    enum class Coaching
    {
        MemoryOnly, ///< just --memory (bench: it times the paper's cycle)
        Adaptive    ///< --memory, the factors and the adaptive options
    };

    /// @p jsonHelp is the command's --help text for --json.
    explicit SessionOptions(const QString &jsonHelp = QStringLiteral("Print the result as JSON."));

    const QCommandLineOption json;
    const QCommandLineOption memory{QStringLiteral("memory"),
                                    QStringLiteral("Coach memory file (missing = empty)."),
                                    QStringLiteral("M")};
    const QCommandLineOption successFactor{
        QStringLiteral("success-factor"),
        QStringLiteral("Weight of an observed success (default 1)."), QStringLiteral("F")};
    const QCommandLineOption failureFactor{
        QStringLiteral("failure-factor"),
        QStringLiteral("Weight of an observed failure (default 1)."), QStringLiteral("F")};
    const QCommandLineOption selection{
        QStringLiteral("selection"),
        QStringLiteral("How the Coach chooses: proportional (the paper, default), thompson "
                       "(Thompson sampling of the Beta 2-2 records) or greedy-mode (always the "
                       "best score)."),
        QStringLiteral("RULE")};
    const QCommandLineOption context{
        QStringLiteral("context"),
        QStringLiteral("Context-aware records: dribble, pass and goalshot also learn by region "
                       "(kind@REGION, pass@FROM>TO), backing off to the kind-wide record while "
                       "a context has few observations (memory format 2).")};
    const QCommandLineOption discount{
        QStringLiteral("discount"),
        QStringLiteral("Forgetting: at each update a record's counts are multiplied by G first, "
                       "0 < G <= 1 (default 1: keep every count, the paper)."),
        QStringLiteral("G")};
    const QCommandLineOption detectChange{
        QStringLiteral("detect-change"),
        QStringLiteral("Change detection: when a plan's outcomes fall far below its record "
                       "(a CUSUM test), every record is shrunk to 2 observations so the Coach "
                       "explores again.")};
    const QCommandLineOption sharpen{
        QStringLiteral("sharpen"),
        QStringLiteral("Thompson, sharpening with experience: a draw weighs every count by "
                       "(N + n) / 2N, n the plays the Coach remembers, so it explores widely "
                       "at first and commits as it learns (default 0: off)."),
        QStringLiteral("N")};
    const QCommandLineOption samples{
        QStringLiteral("samples"),
        QStringLiteral("Thompson draws behind each probability shown (default %1).")
            .arg(CoachOptions::kDefaultSamples),
        QStringLiteral("N")};
    const QCommandLineOption adaptive{
        QStringLiteral("adaptive"),
        QStringLiteral("The preset the adaptation benchmark found best: stands for --selection "
                       "thompson --context --detect-change --sharpen 100 (explicit flags "
                       "override it).")};

    /// Adds --memory and, for Coaching::Adaptive, the factors and the
    /// adaptive options, in that order.
    void addMemoryOptions(QCommandLineParser &parser, Coaching coaching);
    /// Adds the factors and the adaptive options alone, for `replay` and
    /// `live`, which have a --memory of their own; read them with
    /// readCoaching().
    void addCoachingOptions(QCommandLineParser &parser) const;
    /// The factors and the adaptive options addCoachingOptions() added;
    /// nullopt, with @p error set, when one is malformed.
    std::optional<CoachOptions> readCoaching(const QCommandLineParser &parser, QString *error) const
    {
        return readAdaptive(parser, error);
    }

    /// Adds PLANBASE and SITUATION (@p situationHelp), parses @p args,
    /// which must give exactly those two, and reads the Coach's options.
    /// Returns an exit code to return at once (--help, a usage error,
    /// printed), or -1 to go on.
    int parse(QCommandLineParser &parser, const Command &self, const QStringList &args, Io &io,
              const QString &situationHelp = QStringLiteral("The situation."));
    /// parse() without reading the Coach's options, for a command that
    /// checks some of its own first: then readCoachOptions() is its to call.
    int parsePlanbaseAndSituation(QCommandLineParser &parser, const Command &self,
                                  const QStringList &args, Io &io,
                                  const QString &situationHelp = QStringLiteral("The situation."));
    /// Reads the factors and the adaptive options, when they were added,
    /// into coachOptions(). Returns the usage error's message, or empty.
    QString readCoachOptions(const QCommandLineParser &parser);

    bool isJson(const QCommandLineParser &parser) const { return parser.isSet(json); }
    /// The Coach's options read: the paper's unless Coaching::Adaptive.
    const CoachOptions &coachOptions() const { return mCoachOptions; }

    /// The Session on PLANBASE SITUATION with the --memory given (when it
    /// was added) and the Coach's options read; null, after printing the
    /// diagnostics, when an input is invalid.
    std::unique_ptr<Session> open(const QCommandLineParser &parser, Io &io,
                                  CheckOptions checks = {}) const;

private:
    /// @p f with the factors given on the command line in place of its own.
    std::optional<Factors> factors(const QCommandLineParser &parser, Factors f,
                                   QString *error) const;
    std::optional<CoachOptions> readAdaptive(const QCommandLineParser &parser,
                                             QString *error) const;

    bool mHasMemory = false;
    bool mHasCoaching = false;
    CoachOptions mCoachOptions;
};

} // namespace sc::cli
