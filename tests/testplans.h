// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Small builders so that engine tests state plans and situations in a line each.

#include "engine/model/planbase.h"
#include "engine/model/situation.h"

namespace sc::test {

inline RegionSet regions(const char *text)
{
    return *RegionSet::parse(QString::fromLatin1(text));
}

inline Condition ballcarrier(const char *role, const char *r)
{
    return BallCarrierCondition{QString::fromLatin1(role), regions(r)};
}

inline Condition player(const char *role, const char *r)
{
    return PlayerCondition{QString::fromLatin1(role), regions(r)};
}

inline Condition passLineFree(const char *from, const char *to, double clearance = 200)
{
    return PassLineFreeCondition{QString::fromLatin1(from), QString::fromLatin1(to), clearance};
}

inline Condition freeRole(const char *role, double radius = 500)
{
    return FreeCondition{QString::fromLatin1(role), radius};
}

inline Condition opponents(const char *r, int min = 0, int max = -1)
{
    return OpponentsCondition{{regions(r), min, max}};
}

inline Condition teammates(const char *r, int min = 0, int max = -1)
{
    return TeammatesCondition{{regions(r), min, max}};
}

/// `gamestate is`: @p states as in the document ("kickoff-ours direct-free-ours").
inline Condition gameState(const char *states)
{
    return GameStateCondition{*GameStates::parse(QString::fromUtf8(states))};
}

inline Action dribble(const char *role, int to)
{
    return DribbleAction{QString::fromLatin1(role), to};
}

inline Action pass(const char *from, const char *to)
{
    return PassAction{QString::fromLatin1(from), QString::fromLatin1(to)};
}

inline Action goalshot(const char *role)
{
    return GoalshotAction{QString::fromLatin1(role)};
}

inline Action move(const char *role, int to)
{
    return MoveAction{QString::fromLatin1(role), to};
}

/// The paper's Fig. 5: A = dribble, pass, goalshot; B = pass, goalshot;
/// both with the same variant (A carries the ball in 34-36, B waits in 37-39).
inline Planbase paperFig5()
{
    const Variant v{{ballcarrier("A", "34-36"), player("B", "37-39"), passLineFree("A", "B")}};
    Plan a{QStringLiteral("A"), {}, {v}, {}};
    a.steps.push_back({{}, {dribble("A", 45)}});
    a.steps.push_back({{ballcarrier("A", "45")}, {pass("A", "B")}});
    a.steps.push_back({{ballcarrier("B", "37-39")}, {goalshot("B")}});
    Plan b{QStringLiteral("B"), {}, {v}, {}};
    b.steps.push_back({{}, {pass("A", "B")}});
    b.steps.push_back({{ballcarrier("B", "37-39")}, {goalshot("B")}});
    return {QStringLiteral("Fig. 5"), {}, std::nullopt, {a, b}};
}

inline Robot robotAt(int id, double x, double y)
{
    return {id, Vec2(x, y), 0};
}

inline Robot robotIn(int id, int region, const Field &f = {})
{
    return {id, f.regionCenter(region), region};
}

} // namespace sc::test
