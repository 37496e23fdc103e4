// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/live/sslcoachoptions.h"

#include "app/coach/inputs.h"

#include <cmath>

namespace sc::cli {

SslCoachOptions::SslCoachOptions(const QString &memoryUse)
    : memory(QStringLiteral("memory"),
             QStringLiteral("Coach memory file (missing = empty); ") + memoryUse,
             QStringLiteral("M"))
{
}

int readCoachArgs(const QCommandLineParser &parser, const SslCoachOptions &o, const Command &self,
                  Io &io, SslCoachArgs &a)
{
    const std::optional<ssl::TeamColor> team = ssl::parseTeamColor(parser.value(o.team));
    if (!team)
        return usageError(self, QStringLiteral("--team blue or --team yellow is required"), io);
    if (!parser.isSet(o.planbase))
        return usageError(self, QStringLiteral("--planbase is required"), io);
    a.team = *team;
    a.planbase = parser.value(o.planbase);
    a.memory = parser.value(o.memory);
    a.planbaseField = parser.isSet(o.planbaseField);
    QString error;
    const std::optional<CoachOptions> options = o.coaching.readCoaching(parser, &error);
    if (!options)
        return usageError(self, error, io);
    a.options = *options;
    return -1;
}

std::optional<double> readSeconds(const QCommandLineParser &parser, const QCommandLineOption &o,
                                  QString *error)
{
    bool ok = false;
    const double v = parser.value(o).toDouble(&ok);
    if (!ok || !std::isfinite(v) || v < 0) {
        *error = QStringLiteral("--%1 takes seconds (a number >= 0), not '%2'")
                     .arg(o.names().constFirst(), parser.value(o));
        return std::nullopt;
    }
    return v;
}

bool readLiveOptions(const QCommandLineParser &parser, const SslCoachOptions &o,
                     ssl::LiveCoachOptions &live, QString *error)
{
    if (parser.isSet(o.seed)) {
        const auto seed = parseSeed(parser.value(o.seed), error);
        if (!seed)
            return false;
        live.seed = *seed;
    }
    live.playOnAfterFreeKick = parser.isSet(o.playOn);
    if (parser.isSet(o.stepTimeout)) {
        const auto s = readSeconds(parser, o.stepTimeout, error);
        if (!s)
            return false;
        live.play.stepTimeout = *s;
    }
    if (parser.isSet(o.violationTimeout)) {
        const auto s = readSeconds(parser, o.violationTimeout, error);
        if (!s)
            return false;
        live.play.violationTimeout = *s;
    }
    return true;
}

std::unique_ptr<Coach> loadCoach(const SslCoachArgs &a, Io &io)
{
    std::optional<Planbase> planbase = loadPlanbase(a.planbase, io);
    std::optional<CoachMemory> memory =
        a.memory.isEmpty() ? CoachMemory{} : loadMemory(a.memory, io);
    if (!planbase || !memory)
        return nullptr;
    auto coach = std::make_unique<Coach>(std::move(*planbase));
    coach->setMemory(std::move(*memory));
    coach->setOptions(a.options);
    return coach;
}

} // namespace sc::cli
