// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/binding.h"
#include "engine/field.h"
#include "engine/planbase.h"
#include "engine/situation.h"

#include <QString>

#include <optional>
#include <vector>

namespace sc {

/// Where the roles of a plan stand and who holds the ball, step by step:
/// a dribble or move sets the role's position to the centre of its target
/// region, a pass gives the ball to the receiver where it stands, a shot
/// sends it into the goal. Actions within a step run in document order.
///
/// Roles start at their bound robot (with a situation and a binding) or
/// else at the centre of the bounding cell of the regions of the first
/// Assignment condition naming them (the chosen variant first, then the
/// steps). Roles that nothing places stay unplaced.
class PlanBoard
{
public:
    struct RoleState
    {
        QString role;
        std::optional<Vec2> position;
        int robotId = -1; ///< bound robot, -1 if none
    };
    struct State
    {
        std::vector<RoleState> roles; ///< in role order
        QString ballCarrier;          ///< role holding the ball, empty if none
        std::optional<Vec2> ball;
    };
    /// One action as it is played: where it starts and where it goes.
    struct Move
    {
        int step = 0;   ///< 1-based
        int action = 0; ///< 0-based within the step
        ActionKind kind = ActionKind::Pass;
        QString role;   ///< acting role (the passer)
        QString target; ///< receiver of a pass, else empty
        std::optional<Vec2> from;
        std::optional<Vec2> to;
    };

    PlanBoard(const Plan &plan, const Field &field, int variantIndex = 0,
              const Situation *situation = nullptr, const Binding *binding = nullptr);

    /// Every role of the plan in order of first appearance (variants in
    /// order, then steps): the order the role colours follow.
    static std::vector<QString> rolesOf(const Plan &plan);
    const std::vector<QString> &roles() const { return mRoles; }
    int roleIndex(const QString &role) const;

    /// The board before step @p step (1-based): after every action of the
    /// steps before it. stepCount() + 1 is the board after the plan.
    State before(int step) const;
    /// Every action of the plan in order, with its positions when played.
    const std::vector<Move> &moves() const { return mMoves; }
    int stepCount() const { return int(mPlan.steps.size()); }

    /// The centre of the bounding cell of a region set (the field centre if empty).
    static Vec2 boundingCellCenter(const Field &field, const RegionSet &regions);
    /// Where a shot ends: the middle of the opponent goal.
    Vec2 goalTarget() const;

private:
    void play(State &state, int step, std::vector<Move> *moves) const;
    std::optional<Vec2> *positionOf(State &state, const QString &role) const;

    const Plan &mPlan;
    Field mField;
    std::vector<QString> mRoles;
    State mInitial;
    std::vector<Move> mMoves;
};

} // namespace sc
