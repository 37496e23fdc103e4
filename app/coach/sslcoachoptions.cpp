// SPDX-License-Identifier: GPL-3.0-or-later
#include "sslcoachoptions.h"

#include "inputs.h"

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
    return -1;
}

bool readSeed(const QCommandLineParser &parser, const SslCoachOptions &o,
              ssl::LiveCoachOptions &live, QString *error)
{
    if (!parser.isSet(o.seed))
        return true;
    const auto seed = parseSeed(parser.value(o.seed), error);
    if (!seed)
        return false;
    live.seed = *seed;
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
    return coach;
}

} // namespace sc::cli
