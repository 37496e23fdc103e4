// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/plan/elementtext.h"

#include "ui/render/scene/planwording.h"

#include <QCoreApplication>

namespace sc {

namespace {

template <class... Ts> struct Overloaded : Ts...
{
    using Ts::operator()...;
};
// Clang 14 does not deduce aggregate template arguments (P1816): say how.
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

QString tr(const char *text)
{
    return QCoreApplication::translate("sc::ElementText", text);
}

} // namespace

QString describeCondition(const Condition &condition)
{
    return planwording::condition(condition);
}

QString describeAction(const Action &action)
{
    return planwording::action(action);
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
                          [](const GameStateCondition &) { return tr("Game state"); },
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
