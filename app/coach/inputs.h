// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"

#include "engine/model/binding.h"
#include "engine/model/planbase.h"
#include "engine/model/situation.h"
#include "engine/selection/memory.h"

#include <QCommandLineParser>
#include <QJsonObject>

#include <optional>

namespace sc {
struct World;
}

namespace sc::cli {

/// Reads and validates; on failure prints every diagnostic to stderr.
std::optional<Planbase> loadPlanbase(const QString &path, Io &io);
std::optional<Situation> loadSituation(const QString &path, Io &io);
/// A missing file is an empty memory; a corrupt one is an error.
std::optional<CoachMemory> loadMemory(const QString &path, Io &io);

/// A non-negative finite number given to option @p option.
std::optional<double> parseFactor(const QString &text, const QString &option, QString *error);
/// A whole number >= @p min given to option @p option.
std::optional<qint64> parseCount(const QString &text, const QString &option, qint64 min,
                                 QString *error);

/// A seed: any whole number from 0 to 2^64-1.
std::optional<std::uint64_t> parseSeed(const QString &text, QString *error);

/// Reads `--episodes N` (1 to @p maxEpisodes) and `--seed S` into
/// @p episodes and @p seed when they are given; an error message, or empty.
QString readEpisodesAndSeed(const QCommandLineParser &parser,
                            const QCommandLineOption &episodesOption,
                            const QCommandLineOption &seedOption, qint64 maxEpisodes,
                            qint64 &episodes, std::uint64_t &seed);

QJsonObject bindingJson(const Binding &binding);
/// "A=3 B=5"
QString bindingText(const Binding &binding);
/// {"id": 3, "region": 34} or null when no own robot holds the ball.
QJsonValue ballCarrierJson(const World &world);
/// A record count: a whole number as an integer (as format 1 has them),
/// a fraction left by forgetting as a number.
QJsonValue countJson(double count);
/// The same as text: "3", "1000000000000000", "0.75".
QString countText(double count);

/// Writes a JSON document followed by a newline.
void printJson(const QJsonObject &object, Io &io);

} // namespace sc::cli
