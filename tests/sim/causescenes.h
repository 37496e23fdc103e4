// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Scenes in which a plan played in physics ends by one cause each
// (tst_sim_play): positions in mm, regions found from them.

#include "engine/model/planbase.h"
#include "engine/model/situation.h"
#include "testplans.h"

#include <QByteArray>

#include <vector>

namespace sc::test {

struct CauseScene
{
    QString cause;       ///< as `coach play` names it
    Plan plan;           ///< named after the cause
    Situation situation; ///< own robot 1 (role A) holds the ball
    double stepTimeout = 10;
};

/// The region of @p p as condition text.
inline QByteArray regionText(const Vec2 &p)
{
    return QByteArray::number(Field{}.regionAt(p));
}

inline Situation causeSituation(const std::vector<Vec2> &own, const std::vector<Vec2> &theirs)
{
    Situation s;
    for (int i = 0; i < int(own.size()); ++i)
        s.own.push_back({i + 1, own[std::size_t(i)], 0});
    for (int i = 0; i < int(theirs.size()); ++i)
        s.opponents.push_back({i + 10, theirs[std::size_t(i)], 0});
    // The ball at A's front, towards +x.
    s.ball = own.front() + Vec2(100, 0);
    return s;
}

/// A plan @p name whose variant puts A (and B, C when given) where @p s has them.
inline Plan causePlan(const char *name, const Situation &s)
{
    std::vector<Condition> v{ballcarrier("A", regionText(s.own[0].position).constData())};
    const char *roles[] = {"A", "B", "C"};
    for (std::size_t i = 1; i < s.own.size() && i < 3; ++i)
        v.push_back(player(roles[i], regionText(s.own[i].position).constData()));
    return Plan{QString::fromLatin1(name), {}, {Variant{v}}, {}};
}

inline std::vector<CauseScene> causeScenes()
{
    std::vector<CauseScene> out;
    const Vec2 a(-3150, 375), b(-450, 375); // an open pass in our half
    const auto add = [&](const char *cause, const Situation &s) -> Plan & {
        out.push_back({QString::fromLatin1(cause), causePlan(cause, s), s});
        return out.back().plan;
    };
    add("goal", causeSituation({{2250, 0}}, {})).steps.push_back({{}, {goalshot("A")}});
    add("completed", causeSituation({a, b}, {})).steps.push_back({{}, {pass("A", "B")}});
    add("intercepted", causeSituation({a, b}, {(a + b) / 2}))
        .steps.push_back({{}, {pass("A", "B")}});
    // A wall of standing defenders in front of the goal, 20 mm apart.
    std::vector<Vec2> wall;
    for (double y = -500; y <= 500; y += 200)
        wall.emplace_back(3300, y);
    add("saved", causeSituation({{2250, 0}}, wall)).steps.push_back({{}, {goalshot("A")}});
    // A teammate just off the line of the shot deflects it over the touch line.
    const Vec2 shooter(2250, -2200);
    const Vec2 along = (Vec2(4500, 0) - shooter).normalized(), side(-along.y(), along.x());
    add("missed", causeSituation({shooter, shooter + 600 * along - 70 * side}, {}))
        .steps.push_back({{}, {goalshot("A")}});
    // B runs off as the pass comes: the ball rolls on over the touch line.
    const Vec2 wide(-3000, -2000), runner(-1000, -2600);
    add("out", causeSituation({wide, runner}, {}))
        .steps.push_back({{}, {move("B", Field{}.regionAt({-1000, 0})), pass("A", "B")}});
    // C stands on the pass line and takes the ball.
    add("lost", causeSituation({a, b, (a + b) / 2}, {})).steps.push_back({{}, {pass("A", "B")}});
    // Step 2 wants B where it never goes.
    Plan &violated = add("violated", causeSituation({a, b}, {}));
    violated.steps.push_back({{}, {move("B", Field{}.regionAt(b + Vec2(0, 750)))}});
    violated.steps.push_back({{ballcarrier("A", regionText(a).constData()),
                               player("B", regionText({2250, -2600}).constData())},
                              {pass("A", "B")}});
    // A long dribble with one second allowed.
    add("timeout", causeSituation({a}, {}))
        .steps.push_back({{}, {dribble("A", Field{}.regionAt(a + Vec2(2700, 0)))}});
    out.back().stepTimeout = 1;
    return out;
}

} // namespace sc::test
