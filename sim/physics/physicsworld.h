// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "engine/selection/rng.h"
#include "sim/physics/physicsoptions.h"
#include "sim/robotcommand.h"

#include <memory>
#include <optional>
#include <vector>

namespace sc::sim {

/// The simulated field (docs/simulation.md, "The world"): an ODE world with
/// the ball as a dynamic sphere, the robots as kinematic cylinders whose
/// velocity follows their commands within the robots' limits, the goals
/// (posts, side and back walls) and the boundary walls. ODE detects and
/// resolves the contacts; this class adds what ODE does not know: the
/// ball's friction on carpet, the dribbler and the kicker. Single-threaded
/// and seeded: the same calls give the same world, bit for bit.
class PhysicsWorld
{
public:
    enum class Team
    {
        Ours,
        Theirs
    };
    /// A robot that touched the ball (a contact, a catch or a kick).
    struct Touch
    {
        Team team = Team::Ours;
        int id = 0;
        bool operator==(const Touch &) const = default;
    };

    PhysicsWorld(const Field &field, const PhysicsOptions &options, std::uint64_t seed);
    ~PhysicsWorld();
    PhysicsWorld(const PhysicsWorld &) = delete;
    PhysicsWorld &operator=(const PhysicsWorld &) = delete;

    /// Adds a robot standing at @p position (mm) facing @p heading (rad).
    void addRobot(Team team, int id, const Eigen::Vector2d &position, double heading);
    /// Puts the ball at @p position rolling at @p velocity (mm, mm/s).
    void setBall(const Eigen::Vector2d &position, const Eigen::Vector2d &velocity = {0, 0});
    /// Puts the ball at the dribbler of robot @p index of @p team, held.
    void giveBall(Team team, int index);
    /// What robot @p index of @p team does from now on.
    void setCommand(Team team, int index, const RobotCommand &command);

    /// Advances the world by one physics step (PhysicsOptions::step).
    void step();
    double time() const { return mTime; }
    const PhysicsOptions &options() const { return mOptions; }
    const Field &field() const { return mField; }

    /// The world as the controllers and the vision see it.
    WorldView view() const;
    /// The robots that touched the ball since the last call, in order.
    std::vector<Touch> takeTouches();
    /// The robot holding the ball at its dribbler, if any.
    std::optional<Touch> holder() const;

private:
    struct Body;
    void addWalls();
    void addBox(const Eigen::Vector2d &centre, const Eigen::Vector2d &size, bool net = false);
    void driveRobot(Body &robot);
    void driveHeldBall();
    /// Collisions per step: more while a fast ball is near what it may hit.
    int substeps() const;
    void afterStep();
    void applyFriction();
    void catchOrKick();
    bool atDribbler(const Body &robot, const Eigen::Vector2d &ball, double slack) const;
    Eigen::Vector2d dribblerPoint(const Body &robot) const;
    void kick(Body &robot, double speed);
    void noteTouch(const Body &robot);
    friend struct Contacts;
    double gaussian();
    /// Index into mRobots of robot @p index of @p team, -1 if none.
    int indexOf(Team team, int index) const;

    Field mField;
    PhysicsOptions mOptions;
    Rng mRng;
    double mTime = 0;
    struct Ode;
    std::unique_ptr<Ode> mOde;
    std::vector<std::unique_ptr<Body>> mRobots; ///< ours first as added, then theirs
    int mHeldBy = -1;                           ///< index into mRobots, -1: free ball
    double mRollingFrom = 0;                    ///< mm/s: the ball rolls below this speed
    std::vector<Touch> mTouches;
};

} // namespace sc::sim
