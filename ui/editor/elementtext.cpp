// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/elementtext.h"

#include <QCoreApplication>

namespace sc {

namespace {

template <class... Ts> struct Overloaded : Ts...
{
    using Ts::operator()...;
};

QString tr(const char *text)
{
    return QCoreApplication::translate("sc::ElementText", text);
}

QString describeCount(const QString &who, const CountCondition &c)
{
    QString bounds;
    if (c.max == CountCondition::kUnbounded)
        bounds = tr("at least %1").arg(c.min);
    else if (c.min == 0)
        bounds = tr("at most %1").arg(c.max);
    else if (c.min == c.max)
        bounds = tr("exactly %1").arg(c.min);
    else
        bounds = tr("%1 to %2").arg(c.min).arg(c.max);
    return tr("%1 %2 in %3").arg(bounds, who, c.regions.toString());
}

} // namespace

QString describeCondition(const Condition &condition)
{
    return std::visit(
        Overloaded{
            [](const BallCarrierCondition &c) {
                return tr("ball carrier %1 in %2").arg(c.role, c.regions.toString());
            },
            [](const PlayerCondition &c) {
                return tr("player %1 in %2").arg(c.role, c.regions.toString());
            },
            [](const PassLineFreeCondition &c) {
                return tr("pass line %1 \u2192 %2 free (%3 mm)").arg(c.from, c.to).arg(c.clearance);
            },
            [](const FreeCondition &c) { return tr("%1 free (%2 mm)").arg(c.role).arg(c.radius); },
            [](const OpponentsCondition &c) { return describeCount(tr("opponents"), c); },
            [](const TeammatesCondition &c) { return describeCount(tr("teammates"), c); },
        },
        condition);
}

QString describeAction(const Action &action)
{
    return std::visit(
        Overloaded{
            [](const DribbleAction &a) { return tr("%1 dribbles to %2").arg(a.role).arg(a.to); },
            [](const PassAction &a) { return tr("%1 passes to %2").arg(a.from, a.to); },
            [](const GoalshotAction &a) { return tr("%1 shoots at goal").arg(a.role); },
            [](const MoveAction &a) { return tr("%1 moves to %2").arg(a.role).arg(a.to); },
        },
        action);
}

QString conditionTitle(const Condition &condition)
{
    return std::visit(Overloaded{
                          [](const BallCarrierCondition &) { return tr("Ball carrier"); },
                          [](const PlayerCondition &) { return tr("Player"); },
                          [](const PassLineFreeCondition &) { return tr("Pass line free"); },
                          [](const FreeCondition &) { return tr("Free"); },
                          [](const OpponentsCondition &) { return tr("Opponents"); },
                          [](const TeammatesCondition &) { return tr("Teammates"); },
                      },
                      condition);
}

QString actionTitle(ActionKind kind)
{
    switch (kind) {
    case ActionKind::Dribble:
        return tr("Dribble");
    case ActionKind::Pass:
        return tr("Pass");
    case ActionKind::Goalshot:
        return tr("Goal shot");
    case ActionKind::Move:
        return tr("Move");
    }
    return {};
}

} // namespace sc
