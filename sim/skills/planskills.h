// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/execution/plantimeline.h"
#include "engine/model/binding.h"
#include "sim/physics/ballmodel.h"
#include "sim/skills/motion.h"

#include <memory>
#include <optional>
#include <vector>

namespace sc::sim {

/// Our robots playing a plan (docs/simulation.md, "Skills"): each control
/// period, the robots the current step's actions name carry them out, the
/// others hold their places.
///
/// - move, dribble: to the action's target point (PlanTimeline: the
///   region's centre) within the robot's limits, around other robots; a
///   dribble at a speed the dribbler holds, facing where it goes.
/// - pass: the passer turns to the receiver and kicks at the speed that
///   arrives at the receiver still rolling (BallModel); the receiver steps
///   onto the ball's line, facing it, dribbler on.
/// - goalshot (also a shot the PlanRun orders): the point of the goal mouth
///   farthest from every opponent's reach, at the top kick speed.
/// An actor with several actions in a step plays them in document order.
class PlanSkills
{
public:
    PlanSkills(const Plan &plan, const Field &field, int variant, const PhysicsOptions &options);
    ~PlanSkills();

    /// One command per robot of @p view.ours, in its order, for step
    /// @p step (1-based) with the roles of @p binding; @p shooting: the ball
    /// carrier is to shoot now. @p situation is the frame's (the step's
    /// targets are taken from it when the step starts).
    std::vector<RobotCommand> commands(const WorldView &view, int step, const Binding &binding,
                                       bool shooting, const Situation &situation);

    /// Where a shot from @p from aims in the goal at +x, past @p theirs.
    Eigen::Vector2d shotTarget(const Eigen::Vector2d &from, const WorldView &view) const;

private:
    /// One action of the current step as it is being played.
    struct Task
    {
        PlanTimeline::ActionSpan span;
        int actor = -1;    ///< robot id
        int receiver = -1; ///< robot id of a pass's receiver
        bool kicked = false;
        bool done = false;
    };
    void enterStep(int step, const Binding &binding, const Situation &situation);
    RobotCommand commandFor(const BodyState &self, const WorldView &view, bool shooting);
    Task *taskOf(int id);
    /// Where robot @p id holds once it has nothing (more) to do.
    void setPlace(int id, const Eigen::Vector2d &place);
    RobotCommand play(Task &task, const BodyState &self, const WorldView &view);
    RobotCommand goTo(const BodyState &self, const Eigen::Vector2d &target, double speed,
                      const WorldView &view, bool dribble) const;
    RobotCommand dribbleTo(Task &task, const BodyState &self, const WorldView &view);
    RobotCommand fetch(const BodyState &self, const WorldView &view) const;
    RobotCommand pass(Task &task, const BodyState &self, const WorldView &view);
    RobotCommand receive(const BodyState &self, const WorldView &view) const;
    RobotCommand shoot(const BodyState &self, const WorldView &view, bool *kicked) const;
    RobotCommand hold(const BodyState &self, const WorldView &view) const;

    const Plan &mPlan;
    Field mField;
    int mVariant = 0;
    PhysicsOptions mOptions;
    Motion mMotion;
    BallModel mBall;
    int mStep = 0;
    std::vector<Task> mTasks;
    bool mShotKicked = false;                             ///< an ordered shot has left
    std::vector<std::pair<int, Eigen::Vector2d>> mPlaces; ///< robot id -> where it holds
};

} // namespace sc::sim
