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

void Session::addSelectionJson(QJsonObject &object) const
{
    const CoachOptions &o = coach->options();
    if (o.isPaper())
        return;
    object.insert(QStringLiteral("selection"), selectionRuleName(o.selection));
    object.insert(QStringLiteral("context"), o.context);
    object.insert(QStringLiteral("discount"), o.discount);
    object.insert(QStringLiteral("detect_change"), o.detectChange);
    if (o.selection == SelectionRule::Thompson)
        object.insert(QStringLiteral("samples"), o.samples);
}

QString Session::selectionText() const
{
    const CoachOptions &o = coach->options();
    if (o.isPaper())
        return {};
    QString text = QStringLiteral("selection %1").arg(selectionRuleName(o.selection));
    if (o.context)
        text += QStringLiteral(", context records");
    if (o.discount != 1)
        text += QStringLiteral(", discount %1").arg(o.discount);
    if (o.detectChange)
        text += QStringLiteral(", change detection");
    if (o.selection == SelectionRule::Thompson)
        text += QStringLiteral("; probabilities estimated from %1 Thompson draws").arg(o.samples);
    return text;
}

void MemoryOptions::addTo(QCommandLineParser &parser, bool withFactors)
{
    parser.addOption(memory);
    if (withFactors) {
        parser.addOption(successFactor);
        parser.addOption(failureFactor);
        for (const auto &o : {selection, context, discount, detectChange, samples, adaptive})
            parser.addOption(o);
    }
}

std::optional<CoachOptions> MemoryOptions::options(const QCommandLineParser &parser,
                                                   QString *error) const
{
    const std::optional<Factors> f = factors(parser, error);
    if (!f)
        return std::nullopt;
    CoachOptions o = parser.isSet(adaptive) ? CoachOptions::adaptive() : CoachOptions{};
    o.factors = *f;
    if (parser.isSet(selection)) {
        const auto rule = parseSelectionRule(parser.value(selection));
        if (!rule) {
            *error = QStringLiteral("--selection takes proportional, thompson or greedy-mode, "
                                    "not '%1'")
                         .arg(parser.value(selection));
            return std::nullopt;
        }
        o.selection = *rule;
    }
    if (parser.isSet(context))
        o.context = true;
    if (parser.isSet(detectChange))
        o.detectChange = true;
    if (parser.isSet(discount)) {
        bool ok = false;
        const double g = parser.value(discount).toDouble(&ok);
        if (!ok || !(g > 0 && g <= 1)) {
            *error = QStringLiteral("--discount takes a number G with 0 < G <= 1, not '%1'")
                         .arg(parser.value(discount));
            return std::nullopt;
        }
        o.discount = g;
    }
    if (parser.isSet(samples)) {
        const auto n = parseCount(parser.value(samples), QStringLiteral("samples"), 1, error);
        if (!n)
            return std::nullopt;
        if (*n > 10'000'000) {
            *error = QStringLiteral("--samples takes at most 10000000");
            return std::nullopt;
        }
        o.samples = int(*n);
    }
    return o;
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
                         Io &io, CoachOptions &options)
{
    addTo(parser, true);
    addPlanbaseAndSituation(parser);
    if (const int code = parseArguments(parser, self, args, io, 2, 2); code >= 0)
        return code;
    QString error;
    const std::optional<CoachOptions> given = this->options(parser, &error);
    if (!given)
        return usageError(self, error, io);
    options = *given;
    return -1;
}

} // namespace sc::cli
