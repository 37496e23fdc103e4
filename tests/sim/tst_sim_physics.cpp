// SPDX-License-Identifier: GPL-3.0-or-later
// The physics world on its own: the robots' and the ball's limits, a free
// ball slowing like on carpet, the dribbler and the kicker, the walls, and
// the same world from the same seed.
#include "sim/physics/ballmodel.h"
#include "sim/physics/physicsworld.h"

#include <QTest>

using namespace sc;
using namespace sc::sim;

namespace {

using Team = PhysicsWorld::Team;

/// Runs @p world for @p seconds, calling @p each after every step.
template <typename F> void run(PhysicsWorld &world, double seconds, F each)
{
    const int steps = int(std::lround(seconds / world.options().step));
    for (int i = 0; i < steps; ++i) {
        world.step();
        each(world.view());
    }
}

void run(PhysicsWorld &world, double seconds)
{
    run(world, seconds, [](const WorldView &) {});
}

} // namespace

class TestSimPhysics : public QObject
{
    Q_OBJECT

private slots:
    void robotKeepsItsLimits()
    {
        PhysicsWorld world(Field{}, PhysicsOptions{}, 0);
        world.addRobot(Team::Ours, 1, {-2000, 0}, 0);
        RobotCommand c;
        c.velocity = {10000, 0};
        world.setCommand(Team::Ours, 0, c);
        double before = 0, maxSpeed = 0, maxAcceleration = 0;
        run(world, 2.0, [&](const WorldView &v) {
            const double speed = v.ours[0].velocity.norm();
            maxSpeed = std::max(maxSpeed, speed);
            maxAcceleration = std::max(maxAcceleration, (speed - before) / world.options().step);
            before = speed;
        });
        QVERIFY2(maxSpeed <= 3000 + 1e-6, qPrintable(QString::number(maxSpeed)));
        QVERIFY(maxSpeed > 2999);
        QVERIFY2(maxAcceleration <= 3000 + 1e-6, qPrintable(QString::number(maxAcceleration)));
        // It went where its velocity says: 1.5 m accelerating, then 1 s at full speed.
        const double x = world.view().ours[0].position.x();
        QVERIFY2(std::abs(x - (-2000 + 1500 + 3000)) < 20, qPrintable(QString::number(x)));
    }

    void freeBallSlowsDown()
    {
        PhysicsWorld world(Field{}, PhysicsOptions{}, 0);
        world.setBall({-3000, 0}, {3000, 0});
        run(world, 0.5);
        const double sliding = world.view().ballVelocity.norm();
        // Sliding at 3 m/s^2 to 5/7 of the speed (0.29 s), then rolling at 0.4 m/s^2.
        QVERIFY2(std::abs(sliding - (3000 * 5.0 / 7 - 0.214 * 400)) < 20,
                 qPrintable(QString::number(sliding)));
        run(world, 1.0);
        const double rolled = world.view().ballVelocity.norm();
        QVERIFY2(std::abs(sliding - rolled - 400) < 20, qPrintable(QString::number(rolled)));
        run(world, 10.0);
        QCOMPARE(world.view().ballVelocity.norm(), 0.0);
        // BallModel says the distance the world ran (within the steps' 1 %).
        const BallModel model{PhysicsOptions{}};
        const double ran = world.view().ball.x() + 3000;
        QVERIFY2(std::abs(ran - model.distance(3000, 0)) < 0.01 * ran,
                 qPrintable(QString::number(ran)));
    }

    void noBallAboveTheLimit()
    {
        PhysicsWorld world(Field{}, PhysicsOptions{}, 0);
        world.setBall({0, 0}, {12000, 3000});
        double fastest = 0;
        run(world, 3.0,
            [&](const WorldView &v) { fastest = std::max(fastest, v.ballVelocity.norm()); });
        QVERIFY2(fastest <= 6500 + 1e-6, qPrintable(QString::number(fastest)));
    }

    void wallsKeepTheBall()
    {
        PhysicsWorld world(Field{}, PhysicsOptions{}, 0);
        world.setBall({0, 1000}, {0, 6000});
        double highest = 0;
        run(world, 2.0, [&](const WorldView &v) { highest = std::max(highest, v.ball.y()); });
        QVERIFY2(highest < 3000 + 300 + 1, qPrintable(QString::number(highest)));
        QVERIFY(world.view().ballVelocity.y() < 0); // bounced back
    }

    void ballIntoTheGoalStaysInIt()
    {
        PhysicsWorld world(Field{}, PhysicsOptions{}, 0);
        world.setBall({4000, 0}, {6000, 0});
        run(world, 2.0);
        const Eigen::Vector2d ball = world.view().ball;
        QVERIFY2(ball.x() > 4500 && ball.x() < 4500 + 180 && std::abs(ball.y()) < 500,
                 qPrintable(QStringLiteral("%1 %2").arg(ball.x()).arg(ball.y())));
    }

    void dribblerHoldsAndKickerKicks()
    {
        PhysicsWorld world(Field{}, PhysicsOptions{}, 0);
        world.addRobot(Team::Ours, 3, {0, 0}, 0);
        world.giveBall(Team::Ours, 0);
        RobotCommand c;
        c.dribble = true;
        c.velocity = {0, 800};
        c.angularVelocity = 1;
        world.setCommand(Team::Ours, 0, c);
        run(world, 1.0);
        QVERIFY(world.holder().has_value());
        const WorldView v = world.view();
        QVERIFY((v.ball - v.ours[0].position).norm() < 110);
        c = {};
        c.kickSpeed = 5000;
        world.setCommand(Team::Ours, 0, c);
        world.step();
        QVERIFY(!world.holder());
        const WorldView kicked = world.view();
        const double along = kicked.ballVelocity.dot(
            Eigen::Vector2d(std::cos(kicked.ours[0].heading), std::sin(kicked.ours[0].heading)));
        QVERIFY2(std::abs(along - 5000) < 500, qPrintable(QString::number(along)));
        const auto touches = world.takeTouches();
        QVERIFY(!touches.empty());
        QCOMPARE(touches.back().id, 3);
    }

    void robotTrapsARollingBall()
    {
        PhysicsWorld world(Field{}, PhysicsOptions{}, 0);
        world.addRobot(Team::Theirs, 7, {1000, 0}, M_PI);
        RobotCommand c;
        c.dribble = true;
        world.setCommand(Team::Theirs, 0, c);
        world.setBall({-1000, 0}, {3000, 0});
        run(world, 2.0);
        QVERIFY(world.holder() == (PhysicsWorld::Touch{Team::Theirs, 7}));
        QCOMPARE(world.takeTouches().front().id, 7);
    }

    void ballBouncesOffARobot()
    {
        PhysicsWorld world(Field{}, PhysicsOptions{}, 0);
        world.addRobot(Team::Theirs, 4, {1000, 0}, 0); // facing away: no dribbler
        world.setBall({0, 0}, {3000, 0});
        run(world, 1.0);
        QVERIFY(world.view().ballVelocity.x() < 0);
        QCOMPARE(world.takeTouches(), (std::vector<PhysicsWorld::Touch>{{Team::Theirs, 4}}));
    }

    void wallOfRobotsStopsAShot()
    {
        // Robots 20 mm apart: no gap a ball at full speed gets through.
        PhysicsWorld world(Field{}, PhysicsOptions{}, 0);
        for (double y = -500; y <= 500; y += 200)
            world.addRobot(Team::Theirs, int(y / 100 + 10), {3300, y}, 0);
        for (double y : {0.0, 100.0, 186.0, -250.0}) {
            world.setBall({2300, 0}, Eigen::Vector2d(1000, y).normalized() * 6500);
            // It may go round the wall's end, never through it.
            double before = 2300;
            bool through = false;
            run(world, 1.0, [&](const WorldView &v) {
                through =
                    through || (before < 3300 && v.ball.x() >= 3300 && std::abs(v.ball.y()) < 590);
                before = v.ball.x();
            });
            QVERIFY2(!through, qPrintable(QString::number(y)));
        }
    }

    void kickSpeedReachesTheReceiver()
    {
        const BallModel model{PhysicsOptions{}};
        for (double d : {1000.0, 3000.0, 5000.0}) {
            const double v0 = model.kickSpeedFor(d, 1500);
            QVERIFY(v0 <= 6500);
            QVERIFY2(std::abs(model.distance(v0, 1500) - d) < 1, qPrintable(QString::number(d)));
            QVERIFY(model.timeFor(v0, d) > 0);
        }
    }

    void sameSeedSameWorld()
    {
        const auto play = [](std::uint64_t seed) {
            PhysicsWorld world(Field{}, PhysicsOptions{}, seed);
            world.addRobot(Team::Ours, 1, {0, 0}, 0.3);
            world.addRobot(Team::Theirs, 2, {1500, 400}, 0);
            world.giveBall(Team::Ours, 0);
            RobotCommand c;
            c.kickSpeed = 4000;
            world.setCommand(Team::Ours, 0, c);
            run(world, 3.0);
            return world.view();
        };
        const WorldView a = play(5), b = play(5), c = play(6);
        QCOMPARE(a.ball.x(), b.ball.x());
        QCOMPARE(a.ball.y(), b.ball.y());
        QVERIFY(a.ball != c.ball); // the kick's noise comes from the seed
    }
};

QTEST_GUILESS_MAIN(TestSimPhysics)
#include "tst_sim_physics.moc"
