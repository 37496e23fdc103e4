// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/physics/physicsworld.h"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sc::sim {

namespace {

constexpr double kM = 1e-3; // mm -> m: ODE works in SI units
constexpr int kMaxContacts = 4;
/// The user data of the goals' walls (nets: they take the ball's speed);
/// boundary walls have none, robots their Body.
char kNet;

Eigen::Vector2d direction(double heading)
{
    return {std::cos(heading), std::sin(heading)};
}

/// ODE's global state, made once for every world of the process, and its
/// per-thread data (collision caches) once in every thread that builds a
/// world: the Strategist plays episodes in its GUI thread and in workers.
void initOde()
{
    static const bool done = [] {
        dInitODE2(0);
        return true;
    }();
    (void)done;
    // The flags by name: dAllocateMaskAll is ~0 in a signed enum, which
    // becomes the unsigned parameter only by a wrapping conversion.
    thread_local const bool threadDone =
        dAllocateODEDataForThread(dAllocateFlagBasicData | dAllocateFlagCollisionData) != 0;
    (void)threadDone;
}

} // namespace

struct PhysicsWorld::Ode
{
    dWorldID world = nullptr;
    dSpaceID space = nullptr; ///< a simple space: collides in insertion order, deterministic
    dJointGroupID contacts = nullptr;
    dBodyID ball = nullptr;
    dGeomID ballGeom = nullptr;
    ~Ode()
    {
        dJointGroupDestroy(contacts);
        dSpaceDestroy(space);
        dWorldDestroy(world);
    }
};

struct PhysicsWorld::Body
{
    Team team = Team::Ours;
    int id = 0;
    dBodyID body = nullptr;
    dGeomID geom = nullptr;
    RobotCommand command;
    Eigen::Vector2d velocity{0, 0}; ///< mm/s, after the limits
    double heading = 0;
    double angularVelocity = 0;
    double catchesFrom = 0; ///< s: no catch before (a kick just left)

    Eigen::Vector2d position() const
    {
        const dReal *p = dBodyGetPosition(body);
        return {p[0] / kM, p[1] / kM};
    }
};

/// The collision callback's view of the world it collides.
struct Contacts
{
    PhysicsWorld *world;
    bool touched = false;

    static void near(void *data, dGeomID a, dGeomID b)
    {
        auto *self = static_cast<Contacts *>(data);
        PhysicsWorld &w = *self->world;
        // Only the ball collides (dSpaceCollide2 with its geom): the other is a
        // robot or a wall. The held ball does not collide with its holder.
        dGeomID other = a == w.mOde->ballGeom ? b : a;
        void *user = dGeomGetData(other);
        const bool net = user == &kNet;
        auto *robot = net ? nullptr : static_cast<PhysicsWorld::Body *>(user);
        if (robot && w.mHeldBy >= 0 && w.mRobots[std::size_t(w.mHeldBy)].get() == robot)
            return;
        dContact contact[kMaxContacts];
        const int n = dCollide(a, b, kMaxContacts, &contact[0].geom, sizeof(dContact));
        for (int i = 0; i < n; ++i) {
            contact[i].surface.mode = dContactBounce;
            contact[i].surface.mu = 0; // the ball's spin is not simulated
            contact[i].surface.bounce = net ? 0 : w.mOptions.ballBounce;
            contact[i].surface.bounce_vel = 0.01;
            dJointID j = dJointCreateContact(w.mOde->world, w.mOde->contacts, &contact[i]);
            dJointAttach(j, dGeomGetBody(contact[i].geom.g1), dGeomGetBody(contact[i].geom.g2));
        }
        if (n > 0) {
            self->touched = true;
            if (robot)
                w.noteTouch(*robot);
        }
    }
};

PhysicsWorld::PhysicsWorld(const Field &field, const PhysicsOptions &options, std::uint64_t seed)
    : mField(field), mOptions(options), mRng(seed), mOde(std::make_unique<Ode>())
{
    initOde();
    dRandSetSeed(0); // quickstep's only randomness, the same for every world
    mOde->world = dWorldCreate();
    dWorldSetGravity(mOde->world, 0, 0, 0); // the ball stays on the carpet (plane-2D joint)
    mOde->space = dSimpleSpaceCreate(nullptr);
    mOde->contacts = dJointGroupCreate(0);
    mOde->ball = dBodyCreate(mOde->world);
    dMass mass;
    dMassSetSphereTotal(&mass, options.ballMass, options.ballRadius * kM);
    dBodySetMass(mOde->ball, &mass);
    mOde->ballGeom = dCreateSphere(mOde->space, options.ballRadius * kM);
    dGeomSetBody(mOde->ballGeom, mOde->ball);
    dBodySetPosition(mOde->ball, 0, 0, options.ballRadius * kM);
    dJointID plane = dJointCreatePlane2D(mOde->world, nullptr);
    dJointAttach(plane, mOde->ball, nullptr);
    addWalls();
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::addBox(const Eigen::Vector2d &centre, const Eigen::Vector2d &size, bool net)
{
    const double height = 2 * mOptions.robotHeight * kM;
    dGeomID box = dCreateBox(mOde->space, size.x() * kM, size.y() * kM, height);
    dGeomSetPosition(box, centre.x() * kM, centre.y() * kM, height / 2);
    dGeomSetData(box, net ? &kNet : nullptr);
}

void PhysicsWorld::addWalls()
{
    const double t = mOptions.wallThickness, halfL = mField.length / 2, halfW = mField.width / 2;
    const double b = mOptions.boundaryWidth;
    // The boundary walls, outside the boundary strip.
    const double outerL = halfL + b + t / 2, outerW = halfW + b + t / 2;
    addBox({0, outerW}, {2 * outerL + t, t});
    addBox({0, -outerW}, {2 * outerL + t, t});
    addBox({outerL, 0}, {t, 2 * outerW + t});
    addBox({-outerL, 0}, {t, 2 * outerW + t});
    // Each goal: two side walls (their ends at the goal line are the posts) and a back wall.
    const double depth = mField.goalDepth, halfGoal = mField.goalWidth / 2;
    for (const double side : {1.0, -1.0}) {
        const double x = side * (halfL + depth / 2);
        addBox({x, halfGoal + t / 2}, {depth, t}, true);
        addBox({x, -halfGoal - t / 2}, {depth, t}, true);
        addBox({side * (halfL + depth + t / 2), 0}, {t, mField.goalWidth + 2 * t}, true);
    }
}

void PhysicsWorld::addRobot(Team team, int id, const Eigen::Vector2d &position, double heading)
{
    auto robot = std::make_unique<Body>();
    robot->team = team;
    robot->id = id;
    robot->heading = heading;
    robot->body = dBodyCreate(mOde->world);
    dBodySetKinematic(robot->body);
    dBodySetPosition(robot->body, position.x() * kM, position.y() * kM,
                     mOptions.robotHeight / 2 * kM);
    robot->geom =
        dCreateCylinder(mOde->space, mOptions.robotRadius * kM, mOptions.robotHeight * kM);
    dGeomSetBody(robot->geom, robot->body);
    dGeomSetData(robot->geom, robot.get());
    // Ours first, then theirs, each in the order added: view() lists them so.
    const auto at = std::find_if(mRobots.begin(), mRobots.end(), [team](const auto &r) {
        return team == Team::Ours && r->team == Team::Theirs;
    });
    const bool shifts = mHeldBy >= 0 && at - mRobots.begin() <= mHeldBy;
    mRobots.insert(at, std::move(robot));
    if (shifts)
        ++mHeldBy;
}

void PhysicsWorld::setBall(const Eigen::Vector2d &position, const Eigen::Vector2d &velocity)
{
    dBodySetPosition(mOde->ball, position.x() * kM, position.y() * kM, mOptions.ballRadius * kM);
    dBodySetLinearVel(mOde->ball, velocity.x() * kM, velocity.y() * kM, 0);
    dBodySetAngularVel(mOde->ball, 0, 0, 0);
    mHeldBy = -1;
    mRollingFrom = 5.0 / 7.0 * velocity.norm();
}

int PhysicsWorld::indexOf(Team team, int index) const
{
    int seen = 0;
    for (std::size_t i = 0; i < mRobots.size(); ++i)
        if (mRobots[i]->team == team && seen++ == index)
            return int(i);
    return -1;
}

void PhysicsWorld::giveBall(Team team, int index)
{
    const int i = indexOf(team, index);
    if (i < 0)
        return;
    setBall(dribblerPoint(*mRobots[std::size_t(i)]));
    mHeldBy = i;
}

void PhysicsWorld::setCommand(Team team, int index, const RobotCommand &command)
{
    if (const int i = indexOf(team, index); i >= 0)
        mRobots[std::size_t(i)]->command = command;
}

Eigen::Vector2d PhysicsWorld::dribblerPoint(const Body &robot) const
{
    return robot.position() +
           (mOptions.dribblerDistance + mOptions.ballRadius) * direction(robot.heading);
}

bool PhysicsWorld::atDribbler(const Body &robot, const Eigen::Vector2d &ball, double slack) const
{
    // Far from the robot, it is far from its dribbler: no trigonometry.
    const double reach = mOptions.dribblerDistance + mOptions.ballRadius + slack;
    if ((ball - robot.position()).squaredNorm() > reach * reach)
        return false;
    return (ball - dribblerPoint(robot)).norm() <= slack;
}

void PhysicsWorld::noteTouch(const Body &robot)
{
    const Touch t{robot.team, robot.id};
    if (mTouches.empty() || !(mTouches.back() == t))
        mTouches.push_back(t);
}

double PhysicsWorld::gaussian()
{
    // Box-Muller on the project's Rng: the same numbers on every platform.
    const double u = std::max(mRng.uniform(), 1e-300), v = mRng.uniform();
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
}

void PhysicsWorld::driveRobot(Body &robot)
{
    // The robot's limits: the velocity changes by at most maxAcceleration
    // per second towards the one commanded, which is capped at maxSpeed.
    Eigen::Vector2d wanted = robot.command.velocity;
    if (wanted.norm() > mOptions.maxSpeed)
        wanted *= mOptions.maxSpeed / wanted.norm();
    Eigen::Vector2d change = wanted - robot.velocity;
    const double maxChange = mOptions.maxAcceleration * mOptions.step;
    if (change.norm() > maxChange)
        change *= maxChange / change.norm();
    robot.velocity += change;
    robot.angularVelocity = std::clamp(robot.command.angularVelocity, -mOptions.maxAngularSpeed,
                                       mOptions.maxAngularSpeed);
    dBodySetLinearVel(robot.body, robot.velocity.x() * kM, robot.velocity.y() * kM, 0);
}

void PhysicsWorld::driveHeldBall()
{
    // The dribbler pulls the ball to where its point will be after the step.
    const Body &robot = *mRobots[std::size_t(mHeldBy)];
    const double dt = mOptions.step;
    const Eigen::Vector2d next = robot.position() + robot.velocity * dt +
                                 (mOptions.dribblerDistance + mOptions.ballRadius) *
                                     direction(robot.heading + robot.angularVelocity * dt);
    const dReal *p = dBodyGetPosition(mOde->ball);
    const Eigen::Vector2d v = (next - Eigen::Vector2d(p[0] / kM, p[1] / kM)) / dt;
    dBodySetLinearVel(mOde->ball, v.x() * kM, v.y() * kM, 0);
}

void PhysicsWorld::step()
{
    for (auto &robot : mRobots)
        driveRobot(*robot);
    if (mHeldBy >= 0)
        driveHeldBall();
    // A fast ball would sink deeper than its radius into a robot in one
    // step, and ODE would push it out on the far side: the step is split so
    // that the ball moves at most half its radius between collisions.
    const int parts = substeps();
    Contacts contacts{this};
    for (int i = 0; i < parts; ++i) {
        dSpaceCollide2(mOde->ballGeom, reinterpret_cast<dGeomID>(mOde->space), &contacts,
                       &Contacts::near);
        dWorldQuickStep(mOde->world, mOptions.step / parts);
        dJointGroupEmpty(mOde->contacts);
    }
    for (auto &robot : mRobots) {
        robot->heading += robot->angularVelocity * mOptions.step;
        if (std::abs(robot->heading) > std::numbers::pi)
            robot->heading = std::remainder(robot->heading, 2 * std::numbers::pi);
    }
    mTime += mOptions.step;
    if (contacts.touched) // a bounce: the ball slides again
        mRollingFrom =
            5.0 / 7.0 *
            Eigen::Vector2d(dBodyGetLinearVel(mOde->ball)[0], dBodyGetLinearVel(mOde->ball)[1])
                .norm() /
            kM;
    afterStep();
}

int PhysicsWorld::substeps() const
{
    const dReal *p = dBodyGetPosition(mOde->ball);
    const dReal *v = dBodyGetLinearVel(mOde->ball);
    const double travel = std::hypot(v[0], v[1]) / kM * mOptions.step;
    const int parts = std::clamp(int(std::ceil(travel / (mOptions.ballRadius / 2))), 1, 16);
    if (parts == 1)
        return 1;
    // Only near something it could hit: a robot, or the lines where the
    // goals and walls begin.
    const Eigen::Vector2d ball(p[0] / kM, p[1] / kM);
    const double reach = travel + mOptions.ballRadius + mOptions.robotRadius + 50;
    for (const auto &robot : mRobots)
        if ((robot->position() - ball).squaredNorm() < reach * reach)
            return parts;
    const double clear = travel + mOptions.ballRadius + mOptions.wallThickness + 50;
    const bool inside = std::abs(ball.x()) < mField.length / 2 - clear &&
                        std::abs(ball.y()) < mField.width / 2 + mOptions.boundaryWidth - clear;
    return inside ? 1 : parts;
}

void PhysicsWorld::afterStep()
{
    if (mHeldBy < 0)
        applyFriction();
    catchOrKick();
    // No ball is ever faster than the league allows.
    const dReal *v = dBodyGetLinearVel(mOde->ball);
    const Eigen::Vector2d velocity(v[0] / kM, v[1] / kM);
    if (velocity.norm() > mOptions.maxBallSpeed) {
        const Eigen::Vector2d capped = velocity * (mOptions.maxBallSpeed / velocity.norm());
        dBodySetLinearVel(mOde->ball, capped.x() * kM, capped.y() * kM, 0);
    }
}

void PhysicsWorld::applyFriction()
{
    const dReal *v = dBodyGetLinearVel(mOde->ball);
    const Eigen::Vector2d velocity(v[0] / kM, v[1] / kM);
    const double speed = velocity.norm();
    if (speed <= 0)
        return;
    const double deceleration =
        speed > mRollingFrom ? mOptions.slidingDeceleration : mOptions.rollingDeceleration;
    const double slower = std::max(0.0, speed - deceleration * mOptions.step);
    const Eigen::Vector2d after = velocity * (slower / speed);
    dBodySetLinearVel(mOde->ball, after.x() * kM, after.y() * kM, 0);
    dBodySetAngularVel(mOde->ball, 0, 0, 0);
}

void PhysicsWorld::kick(Body &robot, double speed)
{
    const double angle = robot.heading + mOptions.kickAngleNoise * gaussian();
    speed = std::min(speed, mOptions.maxKickSpeed) * (1 + mOptions.kickSpeedNoise * gaussian());
    const Eigen::Vector2d v = speed * direction(angle);
    // The ball leaves from the dribbler: no contact with the kicker on the way out.
    const Eigen::Vector2d from = dribblerPoint(robot) + 2 * mOptions.ballRadius * direction(angle);
    dBodySetPosition(mOde->ball, from.x() * kM, from.y() * kM, mOptions.ballRadius * kM);
    dBodySetLinearVel(mOde->ball, v.x() * kM, v.y() * kM, 0);
    mRollingFrom = 5.0 / 7.0 * v.norm();
    mHeldBy = -1;
    robot.catchesFrom = mTime + mOptions.kickCooldown;
    noteTouch(robot);
}

void PhysicsWorld::catchOrKick()
{
    const dReal *p = dBodyGetPosition(mOde->ball);
    const dReal *v = dBodyGetLinearVel(mOde->ball);
    const Eigen::Vector2d ball(p[0] / kM, p[1] / kM), ballVelocity(v[0] / kM, v[1] / kM);
    for (std::size_t i = 0; i < mRobots.size(); ++i) {
        Body &robot = *mRobots[i];
        const bool holds = mHeldBy == int(i);
        const bool near = holds || atDribbler(robot, ball, mOptions.catchDistance);
        if (!near)
            continue;
        if (robot.command.kickSpeed > 0 && mTime >= robot.catchesFrom) {
            kick(robot, robot.command.kickSpeed);
            return;
        }
        if (holds) {
            // The dribbler lets go when switched off or turned too fast.
            if (!robot.command.dribble ||
                std::abs(robot.angularVelocity) > mOptions.holdTurnSpeed) {
                mHeldBy = -1;
                mRollingFrom = 0;
            }
            continue;
        }
        const bool slowEnough = (ballVelocity - robot.velocity).norm() <= mOptions.catchSpeed;
        if (mHeldBy < 0 && robot.command.dribble && mTime >= robot.catchesFrom && slowEnough) {
            mHeldBy = int(i);
            noteTouch(robot);
        }
    }
}

WorldView PhysicsWorld::view() const
{
    WorldView w;
    w.time = mTime;
    const dReal *p = dBodyGetPosition(mOde->ball);
    const dReal *v = dBodyGetLinearVel(mOde->ball);
    w.ball = {p[0] / kM, p[1] / kM};
    w.ballVelocity = {v[0] / kM, v[1] / kM};
    for (const auto &robot : mRobots) {
        BodyState s{robot->id, robot->position(), robot->velocity, robot->heading};
        (robot->team == Team::Ours ? w.ours : w.theirs).push_back(s);
    }
    return w;
}

std::vector<PhysicsWorld::Touch> PhysicsWorld::takeTouches()
{
    std::vector<Touch> out;
    out.swap(mTouches);
    return out;
}

std::optional<PhysicsWorld::Touch> PhysicsWorld::holder() const
{
    if (mHeldBy < 0)
        return std::nullopt;
    const Body &robot = *mRobots[std::size_t(mHeldBy)];
    return Touch{robot.team, robot.id};
}

} // namespace sc::sim
