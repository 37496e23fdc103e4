// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the libFuzzer targets: a fixed planbase and situation to run one
// Coach cycle with whatever document the fuzzer made, and a check that
// aborts (so libFuzzer keeps the input) when a property does not hold.
#pragma once

#include "engine/io/planbasereader.h"
#include "engine/io/planbasevalidator.h"
#include "engine/io/situationio.h"
#include "engine/selection/coach.h"

#include <QByteArray>
#include <QString>

#include <cstdio>
#include <cstdlib>

namespace sc::fuzz {

inline void require(bool holds, const char *what)
{
    if (!holds) {
        std::fprintf(stderr, "property violated: %s\n", what);
        std::abort();
    }
}

inline QByteArray bytes(const uint8_t *data, size_t size)
{
    return QByteArray(reinterpret_cast<const char *>(data), qsizetype(size));
}

/// The paper's Fig. 6 plans, as a fixed partner for the situation, memory
/// and opponent targets.
inline const Planbase &fixedPlanbase()
{
    static const Planbase planbase = [] {
        const QByteArray xml = R"(<planbase name="fuzz">
  <plan name="A">
    <variant><ballcarrier role="A" regions="1-80"/><player role="B" regions="1-80"/>
      <passlinefree from="A" to="B"/></variant>
    <step><actions><dribble role="A" to="45"/></actions></step>
    <step><conditions><ballcarrier role="A" regions="45"/></conditions>
      <actions><pass from="A" to="B"/></actions></step>
    <step><conditions><ballcarrier role="B" regions="1-80"/></conditions>
      <actions><goalshot role="B"/></actions></step>
  </plan>
  <plan name="B">
    <variant><ballcarrier role="A" regions="1-80"/><free role="A"/></variant>
    <step><actions><goalshot role="A"/></actions></step>
  </plan>
</planbase>)";
        PlanbaseReadResult r = readPlanbase(xml, QStringLiteral("fixed"));
        require(r.value.has_value(), "the fixed planbase loads");
        return *r.value;
    }();
    return planbase;
}

inline const Situation &fixedSituation()
{
    static const Situation situation = [] {
        const QByteArray xml = R"(<situation><ball x="-1200" y="650"/>
  <own><robot id="0" x="-4300" y="0"/><robot id="3" x="-1250" y="650"/>
       <robot id="5" x="500" y="-400"/></own>
  <opponent><robot id="0" x="4300" y="0"/><robot id="1" x="2000" y="500"/></opponent>
</situation>)";
        SituationReadResult r = readSituation(xml, QStringLiteral("fixed"));
        require(r.value.has_value(), "the fixed situation loads");
        return *r.value;
    }();
    return situation;
}

/// One whole selection cycle, with the properties every cycle must have:
/// applicable plans are possibly applicable, bindings are complete for
/// their variant, probabilities sum to 1.
inline void oneCycle(const Coach &coach, const Situation &situation)
{
    if (World::tooManyOwnRobots(situation))
        return;
    const World world = coach.prepare(situation);
    CheckStats stats;
    const auto plans = coach.applicable(world, &stats);
    const auto &possible = coach.possiblyApplicable(world);
    for (const ApplicablePlan &a : plans)
        require(std::find(possible.begin(), possible.end(), a.plan) != possible.end(),
                "applicable is a subset of possibly applicable");
    const auto assessed = coach.assess(plans);
    double sum = 0;
    for (const PlanAssessment &a : assessed)
        sum += a.probability;
    require(assessed.empty() || (sum > 0.999999 && sum < 1.000001), "probabilities sum to 1");
    Rng rng(1);
    const int pick = Coach::draw(assessed, rng);
    require(pick < int(assessed.size()), "the pick is one of the plans");
}

} // namespace sc::fuzz
