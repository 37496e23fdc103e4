// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/inputs.h"

#include "engine/applicability/world.h"
#include "engine/io/memoryio.h"
#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "engine/io/xmldocumentwriter.h"

#include <QJsonDocument>

#include <cmath>

namespace sc::cli {

namespace {

void printDiagnostics(const Diagnostics &diagnostics, Io &io)
{
    for (const Diagnostic &d : diagnostics)
        io.err << d.toString() << '\n';
}

} // namespace

std::optional<Planbase> loadPlanbase(const QString &path, Io &io)
{
    PlanbaseReadResult result = readPlanbaseFile(path);
    printDiagnostics(result.diagnostics, io);
    return std::move(result.value);
}

std::optional<Situation> loadSituation(const QString &path, Io &io)
{
    SituationReadResult result = readSituationFile(path);
    printDiagnostics(result.diagnostics, io);
    if (result.value && World::tooManyOwnRobots(*result.value)) {
        io.err << path << ":1:1: error: the Coach handles at most " << World::kMaxOwnRobots
               << " own robots; this situation has " << result.value->own.size() << '\n';
        return std::nullopt;
    }
    return std::move(result.value);
}

std::optional<CoachMemory> loadMemory(const QString &path, Io &io)
{
    MemoryReadResult result = readMemoryFile(path);
    printDiagnostics(result.diagnostics, io);
    return std::move(result.value);
}

std::optional<double> parseFactor(const QString &text, const QString &option, QString *error)
{
    bool ok = false;
    const double value = text.toDouble(&ok);
    if (!ok || !std::isfinite(value) || value < 0) {
        *error = QStringLiteral("--%1 takes a non-negative number, not '%2'").arg(option, text);
        return std::nullopt;
    }
    return value;
}

std::optional<qint64> parseCount(const QString &text, const QString &option, qint64 min,
                                 QString *error)
{
    bool ok = false;
    const qint64 value = text.toLongLong(&ok);
    if (!ok || value < min) {
        *error = QStringLiteral("--%1 takes a whole number of at least %2, not '%3'")
                     .arg(option)
                     .arg(min)
                     .arg(text);
        return std::nullopt;
    }
    return value;
}

std::optional<std::uint64_t> parseSeed(const QString &text, QString *error)
{
    bool ok = false;
    const std::uint64_t seed = text.toULongLong(&ok);
    if (!ok) {
        *error = QStringLiteral("--seed takes a whole number from 0 to 2^64-1, not '%1'").arg(text);
        return std::nullopt;
    }
    return seed;
}

QString readEpisodesAndSeed(const QCommandLineParser &parser,
                            const QCommandLineOption &episodesOption,
                            const QCommandLineOption &seedOption, qint64 maxEpisodes,
                            qint64 &episodes, std::uint64_t &seed)
{
    QString error;
    if (parser.isSet(episodesOption)) {
        const auto n =
            parseCount(parser.value(episodesOption), QStringLiteral("episodes"), 1, &error);
        if (!n || *n > maxEpisodes)
            return n ? QStringLiteral("--episodes takes at most %1").arg(maxEpisodes) : error;
        episodes = *n;
    }
    if (parser.isSet(seedOption)) {
        const auto given = parseSeed(parser.value(seedOption), &error);
        if (!given)
            return error;
        seed = *given;
    }
    return {};
}

QJsonObject bindingJson(const Binding &binding)
{
    QJsonObject o;
    for (auto it = binding.begin(); it != binding.end(); ++it)
        o.insert(it.key(), it.value());
    return o;
}

QString bindingText(const Binding &binding)
{
    QStringList parts;
    for (auto it = binding.begin(); it != binding.end(); ++it)
        parts << QStringLiteral("%1=%2").arg(it.key()).arg(it.value());
    return parts.join(u' ');
}

QJsonValue ballCarrierJson(const World &world)
{
    if (world.ballCarrier < 0)
        return QJsonValue::Null;
    return QJsonObject{{QStringLiteral("id"), world.ownIds[world.ballCarrier]},
                       {QStringLiteral("region"), world.ownRegions[world.ballCarrier]}};
}

void printJson(const QJsonObject &object, Io &io)
{
    io.out << QJsonDocument(object).toJson(QJsonDocument::Indented);
}

QJsonValue countJson(double count)
{
    if (count == std::trunc(count) && std::abs(count) <= 9e15)
        return QJsonValue(qint64(count));
    return QJsonValue(count);
}

QString countText(double count)
{
    return XmlDocumentWriter::formatNumber(count);
}

} // namespace sc::cli
