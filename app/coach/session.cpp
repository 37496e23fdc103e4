// SPDX-License-Identifier: GPL-3.0-or-later
#include "session.h"
#include "inputs.h"

#include <QElapsedTimer>

namespace sc::cli {

std::unique_ptr<Session> Session::open(const QString &planbasePath, const QString &situationPath,
                                       const QString &memoryPath, Io &io, CheckOptions options)
{
    QElapsedTimer timer;
    timer.start();
    std::optional<Planbase> planbase = loadPlanbase(planbasePath, io);
    std::optional<Situation> situation = loadSituation(situationPath, io);
    std::optional<CoachMemory> memory =
        memoryPath.isEmpty() ? CoachMemory{} : loadMemory(memoryPath, io);
    if (!planbase || !situation || !memory)
        return nullptr;
    auto s = std::make_unique<Session>();
    s->coach = std::make_unique<Coach>(std::move(*planbase), options);
    s->loadMicroseconds = timer.nsecsElapsed() / 1000;
    s->coach->setMemory(std::move(*memory));
    s->situation = std::move(*situation);
    s->world = s->coach->prepare(s->situation);
    return s;
}

QJsonObject Session::applicableJson(const ApplicablePlan &plan) const
{
    return {{QStringLiteral("plan"), planName(plan)},
            {QStringLiteral("variant"), plan.variant + 1},
            {QStringLiteral("binding"), bindingJson(coach->bindingOf(plan, world))}};
}

void MemoryOptions::addTo(QCommandLineParser &parser, bool withFactors)
{
    parser.addOption(memory);
    if (withFactors) {
        parser.addOption(successFactor);
        parser.addOption(failureFactor);
    }
}

std::optional<Factors> MemoryOptions::factors(const QCommandLineParser &parser,
                                              QString *error) const
{
    Factors f;
    if (parser.isSet(successFactor)) {
        const auto v =
            parseFactor(parser.value(successFactor), QStringLiteral("success-factor"), error);
        if (!v)
            return std::nullopt;
        f.success = *v;
    }
    if (parser.isSet(failureFactor)) {
        const auto v =
            parseFactor(parser.value(failureFactor), QStringLiteral("failure-factor"), error);
        if (!v)
            return std::nullopt;
        f.failure = *v;
    }
    return f;
}

int MemoryOptions::parse(QCommandLineParser &parser, const Command &self, const QStringList &args,
                         Io &io, Factors &factors)
{
    addTo(parser, true);
    addPlanbaseAndSituation(parser);
    if (const int code = parseArguments(parser, self, args, io, 2, 2); code >= 0)
        return code;
    QString error;
    const std::optional<Factors> given = this->factors(parser, &error);
    if (!given)
        return usageError(self, error, io);
    factors = *given;
    return -1;
}

} // namespace sc::cli
