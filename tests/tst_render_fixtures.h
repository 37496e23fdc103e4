// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Plans and situations for the render tests and bench_render, built in code
// so that the goldens do not change when the example planbases do.

#include "engine/model/binding.h"
#include "engine/model/planbase.h"
#include "engine/model/situation.h"

namespace sc::renderfixtures {

inline RegionSet regions(const char *text)
{
    return RegionSet::parse(QString::fromLatin1(text)).value_or(RegionSet());
}

inline QString s(const char *text)
{
    return QString::fromLatin1(text);
}

/// The example plan of docs/formats.md ("Complete example"): dribble and run, pass, shoot.
inline Plan wingPass()
{
    Plan p;
    p.name = s("wing-pass");
    Variant v;
    v.conditions = {BallCarrierCondition{s("A"), regions("23 24 33")},
                    PlayerCondition{s("B"), regions("36 37 46 47")},
                    PassLineFreeCondition{s("A"), s("B")},
                    OpponentsCondition{{regions("38 39 48 49"), 0, 1}}};
    p.variants = {v};
    Step s1;
    s1.actions = {DribbleAction{s("A"), 34}, MoveAction{s("B"), 47}};
    Step s2;
    s2.conditions = {BallCarrierCondition{s("A"), regions("34")},
                     PlayerCondition{s("B"), regions("47")}};
    s2.actions = {PassAction{s("A"), s("B")}};
    Step s3;
    s3.conditions = {BallCarrierCondition{s("B"), regions("47 48")}};
    s3.actions = {GoalshotAction{s("B")}};
    p.steps = {s1, s2, s3};
    return p;
}

/// A busy plan for the bench and the crowded snapshots: five roles, six
/// steps, every action kind and every condition kind.
inline Plan overload()
{
    Plan p;
    p.name = s("left-overload");
    Variant v1;
    v1.conditions = {BallCarrierCondition{s("A"), regions("42 43 52 53")},
                     PlayerCondition{s("B"), regions("24 25 34 35")},
                     PlayerCondition{s("C"), regions("15-17")},
                     PlayerCondition{s("D"), regions("56 57 66 67")},
                     PassLineFreeCondition{s("A"), s("B")},
                     FreeCondition{s("C"), 600},
                     OpponentsCondition{{regions("18-20 28-30"), 0, 2}},
                     TeammatesCondition{{regions("44-46"), 1, CountCondition::kUnbounded}}};
    Variant v2;
    v2.conditions = {BallCarrierCondition{s("A"), regions("52 53")},
                     PlayerCondition{s("B"), regions("34 35")}};
    p.variants = {v1, v2};
    Step s1;
    s1.actions = {DribbleAction{s("A"), 44}, MoveAction{s("C"), 18}, MoveAction{s("D"), 58}};
    Step s2;
    s2.conditions = {BallCarrierCondition{s("A"), regions("44")},
                     PlayerCondition{s("B"), regions("24 25 34 35")},
                     PassLineFreeCondition{s("A"), s("B")}};
    s2.actions = {PassAction{s("A"), s("B")}, MoveAction{s("A"), 46}};
    Step s3;
    s3.conditions = {BallCarrierCondition{s("B"), regions("25 35")},
                     PlayerCondition{s("E"), regions("38 48")}};
    s3.actions = {DribbleAction{s("B"), 27}, MoveAction{s("E"), 39}};
    Step s4;
    s4.conditions = {BallCarrierCondition{s("B"), regions("27")}, FreeCondition{s("C")}};
    s4.actions = {PassAction{s("B"), s("C")}};
    Step s5;
    s5.conditions = {BallCarrierCondition{s("C"), regions("18")},
                     PassLineFreeCondition{s("C"), s("E")}};
    s5.actions = {PassAction{s("C"), s("E")}, MoveAction{s("D"), 59}};
    Step s6;
    s6.conditions = {BallCarrierCondition{s("E"), regions("39")}};
    s6.actions = {GoalshotAction{s("E")}};
    p.steps = {s1, s2, s3, s4, s5, s6};
    return p;
}

inline Planbase planbase()
{
    Planbase pb;
    pb.name = s("Render fixtures");
    pb.plans = {wingPass(), overload()};
    return pb;
}

/// Robots that make wing-pass applicable: robot 3 has the ball in 23,
/// robot 5 waits in 37, one opponent near the pass target.
inline Situation wingSituation()
{
    const Field f;
    Situation st;
    auto own = [&](int id, int region) { st.own.push_back({id, f.regionCenter(region), region}); };
    auto opp = [&](int id, double x, double y) { st.opponents.push_back({id, Vec2(x, y), 0}); };
    own(0, 41);
    own(1, 32);
    own(2, 62);
    own(3, 23);
    own(4, 55);
    own(5, 37);
    opp(0, 4300, 0);
    opp(1, 2900, -300);
    opp(2, 1300, 1900);
    opp(3, 600, -1500);
    opp(4, -300, 800);
    opp(5, 2100, 2400);
    st.ball = f.regionCenter(23) + Vec2(150, 0);
    st.ballCarrierId = 3;
    return st;
}

inline Binding wingBinding()
{
    Binding b;
    b.insert(s("A"), 3);
    b.insert(s("B"), 5);
    return b;
}

} // namespace sc::renderfixtures
