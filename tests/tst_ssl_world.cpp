// SPDX-License-Identifier: GPL-3.0-or-later
// From vision and referee packets to the Coach's situation: camera merging,
// staleness, geometry, our colour and the 180° turn, bad packets.
#include "ssl/worldmodel.h"
#include "syntheticgame.h"

#include "ssl_vision_wrapper.pb.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace sc;
using namespace sc::ssl;
using loggen::RobotSpot;
using loggen::visionPacket;

namespace {

QByteArray camera(int id, double t, std::vector<RobotSpot> blue, std::vector<Vec2> balls = {},
                  std::vector<float> confidence = {}, std::vector<RobotSpot> yellow = {})
{
    return visionPacket(id, 0, t, balls, confidence, yellow, blue);
}

const Robot *findRobot(const std::vector<Robot> &robots, int id)
{
    for (const Robot &r : robots)
        if (r.id == id)
            return &r;
    return nullptr;
}

} // namespace

class TestSslWorld : public QObject
{
    Q_OBJECT
private slots:
    void oneCameraMakesAFramePerPacket();
    void camerasMergeByConfidence();
    void staleCameraIsDropped();
    void synchronisedCamerasStayInOneFrame();
    void lostRobotsAndBallAreHeldBriefly();
    void clockGoingBackStartsAfresh();
    void geometrySetsTheField();
    void badPackets_data();
    void badPackets();
    void turnedWhenOurGoalIsOnPositiveX_data();
    void turnedWhenOurGoalIsOnPositiveX();
    void robotsSortedById();
};

void TestSslWorld::oneCameraMakesAFramePerPacket()
{
    VisionMerger m;
    QCOMPARE(m.feed(camera(0, 1.0, {{1, Vec2(10, 20)}})), VisionMerger::Result::NewFrame);
    QCOMPARE(m.frame().blue.size(), std::size_t(1));
    QCOMPARE(m.feed(camera(0, 1.016, {{1, Vec2(30, 20)}})), VisionMerger::Result::NewFrame);
    QCOMPARE(m.frame().blue[0].position, Vec2(30, 20));
    QCOMPARE(m.frame().tCapture, 1.016);
}

void TestSslWorld::camerasMergeByConfidence()
{
    VisionMerger m;
    m.feed(camera(0, 1.0, {{3, Vec2(100, 0), 0.5f}}, {Vec2(1, 1)}, {0.3f}));
    m.feed(camera(1, 1.001, {{3, Vec2(105, 0), 0.8f}, {4, Vec2(900, 0), 0.9f}},
                  {Vec2(2, 2), Vec2(3, 3)}, {0.9f, 0.1f}));
    m.feed(camera(0, 1.016, {{3, Vec2(100, 0), 0.5f}}, {Vec2(1, 1)}, {0.3f}));
    QCOMPARE(m.feed(camera(1, 1.017, {{3, Vec2(105, 0), 0.8f}, {4, Vec2(900, 0), 0.9f}},
                           {Vec2(2, 2), Vec2(3, 3)}, {0.9f, 0.1f})),
             VisionMerger::Result::NewFrame); // both cameras reported
    const MergedFrame &f = m.frame();
    QCOMPARE(f.cameras, 2);
    QCOMPARE(f.blue.size(), std::size_t(2)); // robot 3 once
    for (const SeenRobot &r : f.blue)
        if (r.id == 3)
            QCOMPARE(r.position, Vec2(105, 0)); // camera 1 was surer
    QCOMPARE(*f.ball, Vec2(2, 2));              // the most confident of three candidates
}

void TestSslWorld::staleCameraIsDropped()
{
    VisionMerger m;
    m.feed(camera(0, 1.0, {{1, Vec2(0, 0)}}));
    m.feed(camera(1, 1.0, {{2, Vec2(500, 0)}}));
    // Camera 1 goes silent; camera 0 goes on.
    for (double t = 1.1; t < 1.45; t += 0.1)
        m.feed(camera(0, t, {{1, Vec2(0, 0)}}));
    QCOMPARE(m.frame().blue.size(), std::size_t(2)); // 0.4 s: still live
    m.feed(camera(0, 1.6, {{1, Vec2(0, 0)}}));
    QCOMPARE(m.frame().blue.size(), std::size_t(1)); // 0.6 s behind: dropped
    QCOMPARE(m.frame().cameras, 1);
}

void TestSslWorld::synchronisedCamerasStayInOneFrame()
{
    VisionMerger m;
    using R = VisionMerger::Result;
    // Discovery: camera 0 is alone at first.
    QCOMPARE(m.feed(camera(0, 0.0, {{1, Vec2(0, 0)}})), R::NewFrame);
    QCOMPARE(m.feed(camera(1, 0.0, {{2, Vec2(0, 0)}})), R::Nothing);
    // The next capture closes the frame of both cameras before it is taken in.
    QCOMPARE(m.feed(camera(0, 0.016, {{1, Vec2(50, 0)}})), R::NewFrame);
    QCOMPARE(m.frame().cameras, 2);
    QCOMPARE(m.frame().blue.size(), std::size_t(2));
    for (const SeenRobot &r : m.frame().blue)
        QCOMPARE(r.position, Vec2(0, 0)); // nothing of the capture at 0.016
    // From now on a frame is complete with its last camera.
    QCOMPARE(m.feed(camera(1, 0.016, {{2, Vec2(50, 0)}})), R::NewFrame);
    for (const SeenRobot &r : m.frame().blue)
        QCOMPARE(r.position, Vec2(50, 0));
    QCOMPARE(m.feed(camera(0, 0.033, {{1, Vec2(60, 0)}})), R::Nothing);
    QCOMPARE(m.feed(camera(1, 0.033, {{2, Vec2(60, 0)}})), R::NewFrame);
}

void TestSslWorld::lostRobotsAndBallAreHeldBriefly()
{
    VisionMerger m;
    m.feed(camera(0, 1.0, {{1, Vec2(0, 0)}, {2, Vec2(500, 0)}}, {Vec2(90, 0)}, {0.9f}));
    // Robot 2 and the ball are hidden for 0.2 s: kept where they were.
    m.feed(camera(0, 1.2, {{1, Vec2(10, 0)}}));
    QCOMPARE(m.frame().blue.size(), std::size_t(2));
    QCOMPARE(m.frame().blue[1].position, Vec2(500, 0));
    QCOMPARE(*m.frame().ball, Vec2(90, 0));
    // After 0.3 s they are gone.
    m.feed(camera(0, 1.3, {{1, Vec2(20, 0)}}));
    QCOMPARE(m.frame().blue.size(), std::size_t(1));
    QVERIFY(!m.frame().ball);
    // Seen again: back at once.
    m.feed(camera(0, 1.32, {{1, Vec2(20, 0)}, {2, Vec2(600, 0)}}));
    QCOMPARE(m.frame().blue.size(), std::size_t(2));
}

void TestSslWorld::clockGoingBackStartsAfresh()
{
    VisionMerger m;
    m.feed(camera(0, 500.0, {{1, Vec2(0, 0)}, {2, Vec2(500, 0)}}));
    // A simulator restarted: its clock begins again at 0.
    QCOMPARE(m.feed(camera(0, 0.0, {{3, Vec2(0, 0)}})), VisionMerger::Result::NewFrame);
    QCOMPARE(m.frame().blue.size(), std::size_t(1));
    QCOMPARE(m.frame().blue[0].id, 3);
    m.feed(camera(0, 0.016, {{3, Vec2(0, 0)}}));
    QCOMPARE(m.frame().blue.size(), std::size_t(1));
}

void TestSslWorld::geometrySetsTheField()
{
    WorldModel w(TeamColor::Blue);
    Field divisionA;
    divisionA.length = 12000;
    divisionA.width = 9000;
    divisionA.goalWidth = 1800;
    divisionA.defenseDepth = 1800;
    divisionA.defenseWidth = 3600;
    QCOMPARE(w.feedVision(loggen::geometryPacket(divisionA)), WorldModel::Input::Nothing);
    QCOMPARE(w.feedVision(camera(0, 1, {{1, Vec2(5500, 4000)}})), WorldModel::Input::NewFrame);
    QCOMPARE(w.situation().field->length, 12000.0);
    // Regions are relative to the field: the corner of Division A is region 10.
    QCOMPARE(w.situation().field->regionAt(w.situation().own[0].position), 10);
    // Geometry and detection in one packet (grSim does that).
    vision::WrapperPacket p;
    p.ParseFromString(loggen::geometryPacket(Field()).toStdString());
    p.mutable_detection()->set_camera_id(0);
    p.mutable_detection()->set_t_capture(2);
    QCOMPARE(w.feedVision(QByteArray::fromStdString(p.SerializeAsString())),
             WorldModel::Input::NewFrame);
    QCOMPARE(w.situation().field->length, 9000.0);
}

void TestSslWorld::badPackets_data()
{
    QTest::addColumn<QByteArray>("packet");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    QTest::newRow("garbage") << QByteArray("\xff\xff\xff\xff", 4);
    QTest::newRow("empty wrapper") << QByteArray();
    QTest::newRow("NaN robot") << camera(0, 1, {{1, Vec2(nan, 0)}});
    QTest::newRow("infinite ball") << camera(0, 1, {}, {Vec2(HUGE_VAL, 0)}, {0.9f});
    QTest::newRow("absurd coordinate") << camera(0, 1, {{1, Vec2(0, 1e9)}});
    QTest::newRow("NaN time") << camera(0, nan, {{1, Vec2(0, 0)}});
    QTest::newRow("camera 1000") << camera(1000, 1, {{1, Vec2(0, 0)}});
    std::vector<RobotSpot> crowd;
    for (int i = 0; i < 65; ++i)
        crowd.push_back({i, Vec2(i, 0)});
    QTest::newRow("65 robots") << camera(0, 1, crowd);
    Field tiny;
    tiny.length = 50;
    QTest::newRow("tiny field") << loggen::geometryPacket(tiny);
    Field negative;
    negative.goalWidth = -1000;
    QTest::newRow("negative goal") << loggen::geometryPacket(negative);
    vision::WrapperPacket noCamera;
    noCamera.mutable_detection()->set_t_capture(1);
    QTest::newRow("no camera id") << QByteArray::fromStdString(noCamera.SerializeAsString());
}

void TestSslWorld::badPackets()
{
    QFETCH(QByteArray, packet);
    WorldModel w(TeamColor::Blue);
    QCOMPARE(w.feedVision(camera(0, 0.5, {{7, Vec2(1, 2)}})), WorldModel::Input::NewFrame);
    QCOMPARE(w.feedVision(packet), WorldModel::Input::Bad);
    // Nothing changed: the next good packet merges as if the bad one never came.
    QCOMPARE(w.feedVision(camera(0, 0.6, {{7, Vec2(3, 4)}})), WorldModel::Input::NewFrame);
    QCOMPARE(w.situation().own.size(), std::size_t(1));
    QVERIFY(!w.situation().field || w.situation().field->length == 9000);
    QCOMPARE(w.feedReferee(packet), WorldModel::Input::Bad);
    QVERIFY(!w.referee());
}

void TestSslWorld::turnedWhenOurGoalIsOnPositiveX_data()
{
    QTest::addColumn<int>("ours");
    QTest::addColumn<int>("blueOnPositive"); // -1: no referee message yet
    QTest::addColumn<double>("sign");
    QTest::newRow("blue, blue goal +x") << int(TeamColor::Blue) << 1 << -1.0;
    QTest::newRow("blue, blue goal -x") << int(TeamColor::Blue) << 0 << 1.0;
    QTest::newRow("yellow, blue goal +x") << int(TeamColor::Yellow) << 1 << 1.0;
    QTest::newRow("yellow, blue goal -x") << int(TeamColor::Yellow) << 0 << -1.0;
    QTest::newRow("no referee") << int(TeamColor::Yellow) << -1 << 1.0;
}

void TestSslWorld::turnedWhenOurGoalIsOnPositiveX()
{
    QFETCH(int, ours);
    QFETCH(int, blueOnPositive);
    QFETCH(double, sign);
    WorldModel w{TeamColor(ours)};
    if (blueOnPositive >= 0)
        QCOMPARE(w.feedReferee(loggen::refereePacket(3, 1, 0, 0, blueOnPositive == 1, 1)),
                 WorldModel::Input::Referee);
    w.feedVision(
        camera(0, 1, {{1, Vec2(1000, 500)}}, {Vec2(1100, 500)}, {0.9f}, {{2, Vec2(-2000, -300)}}));
    const Situation &s = w.situation();
    const bool blue = TeamColor(ours) == TeamColor::Blue;
    const Robot *bluebot = findRobot(blue ? s.own : s.opponents, 1);
    const Robot *yellowbot = findRobot(blue ? s.opponents : s.own, 2);
    QVERIFY(bluebot && yellowbot);
    QCOMPARE(bluebot->position, sign * Vec2(1000, 500));
    QCOMPARE(yellowbot->position, sign * Vec2(-2000, -300));
    QCOMPARE(*s.ball, sign * Vec2(1100, 500));
    // The 200 mm rule: blue robot 1 holds the ball (100 mm away).
    QCOMPARE(s.ballCarrierIndex() >= 0, blue);
}

void TestSslWorld::robotsSortedById()
{
    WorldModel w(TeamColor::Blue);
    w.feedVision(camera(0, 1, {{9, Vec2(0, 0)}, {2, Vec2(1, 0)}, {5, Vec2(2, 0)}}));
    const auto &own = w.situation().own;
    QCOMPARE(own.size(), std::size_t(3));
    QVERIFY(own[0].id == 2 && own[1].id == 5 && own[2].id == 9);
}

QTEST_GUILESS_MAIN(TestSslWorld)
#include "tst_ssl_world.moc"
