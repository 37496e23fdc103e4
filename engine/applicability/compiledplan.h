// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"

#include <array>
#include <cstdint>
#include <vector>

namespace sc {

/// A condition with its roles resolved to indices into the plan's role table.
struct CompiledCondition
{
    enum class Kind : std::uint8_t
    {
        BallCarrier,
        Player,
        PassLineFree,
        Free,
        Opponents,
        Teammates,
        GameState
    };

    Kind kind = Kind::Player;
    int roleA = -1; ///< role, or `from`
    int roleB = -1; ///< `to` of passlinefree
    RegionSet regions;
    double distance2 = 0; ///< squared clearance or radius, mm²
    int min = 0;
    int max = -1;          ///< -1: unbounded
    GameStates gameStates; ///< of a GameState condition
    int source = -1;       ///< index of the condition in its document list

    ConditionClass conditionClass() const
    {
        switch (kind) {
        case Kind::BallCarrier:
        case Kind::Player:
            return ConditionClass::Assignment;
        case Kind::PassLineFree:
        case Kind::Free:
            return ConditionClass::Dependent;
        default:
            return ConditionClass::Independent;
        }
    }
};

/// A variant's or step's conditions, ordered by class when the planbase
/// loads (Assignment, then Dependent, then Independent; document order
/// within a class), as the paper prescribes.
struct ConditionSet
{
    std::vector<CompiledCondition> conditions;
    int assignmentEnd = 0; ///< conditions[0, assignmentEnd) are Assignment
    int dependentEnd = 0;  ///< conditions[assignmentEnd, dependentEnd) are Dependent
    /// A variant without a `gamestate` condition: it holds in running play
    /// only (checked before any condition). Never set for steps, nor by
    /// selectConditions(): the explanation words this rule on its own.
    bool runningOnly = false;

    bool isEmpty() const { return conditions.empty(); }
};

/// The conditions of @p set whose document index lies in [@p begin, @p end),
/// as a set of their own, class order kept: what `coach applicable --explain`
/// proves (docs/formats.md, "Why a plan is not applicable"). A role that a Dependent condition of
/// the range names but no Assignment condition of it binds becomes a free variable: a `player`
/// condition over every region (source -1), so it ranges over all own robots, all-different. @p out
/// is overwritten and its storage reused.
void selectConditions(const ConditionSet &set, int begin, int end, ConditionSet &out);

/// A plan prepared for the Coach: role table, ordered condition sets and
/// the per-kind action counts the experts need.
struct CompiledPlan
{
    std::vector<QString> roles;
    std::vector<ConditionSet> variants;
    std::vector<ConditionSet> steps; ///< steps[0] is empty: step 1 has no conditions
    /// The `ballcarrier` conditions of each step alone: what decides when
    /// the executor moves on (paper §4.3).
    std::vector<ConditionSet> stepBallCarrierParts;
    std::array<int, 3> actionCounts{}; ///< dribble, pass, goalshot
    RegionSet ballCarrierRegions;      ///< union over the variants
    GameStates gameStates;             ///< union over the variants (running when implicit)

    int roleIndex(QStringView role) const;
    /// Dribble, pass and goalshot actions of @p plan (any plan, valid or not).
    static std::array<int, 3> countActions(const Plan &plan);

    /// @p plan must be valid (validatePlanbase() found nothing).
    static CompiledPlan compile(const Plan &plan);
};

} // namespace sc
