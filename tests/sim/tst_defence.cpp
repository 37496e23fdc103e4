// SPDX-License-Identifier: GPL-3.0-or-later
#include "defencescene.h"

#include "engine/model/opponentprofile.h"
#include "sim/defence/defence.h"

#include <QTest>

#include <cmath>

using namespace sc;
using namespace sc::sim;
using Role = OpponentProfile::Role;

namespace {

/// A profile whose defence gives robot @p id @p behaviour, the rest standing.
OpponentProfile oneRobot(int id, const OpponentProfile::Behaviour &behaviour)
{
    OpponentProfile profile;
    profile.defence = OpponentProfile::Defence{{{id, behaviour}}, {}, std::nullopt};
    return profile;
}

/// A behaviour of @p role with the given numbers, the others by default.
OpponentProfile::Behaviour make(Role role, std::optional<double> speed = {},
                                std::optional<double> reaction = {},
                                std::optional<double> distance = {})
{
    OpponentProfile::Behaviour b;
    b.role = role;
    b.speed = speed;
    b.reaction = reaction;
    b.distance = distance;
    return b;
}

/// Distance of @p p from the line through @p a and @p b.
double offLine(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
{
    const Eigen::Vector2d d = (b - a).normalized();
    const Eigen::Vector2d r = p - a;
    return std::abs(r.x() * d.y() - r.y() * d.x());
}

} // namespace

class TestDefence : public QObject
{
    Q_OBJECT

private slots:
    void defaultKeeperIsNearestInsidePenaltyArea();
    void defaultWithoutAnyoneInsideHasNoKeeper();
    void keeperStaysBetweenBallAndGoal();
    void keeperReachesAShotsLine();
    void keeperIgnoresAShotWide();
    void standDoesNotMove();
    void speedLimitRespected();
    void reactionDelaysTheResponse();
    void markerEndsGoalSideOfItsAttacker();
    void markRulePicksTheUnmarkedNearestGoal();
    void zoneStepsIntoAPassLineThroughIt();
    void zoneIgnoresAPassLineOutsideIt();
    void presserClosesAndStopsShort();
    void defendersKeepApart();
};

void TestDefence::defaultKeeperIsNearestInsidePenaltyArea()
{
    DefenceScene s;
    // 3 is nearest the goal but behind the goal line, 4 beside the area.
    s.view.theirs = {DefenceScene::body(2, 3800, 0), DefenceScene::body(1, 4000, 300),
                     DefenceScene::body(3, 4600, 100), DefenceScene::body(4, 4300, 1100)};
    Defence defence(s.field, nullptr, s.view);
    QCOMPARE(defence.behaviourOf(1).role, Role::Keeper);
    QCOMPARE(defence.behaviourOf(2).role, Role::Stand);
    QCOMPARE(defence.behaviourOf(3).role, Role::Stand);
    QCOMPARE(defence.behaviourOf(4).role, Role::Stand);
    // A profile without <defence> plays the same.
    const OpponentProfile rulesOnly{QStringLiteral("r"), {}, std::nullopt};
    Defence again(s.field, &rulesOnly, s.view);
    QCOMPARE(again.behaviourOf(1).role, Role::Keeper);
    QCOMPARE(again.behaviourOf(2).role, Role::Stand);
}

void TestDefence::defaultWithoutAnyoneInsideHasNoKeeper()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(1, 3000, 0), DefenceScene::body(2, 0, 0)};
    Defence defence(s.field, nullptr, s.view);
    QCOMPARE(defence.behaviourOf(1).role, Role::Stand);
    QCOMPARE(defence.behaviourOf(2).role, Role::Stand);
}

void TestDefence::keeperStaysBetweenBallAndGoal()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(1, 3800, -600)};
    s.view.ball = {0, 2000};
    Defence defence(s.field, nullptr, s.view);
    const Eigen::Vector2d goal = s.field.opponentGoal();
    for (const Eigen::Vector2d &ball :
         {Eigen::Vector2d(0, 2000), Eigen::Vector2d(3000, -3000), Eigen::Vector2d(-2000, 500)}) {
        s.view.ball = ball;
        s.run(defence, 3);
        const Eigen::Vector2d k = s.theirs(1).position;
        QVERIFY2(std::abs(k.x() - 4400) < 10, qPrintable(QString::number(k.x())));
        QVERIFY2(offLine(k, ball, goal) < 10, qPrintable(QString::number(k.y())));
        QVERIFY(k.x() > ball.x()); // between, not behind the ball
    }
    // Ball beside the keeper's line: clamped to the mouth, a radius off the post.
    s.view.ball = {4450, 2500};
    s.run(defence, 3);
    QVERIFY(std::abs(s.theirs(1).position.y() - 410) < 10);
}

void TestDefence::keeperReachesAShotsLine()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(1, 4400, 0)};
    s.view.ball = {2000, 1500};
    Defence defence(s.field, nullptr, s.view);
    s.run(defence, 2);
    QVERIFY(s.theirs(1).position.y() > 40); // covering the ball's side
    // A shot at the far post, 5 m/s.
    const Eigen::Vector2d to(4500, -400);
    s.view.ballVelocity = (to - s.view.ball).normalized() * 5000;
    const double crossing = s.view.ball.y() + s.view.ballVelocity.y() * (4400 - s.view.ball.x()) /
                                                  s.view.ballVelocity.x();
    while (s.view.ball.x() < 4400)
        s.run(defence, DefenceScene::kPeriod);
    QVERIFY2(std::abs(s.theirs(1).position.y() - crossing) < 90,
             qPrintable(
                 QStringLiteral("keeper %1, ball %2").arg(s.theirs(1).position.y()).arg(crossing)));
}

void TestDefence::keeperIgnoresAShotWide()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(1, 4400, 0)};
    s.view.ball = {2000, 0};
    Defence defence(s.field, nullptr, s.view);
    s.run(defence, 1);
    // Fast, but 1.5 m wide of the post: the keeper stays between ball and
    // goal, near the centre (a save would take it to the post, y = -410).
    s.view.ballVelocity = (Eigen::Vector2d(4500, -2000) - s.view.ball).normalized() * 5000;
    s.run(defence, 0.4);
    QVERIFY2(s.theirs(1).position.y() > -100,
             qPrintable(QString::number(s.theirs(1).position.y())));
}

void TestDefence::standDoesNotMove()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(1, 1000, 500), DefenceScene::body(2, 2000, -500)};
    s.view.ours = {DefenceScene::body(7, 1100, 500)}; // even with an attacker close by
    s.view.ball = {0, 0};
    s.view.ballVelocity = {2000, 300};
    Defence defence(s.field, nullptr, s.view);
    s.run(defence, 2);
    QCOMPARE(s.theirs(1).position, Eigen::Vector2d(1000, 500));
    QCOMPARE(s.theirs(2).position, Eigen::Vector2d(2000, -500));
    QCOMPARE(s.maxSpeed[1], 0.0);
}

void TestDefence::speedLimitRespected()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(1, 3600, 900)};
    s.view.ball = {0, -2500};
    const OpponentProfile profile = oneRobot(1, make(Role::Keeper, 1500, 0.1));
    Defence defence(s.field, &profile, s.view);
    s.run(defence, 3);
    QVERIFY(s.maxSpeed[1] <= 1500 + 1e-9);
    QVERIFY(s.maxSpeed[1] > 1400); // it did run at its limit
    // The default keeper's limit (2000 mm/s) when the file gives none.
    DefenceScene d;
    d.view.theirs = {DefenceScene::body(1, 3600, 900)};
    d.view.ball = {0, -2500};
    Defence byDefault(d.field, nullptr, d.view);
    d.run(byDefault, 3);
    QVERIFY(d.maxSpeed[1] <= 2000 + 1e-9);
    QVERIFY(d.maxSpeed[1] > 1900);
}

void TestDefence::reactionDelaysTheResponse()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(1, 4400, 0)};
    s.view.ball = {0, 2000};
    const OpponentProfile profile = oneRobot(1, make(Role::Keeper, std::nullopt, 0.5));
    Defence defence(s.field, &profile, s.view);
    s.run(defence, 3);
    const double settled = s.theirs(1).position.y();
    QVERIFY(settled > 30);
    s.view.ball = {0, -2000}; // the ball jumps to the other side
    s.run(defence, 0.45);
    QVERIFY2(std::abs(s.theirs(1).position.y() - settled) < 1,
             qPrintable(QString::number(s.theirs(1).position.y())));
    s.run(defence, 0.25);
    QVERIFY(s.theirs(1).position.y() < settled - 10);
}

void TestDefence::markerEndsGoalSideOfItsAttacker()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(2, 0, -1500)};
    s.view.ours = {DefenceScene::body(7, 2000, 1000), DefenceScene::body(8, 1000, -1400)};
    s.view.ours[0].velocity = {0, -800};
    OpponentProfile::Behaviour mark = make(Role::Mark);
    mark.target = 7;
    const OpponentProfile profile = oneRobot(2, mark);
    Defence defence(s.field, &profile, s.view);
    s.run(defence, 2); // the attacker runs across
    s.ours(7).velocity = {0, 0};
    s.run(defence, 2);
    const Eigen::Vector2d a = s.ours(7).position;
    const Eigen::Vector2d m = s.theirs(2).position;
    QVERIFY2(std::abs((m - a).norm() - 300) < 15, qPrintable(QString::number((m - a).norm())));
    QVERIFY(offLine(m, a, s.field.opponentGoal()) < 15);
    QVERIFY(m.x() > a.x()); // goal side
}

void TestDefence::markRulePicksTheUnmarkedNearestGoal()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(1, 2500, -500), DefenceScene::body(2, 500, 1500),
                     DefenceScene::body(3, 0, 0)};
    s.view.ours = {DefenceScene::body(7, 3000, 500), DefenceScene::body(8, 1000, -1000),
                   DefenceScene::body(9, -2000, 0)};
    OpponentProfile profile;
    profile.defence = OpponentProfile::Defence{{}, {{make(Role::Mark), 2}}, std::nullopt};
    Defence defence(s.field, &profile, s.view);
    // 7 is nearest the goal and 1 nearest to it; then 8, and 3 nearest to it.
    QCOMPARE(defence.behaviourOf(1).role, Role::Mark);
    QCOMPARE(defence.behaviourOf(1).target, std::optional<int>(7));
    QCOMPARE(defence.behaviourOf(3).role, Role::Mark);
    QCOMPARE(defence.behaviourOf(3).target, std::optional<int>(8));
    QCOMPARE(defence.behaviourOf(2).role, Role::Stand);
    s.run(defence, 3);
    QVERIFY(s.theirs(3).position.x() > s.ours(8).position.x());
    QVERIFY(std::abs((s.theirs(3).position - s.ours(8).position).norm() - 300) < 15);
}

/// Regions 37 and 47: x 900..1800, y -750..750; home (1350, 0).
static OpponentProfile zoneProfile()
{
    OpponentProfile::Behaviour zone = make(Role::Zone);
    zone.regions = RegionSet::parse(u"37 47");
    return oneRobot(1, zone);
}

void TestDefence::zoneStepsIntoAPassLineThroughIt()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(1, 1350, 0)};
    s.view.ball = {1700, 2500};
    const OpponentProfile profile = zoneProfile();
    Defence defence(s.field, &profile, s.view);
    s.run(defence, 1);
    QVERIFY((s.theirs(1).position - Eigen::Vector2d(1350, 0)).norm() < 6);
    s.view.ballVelocity = {0, -3000}; // a pass down x = 1700, through the zone
    while (s.view.ball.y() > 0)
        s.run(defence, DefenceScene::kPeriod);
    QVERIFY2(std::abs(s.theirs(1).position.x() - 1700) < 50,
             qPrintable(QString::number(s.theirs(1).position.x())));
}

void TestDefence::zoneIgnoresAPassLineOutsideIt()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(1, 1350, 0)};
    s.view.ball = {2500, 2500};
    const OpponentProfile profile = zoneProfile();
    Defence defence(s.field, &profile, s.view);
    s.view.ballVelocity = {0, -3000}; // down x = 2500, the next column
    s.run(defence, 1.5);
    QVERIFY((s.theirs(1).position - Eigen::Vector2d(1350, 0)).norm() < 6);
}

void TestDefence::presserClosesAndStopsShort()
{
    DefenceScene s;
    s.view.theirs = {DefenceScene::body(1, 2500, 1500)};
    s.view.ours = {DefenceScene::body(7, 0, 0), DefenceScene::body(8, 1500, 1500)};
    s.view.ball = {90, 0};
    const OpponentProfile profile = oneRobot(1, make(Role::Press));
    Defence defence(s.field, &profile, s.view);
    double closest = 1e9;
    for (int i = 0; i < 180; ++i) {
        s.run(defence, DefenceScene::kPeriod);
        closest = std::min(closest, (s.theirs(1).position - s.ours(7).position).norm());
    }
    const double d = (s.theirs(1).position - s.ours(7).position).norm();
    QVERIFY2(std::abs(d - 380) < 15, qPrintable(QString::number(d)));
    QVERIFY(closest > 360); // it never ran into the carrier
    QVERIFY(s.maxSpeed[1] <= 3000 + 1e-9);
    // Fast, but braking for robot 8 beside its way (sim/defence/steering.h).
    QVERIFY2(s.maxSpeed[1] > 2000, qPrintable(QString::number(s.maxSpeed[1])));
}

void TestDefence::defendersKeepApart()
{
    DefenceScene s;
    // Three pressers from nearly the same spot at one carrier, and a marker
    // whose place is where a presser wants to be.
    s.view.theirs = {DefenceScene::body(1, 1500, 100), DefenceScene::body(2, 1500, -100),
                     DefenceScene::body(3, 1700, 0), DefenceScene::body(4, -1000, 0)};
    s.view.ours = {DefenceScene::body(7, 0, 0), DefenceScene::body(8, -400, 0)};
    s.view.ball = {90, 0};
    OpponentProfile profile;
    OpponentProfile::Behaviour mark = make(Role::Mark, std::nullopt, std::nullopt, 250);
    mark.target = 8;
    profile.defence = OpponentProfile::Defence{{{4, mark}}, {{make(Role::Press), 3}}, std::nullopt};
    Defence defence(s.field, &profile, s.view);
    QCOMPARE(defence.behaviourOf(3).role, Role::Press);
    s.run(defence, 4);
    QVERIFY2(s.minDefenderDistance >= 180, qPrintable(QString::number(s.minDefenderDistance)));
    // They did close in: each within 600 mm of the carrier.
    for (int id : {1, 2, 3})
        QVERIFY((s.theirs(id).position - s.ours(7).position).norm() < 600);
}

QTEST_GUILESS_MAIN(TestDefence)
#include "tst_defence.moc"
