// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/binding.h"
#include "engine/model/field.h"
#include "engine/model/planbase.h"
#include "engine/model/situation.h"

#include <QString>

#include <optional>
#include <vector>

namespace sc {

/// One model of a plan over time: where every role and the ball stand
/// before and after each step, where each action starts and ends, and the
/// positions in between for animation. The renderer's plan board, the
/// editor's step edits and hit-testing, the simulator and the Coach
/// panel's playback all read it, so that they agree with what is drawn.
///
/// Rules (actions within a step run in document order):
/// - A role starts at its bound robot (with a situation and a binding),
///   else at the centre of the bounding cell of the regions of the first
///   Assignment condition that names it (the chosen variant first, then
///   the steps). Its *region* is its robot's region, else the region of
///   that set nearest to where it is drawn. Roles nothing places stay
///   unplaced (no position, region 0).
/// - A role's *regions* are the set it may stand in: its Assignment
///   condition's regions, replaced by each step's Assignment condition on
///   it when that step starts, and by {to} after its move or dribble.
/// - dribble/move: the role goes to the centre of region `to`; a dribble
///   takes the ball along. pass: the receiver gets the ball where it
///   stands. goalshot: the ball goes into the goal (goalTarget()) and
///   nobody holds it.
///
/// Thread safety: a PlanTimeline is immutable after construction; const
/// members may be called from several threads. It keeps a reference to
/// @p plan, which must outlive it.
class PlanTimeline
{
public:
    struct RoleState
    {
        QString role;
        std::optional<Vec2> position; ///< mm, nullopt when nothing places the role
        int region = 0;               ///< 1..80 where it stands, 0 when unplaced
        RegionSet regions;            ///< where the plan lets it stand at this point
        int robotId = -1;             ///< bound robot, -1 if none
        /// Whether the plan has brought the role into play by now: the
        /// variant or a step so far binds it, or it has acted.
        bool inPlay = false;
    };
    struct State
    {
        std::vector<RoleState> roles; ///< in role order (roles())
        QString ballCarrier;          ///< role holding the ball, empty if none
        std::optional<Vec2> ball;
    };
    /// One action as it is played: who acts, where it starts and where it goes.
    struct ActionSpan
    {
        int step = 0;   ///< 1-based
        int action = 0; ///< 0-based within the step
        int index = 0;  ///< 0-based over the whole plan (the order of actions())
        ActionKind kind = ActionKind::Pass;
        QString role;   ///< acting role (the passer)
        QString target; ///< receiver of a pass, else empty
        std::optional<Vec2> from;
        std::optional<Vec2> to;
        int fromRegion = 0; ///< the actor's region when the action starts
        /// The action's target region (docs/formats.md, "6. Simulated opponents"): dribble/move
        /// `to`, the receiver's region for a pass, the shooter's region for a shot.
        int targetRegion = 0;
    };

    PlanTimeline(const Plan &plan, const Field &field, int variantIndex = 0,
                 const Situation *situation = nullptr, const Binding *binding = nullptr);

    /// Every role of the plan in order of first appearance (variants in
    /// order, then steps): the order the role colours follow.
    static std::vector<QString> rolesOf(const Plan &plan);
    const std::vector<QString> &roles() const { return mRoles; }
    int roleIndex(const QString &role) const;
    int stepCount() const { return int(mPlan.steps.size()); }
    const Field &field() const { return mField; }

    /// The board when step @p step (1-based) starts: after every action of
    /// the steps before it, with step @p step's conditions applied to the
    /// roles' regions. stepCount() + 1 is the board after the plan.
    const State &before(int step) const;
    /// The board after every action of step @p step (1-based; 0 = start).
    const State &after(int step) const { return before(step + 1); }
    /// Every action of the plan in order, with its positions when played.
    const std::vector<ActionSpan> &actions() const { return mActions; }
    /// The actions of step @p step (1-based), as a range into actions().
    std::pair<int, int> actionRange(int step) const;

    /// The board at time @p t for animation: step k plays during
    /// [k-1, k], its actions one after another in equal shares; moving
    /// roles and the ball are interpolated linearly. Clamped to
    /// [0, stepCount()].
    State at(double t) const;

    /// The centre of the bounding cell of a region set (the field centre if empty).
    static Vec2 boundingCellCenter(const Field &field, const RegionSet &regions);
    /// The region of @p regions whose centre is nearest @p p (first on ties; 0 if empty).
    static int nearestRegion(const Field &field, const RegionSet &regions, const Vec2 &p);
    /// Where a shot ends: inside the opponent goal, behind the goal line.
    static Vec2 goalTarget(const Field &field);

private:
    void enterStep(State &state, int step) const;
    void play(State &state, int step, std::vector<ActionSpan> *spans);
    RoleState *roleState(State &state, const QString &role) const;

    const Plan &mPlan;
    Field mField;
    std::vector<QString> mRoles;
    std::vector<State> mBefore; ///< [k-1]: before step k, k = 1..stepCount()+1
    std::vector<ActionSpan> mActions;
    std::vector<State> mAfterAction; ///< the board after each of actions()
    std::vector<int> mFirstAction;   ///< per step (0-based) + end
};

} // namespace sc
