// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/condition.h"

namespace sc {

namespace {
template <class... Ts> struct Overloaded : Ts...
{
    using Ts::operator()...;
};
// Clang 14 does not deduce aggregate template arguments (P1816): say how.
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;
} // namespace

ConditionClass conditionClass(const Condition &c)
{
    return std::visit(Overloaded{
                          [](const BallCarrierCondition &) { return ConditionClass::Assignment; },
                          [](const PlayerCondition &) { return ConditionClass::Assignment; },
                          [](const PassLineFreeCondition &) { return ConditionClass::Dependent; },
                          [](const FreeCondition &) { return ConditionClass::Dependent; },
                          [](const CountCondition &) { return ConditionClass::Independent; },
                          [](const GameStateCondition &) { return ConditionClass::Independent; },
                      },
                      c);
}

QString conditionElementName(const Condition &c)
{
    return std::visit(
        Overloaded{
            [](const BallCarrierCondition &) { return QStringLiteral("ballcarrier"); },
            [](const PlayerCondition &) { return QStringLiteral("player"); },
            [](const PassLineFreeCondition &) { return QStringLiteral("passlinefree"); },
            [](const FreeCondition &) { return QStringLiteral("free"); },
            [](const OpponentsCondition &) { return QStringLiteral("opponents"); },
            [](const TeammatesCondition &) { return QStringLiteral("teammates"); },
            [](const GameStateCondition &) { return QStringLiteral("gamestate"); },
        },
        c);
}

std::vector<QString> conditionRoles(const Condition &c)
{
    return std::visit(
        Overloaded{
            [](const BallCarrierCondition &b) { return std::vector<QString>{b.role}; },
            [](const PlayerCondition &p) { return std::vector<QString>{p.role}; },
            [](const PassLineFreeCondition &p) {
                return std::vector<QString>{p.from, p.to};
            },
            [](const FreeCondition &f) { return std::vector<QString>{f.role}; },
            [](const CountCondition &) { return std::vector<QString>{}; },
            [](const GameStateCondition &) { return std::vector<QString>{}; },
        },
        c);
}

QString assignedRole(const Condition &c)
{
    if (const auto *b = std::get_if<BallCarrierCondition>(&c))
        return b->role;
    if (const auto *p = std::get_if<PlayerCondition>(&c))
        return p->role;
    return {};
}

const RegionSet *conditionRegions(const Condition &c)
{
    if (const auto *b = std::get_if<BallCarrierCondition>(&c))
        return &b->regions;
    if (const auto *p = std::get_if<PlayerCondition>(&c))
        return &p->regions;
    if (const auto *o = std::get_if<OpponentsCondition>(&c))
        return &o->regions;
    if (const auto *t = std::get_if<TeammatesCondition>(&c))
        return &t->regions;
    return nullptr;
}

} // namespace sc
