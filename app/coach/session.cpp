// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/session.h"
#include "app/coach/inputs.h"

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
    object.insert(QStringLiteral("success_factor"), o.factors.success);
    object.insert(QStringLiteral("failure_factor"), o.factors.failure);
    object.insert(QStringLiteral("sharpen"), o.sharpen);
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
    if (o.factors.success != 1 || o.factors.failure != 1)
        text += QStringLiteral(", factors %1/%2").arg(o.factors.success).arg(o.factors.failure);
    if (o.selection == SelectionRule::Thompson && o.sharpen > 0)
        text += QStringLiteral(", sharpening over %1 plays").arg(o.sharpen);
    if (o.selection == SelectionRule::Thompson)
        text += QStringLiteral("; probabilities estimated from %1 Thompson draws").arg(o.samples);
    return text;
}

} // namespace sc::cli
