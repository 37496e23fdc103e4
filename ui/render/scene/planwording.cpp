// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/scene/planwording.h"

#include <QStringList>

namespace sc::planwording {

QString countRange(const CountCondition &c)
{
    if (c.max == CountCondition::kUnbounded)
        return c.min > 0 ? QStringLiteral("\u2265 %1").arg(c.min) : QStringLiteral("any number");
    if (c.min <= 0)
        return QStringLiteral("\u2264 %1").arg(c.max);
    if (c.min == c.max)
        return QString::number(c.min);
    return QStringLiteral("%1\u2013%2").arg(c.min).arg(c.max);
}

QString condition(const Condition &c)
{
    if (const auto *b = std::get_if<BallCarrierCondition>(&c))
        return QStringLiteral("%1 has the ball in %2").arg(b->role, b->regions.toString());
    if (const auto *p = std::get_if<PlayerCondition>(&c))
        return QStringLiteral("%1 stands in %2").arg(p->role, p->regions.toString());
    if (const auto *l = std::get_if<PassLineFreeCondition>(&c)) {
        QString text = QStringLiteral("pass line %1\u2192%2 free").arg(l->from, l->to);
        if (l->clearance != PassLineFreeCondition::kDefaultClearance)
            text += QStringLiteral(" by %1 mm").arg(l->clearance);
        return text;
    }
    if (const auto *f = std::get_if<FreeCondition>(&c))
        return QStringLiteral("%1 free within %2 mm").arg(f->role).arg(f->radius);
    if (const auto *o = std::get_if<OpponentsCondition>(&c))
        return QStringLiteral("opponents in %1: %2").arg(o->regions.toString(), countRange(*o));
    if (const auto *t = std::get_if<TeammatesCondition>(&c))
        return QStringLiteral("teammates in %1: %2").arg(t->regions.toString(), countRange(*t));
    if (const auto *g = std::get_if<GameStateCondition>(&c))
        return QStringLiteral("game state: %1").arg(g->states.toString());
    return {};
}

QString action(const Action &a)
{
    if (const auto *d = std::get_if<DribbleAction>(&a))
        return QStringLiteral("%1 dribbles to %2").arg(d->role).arg(d->to);
    if (const auto *p = std::get_if<PassAction>(&a))
        return QStringLiteral("%1 passes to %2").arg(p->from, p->to);
    if (const auto *g = std::get_if<GoalshotAction>(&a))
        return QStringLiteral("%1 shoots at the goal").arg(g->role);
    if (const auto *m = std::get_if<MoveAction>(&a))
        return QStringLiteral("%1 moves to %2").arg(m->role).arg(m->to);
    return {};
}

QString actions(const std::vector<Action> &actions, const QString &separator)
{
    QStringList parts;
    for (const Action &a : actions)
        parts << action(a);
    return parts.join(separator);
}

} // namespace sc::planwording
