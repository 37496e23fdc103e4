// SPDX-License-Identifier: GPL-3.0-or-later
// From vision and referee packets to the Coach's situation: camera merging,
// staleness, geometry, our colour and the 180° turn, bad packets.
#include "engine/io/planbasereader.h"
#include "ssl/gamestatetracker.h"
#include "ssl/livesession.h"
#include "ssl/logwriter.h"
#include "ssl/replay.h"
#include "ssl/worldmodel.h"
#include "syntheticgame.h"
#include "trackerpacket.h"

#include "ssl_referee.pb.h"
#include "ssl_vision_wrapper.pb.h"

#include <QTemporaryDir>
#include <QTest>
#include <QUdpSocket>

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

/// Camera 0 sees blue 1 and the ball, camera 1 blue 2; one capture at @p t.
VisionMerger::Result twoCameras(VisionMerger &m, double t, std::uint32_t frame = 0)
{
    m.feed(visionPacket(0, frame, t, {Vec2(-900, 0)}, {0.9f}, {}, {{1, Vec2(-1000, 0)}}));
    return m.feed(visionPacket(1, frame, t, {}, {}, {}, {{2, Vec2(1000, 0)}}));
}

bool bothCamerasSeen(const VisionMerger &m)
{
    const MergedFrame &f = m.frame();
    return f.blue.size() == 2 && f.ball && *f.ball == Vec2(-900, 0) &&
           f.blue[0].position.norm() == 1000 && f.blue[1].position.norm() == 1000;
}

quint16 freePort()
{
    QUdpSocket s;
    if (!s.bind(QHostAddress::LocalHost, 0))
        qFatal("no free UDP port");
    return s.localPort();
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
    void fieldTurnBothWays();
    void robotsSortedById();
    void impossibleDetectionsAreDroppedAlone();
    void farAheadCaptureDoesNotBlind();
    void absurdTimesDoNotReset_data();
    void absurdTimesDoNotReset();
    void twoSendersAreDetected_data();
    void twoSendersAreDetected();
    void renumberedFramesAreTakenOnceTheyHold();
    void unknownRefereeCommandStopsPlay();
    void completeOnceEveryCalibratedCameraAndTheField();
    void completeAfterDiscoveryWithAGivenField();
    void fieldRevisionFollowsTheGeometry();
    void trackerGivesTheSameSituationAsVision_data();
    void trackerGivesTheSameSituationAsVision();
    void trackerDropsImpossibleRobotsAndSecondSources();
    void trackerThroughALiveSession();
    void replayTakesTrackerRecordsWhenAsked();
    void filterReducesJitter();
    void filterCarriesTheBallThroughADropout();
    void filterIgnoresAOneFrameFalseBall();
    void filterLetsTheSurestBallTakeOverAFalseOne();
    void filterKeepsTwoDisagreeingCamerasStable();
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
    // A simulator restarted: its clock begins again at 0 and holds.
    using R = VisionMerger::Result;
    QCOMPARE(m.feed(camera(0, 0.0, {{3, Vec2(0, 0)}})), R::Nothing);
    QCOMPARE(m.feed(camera(0, 0.016, {{3, Vec2(0, 0)}})), R::Nothing);
    QCOMPARE(m.feed(camera(0, 0.033, {{3, Vec2(0, 0)}})), R::NewFrame);
    QCOMPARE(m.counts().restarts, std::int64_t(1));
    QCOMPARE(m.frame().blue.size(), std::size_t(1));
    QCOMPARE(m.frame().blue[0].id, 3);
    m.feed(camera(0, 0.05, {{3, Vec2(0, 0)}}));
    QCOMPARE(m.frame().blue.size(), std::size_t(1));
    QCOMPARE(m.frame().tCapture, 0.05);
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

void TestSslWorld::fieldTurnBothWays()
{
    const Vec2 p(1000, -500);
    const FieldTurn same;
    QCOMPARE(same.toPlanbase(p), p);
    QCOMPARE(same.toVision(p), p);
    const FieldTurn turned{true};
    QCOMPARE(turned.toPlanbase(p), Vec2(-1000, 500)); // 180 degrees about the centre
    QCOMPARE(turned.toVision(p), Vec2(-1000, 500));
    QCOMPARE(turned.toVision(turned.toPlanbase(p)), p);
    QCOMPARE(turned.toPlanbase(turned.toVision(p)), p);
    // The world model's turn is the one its situations are made with.
    WorldModel w{TeamColor::Blue};
    QCOMPARE(w.turn(), same); // no referee message yet
    w.feedReferee(loggen::refereePacket(3, 1, 0, 0, true, 1));
    QCOMPARE(w.turn(), turned);
    w.feedVision(camera(0, 1, {{1, p}}));
    QCOMPARE(w.turn().toVision(w.situation().own.at(0).position), p);
}

void TestSslWorld::robotsSortedById()
{
    WorldModel w(TeamColor::Blue);
    w.feedVision(camera(0, 1, {{9, Vec2(0, 0)}, {2, Vec2(1, 0)}, {5, Vec2(2, 0)}}));
    const auto &own = w.situation().own;
    QCOMPARE(own.size(), std::size_t(3));
    QVERIFY(own[0].id == 2 && own[1].id == 5 && own[2].id == 9);
}

void TestSslWorld::impossibleDetectionsAreDroppedAlone()
{
    VisionMerger m;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<RobotSpot> blue{
        {1, Vec2(nan, 0)}, {2, Vec2(100, 0)}, {3, Vec2(0, 1e9)}, {4, Vec2(5, 5), 7.0f}};
    QCOMPARE(m.feed(camera(0, 1, blue, {Vec2(HUGE_VAL, 0), Vec2(50, 50)}, {0.9f, 0.8f})),
             VisionMerger::Result::NewFrame);
    QCOMPARE(m.frame().blue.size(), std::size_t(1));
    QCOMPARE(m.frame().blue[0].id, 2);
    QCOMPARE(*m.frame().ball, Vec2(50, 50));
    QCOMPARE(m.counts().droppedDetections, std::int64_t(4));
}

void TestSslWorld::farAheadCaptureDoesNotBlind()
{
    VisionMerger m;
    for (int i = 0; i < 30; ++i)
        twoCameras(m, 100 + i / 60.0);
    // One packet 9 s ahead, its robot somewhere else.
    QCOMPARE(m.feed(camera(0, 109.5, {{1, Vec2(3000, 3000)}})), VisionMerger::Result::Nothing);
    for (int i = 30; i < 60; ++i) {
        QCOMPARE(twoCameras(m, 100 + i / 60.0), VisionMerger::Result::NewFrame);
        QVERIFY2(bothCamerasSeen(m), qPrintable(QString::number(i)));
    }
    QCOMPARE(m.counts().offClock, std::int64_t(1));
    QCOMPARE(m.counts().restarts, std::int64_t(0));
}

void TestSslWorld::absurdTimesDoNotReset_data()
{
    QTest::addColumn<double>("time");
    QTest::newRow("zero") << 0.0;
    QTest::newRow("1e300") << 1e300;
    QTest::newRow("-1e300") << -1e300;
    QTest::newRow("20 s old") << 80.0;
    QTest::newRow("9 s ahead") << 109.0;
}

void TestSslWorld::absurdTimesDoNotReset()
{
    QFETCH(double, time);
    VisionMerger m;
    twoCameras(m, 100);
    // A flood: one such packet before every good one, for 2 s.
    for (int i = 1; i < 120; ++i) {
        QCOMPARE(m.feed(camera(0, time, {{1, Vec2(3000, 3000)}})), VisionMerger::Result::Nothing);
        m.feed(
            visionPacket(0, 0, 100 + i / 60.0, {Vec2(-900, 0)}, {0.9f}, {}, {{1, Vec2(-1000, 0)}}));
        QCOMPARE(m.feed(camera(1, time, {{2, Vec2(3000, 3000)}})), VisionMerger::Result::Nothing);
        QCOMPARE(m.feed(visionPacket(1, 0, 100 + i / 60.0, {}, {}, {}, {{2, Vec2(1000, 0)}})),
                 VisionMerger::Result::NewFrame);
        QVERIFY2(bothCamerasSeen(m), qPrintable(QString::number(i)));
    }
    QCOMPARE(m.counts().restarts, std::int64_t(0));
    QCOMPARE(m.counts().offClock, std::int64_t(2 * 119));
    QVERIFY(m.warnings().isEmpty()); // the same time again and again is no clock
}

void TestSslWorld::twoSendersAreDetected_data()
{
    QTest::addColumn<double>("otherClock"); // the second sender's time minus the first's
    QTest::addColumn<int>("otherFrame");    // its frame numbers minus the first's
    QTest::newRow("a simulator's clock") << -95.0 << 0;
    QTest::newRow("same clock, other frame numbers") << 0.002 << -995;
}

void TestSslWorld::twoSendersAreDetected()
{
    QFETCH(double, otherClock);
    QFETCH(int, otherFrame);
    VisionMerger m;
    for (int i = 0; i < 60; ++i) {
        const double t = 100 + i / 60.0;
        const auto frame = std::uint32_t(1000 + i);
        // The first capture makes a frame of camera 0 alone (discovery).
        QCOMPARE(twoCameras(m, t, frame) == VisionMerger::Result::NewFrame, i > 0);
        QVERIFY2(i == 0 || bothCamerasSeen(m), qPrintable(QString::number(i)));
        m.feed(visionPacket(0, std::uint32_t(int(frame) + otherFrame), t + otherClock,
                            {Vec2(2000, 0)}, {1.0f}, {}, {{1, Vec2(2000, 2000)}}));
    }
    QVERIFY(m.counts().otherSender > 50);
    QCOMPARE(m.counts().restarts, std::int64_t(0));
    QCOMPARE(m.warnings().size(), 1);
    QVERIFY(m.warnings()[0].contains(u"second sender"));
}

void TestSslWorld::renumberedFramesAreTakenOnceTheyHold()
{
    // ssl-vision restarted on the same clock: its frame numbers begin anew.
    VisionMerger m;
    for (int i = 0; i < 10; ++i)
        m.feed(visionPacket(0, std::uint32_t(5000 + i), 100 + i / 60.0, {}, {}, {},
                            {{1, Vec2(i, 0)}}));
    using R = VisionMerger::Result;
    QCOMPARE(m.feed(visionPacket(0, 0, 100.2, {}, {}, {}, {{1, Vec2(-50, 0)}})), R::Nothing);
    QCOMPARE(m.feed(visionPacket(0, 1, 100.22, {}, {}, {}, {{1, Vec2(-50, 0)}})), R::Nothing);
    QCOMPARE(m.feed(visionPacket(0, 2, 100.24, {}, {}, {}, {{1, Vec2(-60, 0)}})), R::NewFrame);
    QCOMPARE(m.frame().blue[0].position, Vec2(-60, 0));
    QCOMPARE(m.feed(visionPacket(0, 3, 100.26, {}, {}, {}, {{1, Vec2(-70, 0)}})), R::NewFrame);
    QCOMPARE(m.counts().offClock, std::int64_t(2));
    QCOMPARE(m.counts().otherSender, std::int64_t(0));
    QVERIFY(m.warnings().isEmpty());
}

void TestSslWorld::unknownRefereeCommandStopsPlay()
{
    WorldModel w(TeamColor::Blue);
    QCOMPARE(w.feedReferee(loggen::refereePacket(3, 1, 0, 0, false, 1)),
             WorldModel::Input::Referee);
    QVERIFY(w.referee()->isRunning());
    // A newer game controller's command 42: the same message with command 4 = 42 on the wire.
    referee::Referee m;
    m.ParseFromString(loggen::refereePacket(1, 2, 0, 0, false, 2).toStdString());
    m.clear_command();
    const QByteArray unknown = QByteArray::fromStdString(m.SerializeAsString()) + "\x20\x2a";
    QCOMPARE(w.feedReferee(unknown), WorldModel::Input::Referee);
    QCOMPARE(w.referee()->command, 42);
    QVERIFY(!w.referee()->isKnownCommand());
    QVERIFY(!w.referee()->isRunning());
    GameStateTracker g(TeamColor::Blue);
    QVERIFY(!g.update(w.referee(), Vec2(0, 0))); // idle
    const QStringList warnings = w.takeWarnings();
    QCOMPARE(warnings.size(), 1);
    QVERIFY(warnings[0].contains(u"42"));
    QCOMPARE(w.feedReferee(unknown), WorldModel::Input::Referee);
    QVERIFY(w.takeWarnings().isEmpty()); // once
    QCOMPARE(w.unknownCommands(), std::int64_t(2));
}

void TestSslWorld::completeOnceEveryCalibratedCameraAndTheField()
{
    WorldModel w(TeamColor::Blue);
    vision::WrapperPacket g;
    g.ParseFromString(loggen::geometryPacket(Field()).toStdString());
    for (std::uint32_t id : {0u, 1u, 2u})
        g.mutable_geometry()->add_calib()->set_camera_id(id);
    w.feedVision(camera(0, 1.0, {{1, Vec2(0, 0)}}));
    w.feedVision(camera(1, 1.0, {{2, Vec2(0, 0)}}));
    QVERIFY(!w.isComplete()); // no field
    w.feedVision(QByteArray::fromStdString(g.SerializeAsString()));
    for (int i = 1; i < 60; ++i) { // camera 2 not seen for 1 s
        w.feedVision(camera(0, 1.0 + i / 60.0, {{1, Vec2(0, 0)}}));
        w.feedVision(camera(1, 1.0 + i / 60.0, {{2, Vec2(0, 0)}}));
        QVERIFY(!w.isComplete());
    }
    w.feedVision(camera(2, 2.0, {{3, Vec2(0, 0)}}));
    QVERIFY(w.isComplete());
}

void TestSslWorld::completeAfterDiscoveryWithAGivenField()
{
    WorldModel w(TeamColor::Blue);
    const double t0 = 50;
    for (int i = 0; i < 27; ++i) { // 0.45 s: cameras may still appear
        w.feedVision(camera(0, t0 + i / 60.0, {{1, Vec2(0, 0)}}));
        if (i >= 3)
            w.feedVision(camera(1, t0 + i / 60.0, {{2, Vec2(0, 0)}}));
        QVERIFY(!w.isComplete());
        if (i == 10)
            w.setField(Field());
    }
    QVERIFY(!w.isComplete());
    for (int i = 27; i < 40; ++i) {
        w.feedVision(camera(0, t0 + i / 60.0, {{1, Vec2(0, 0)}}));
        w.feedVision(camera(1, t0 + i / 60.0, {{2, Vec2(0, 0)}}));
    }
    QVERIFY(w.isComplete()); // 0.5 s since camera 1 appeared, nothing new
    QCOMPARE(w.situation().own.size(), std::size_t(2));
    QCOMPARE(w.situation().field->length, 9000.0);
}

void TestSslWorld::fieldRevisionFollowsTheGeometry()
{
    WorldModel w(TeamColor::Blue);
    QCOMPARE(w.fieldRevision(), 0);
    w.feedVision(loggen::geometryPacket(Field()));
    QCOMPARE(w.fieldRevision(), 1);
    w.feedVision(loggen::geometryPacket(Field()));
    w.setField(Field());
    QCOMPARE(w.fieldRevision(), 1); // the same field
    Field divisionA;
    divisionA.length = 12000;
    divisionA.width = 9000;
    w.feedVision(loggen::geometryPacket(divisionA));
    QCOMPARE(w.fieldRevision(), 2);
    QCOMPARE(w.field()->length, 12000.0);
    w.setField(Field()); // the geometry's field stays
    QCOMPARE(w.fieldRevision(), 2);
}

void TestSslWorld::trackerGivesTheSameSituationAsVision_data()
{
    QTest::addColumn<bool>("blueOnPositive");
    QTest::newRow("as drawn") << false;
    QTest::newRow("turned") << true;
}

void TestSslWorld::trackerGivesTheSameSituationAsVision()
{
    QFETCH(bool, blueOnPositive);
    WorldModel v(TeamColor::Blue);
    WorldModel t(TeamColor::Blue);
    for (WorldModel *w : {&v, &t})
        w->feedReferee(loggen::refereePacket(3, 1, 0, 0, blueOnPositive, 1));
    const std::vector<RobotSpot> yellow{{2, Vec2(-2000, -300)}, {0, Vec2(-4400, 10)}};
    const std::vector<RobotSpot> blue{{4, Vec2(-1234.5, 2222)}, {1, Vec2(1000, 500)}};
    const Vec2 ball(1100, 500);
    QCOMPARE(v.feedVision(visionPacket(0, 0, 1, {ball}, {0.9f}, yellow, blue)),
             WorldModel::Input::NewFrame);
    QCOMPARE(t.feedTracker(loggen::trackerPacket("tracker-a", 1, 1, {ball}, yellow, blue)),
             WorldModel::Input::NewFrame);
    const Situation &a = v.situation();
    const Situation &b = t.situation();
    QCOMPARE(b.own.size(), a.own.size());
    QCOMPARE(b.opponents.size(), a.opponents.size());
    for (std::size_t i = 0; i < a.own.size(); ++i) {
        QCOMPARE(b.own[i].id, a.own[i].id);
        QVERIFY((b.own[i].position - a.own[i].position).norm() < 0.01);
    }
    for (std::size_t i = 0; i < a.opponents.size(); ++i) {
        QCOMPARE(b.opponents[i].id, a.opponents[i].id);
        QVERIFY((b.opponents[i].position - a.opponents[i].position).norm() < 0.01);
    }
    QVERIFY((*b.ball - *a.ball).norm() < 0.01);
    QCOMPARE(b.ballCarrierIndex(), a.ballCarrierIndex());
    // A tracker's frames are complete; the field is still needed.
    QVERIFY(!t.isComplete());
    t.feedVision(loggen::geometryPacket(Field()));
    QVERIFY(t.isComplete());
}

void TestSslWorld::trackerDropsImpossibleRobotsAndSecondSources()
{
    WorldModel w(TeamColor::Yellow);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    QCOMPARE(w.feedTracker(loggen::trackerPacket(
                 "a", 1, 1, {Vec2(nan, 0), Vec2(10, 0)},
                 {{1, Vec2(nan, 0)}, {2, Vec2(0, 1e12)}, {3, Vec2(5, 5)}}, {})),
             WorldModel::Input::NewFrame);
    QCOMPARE(w.situation().own.size(), std::size_t(1));
    QCOMPARE(w.situation().own[0].id, 3);
    QVERIFY((*w.situation().ball - Vec2(10, 0)).norm() < 0.01);
    QCOMPARE(w.trackerCounts().droppedDetections, std::int64_t(3));
    QCOMPARE(w.feedTracker(loggen::trackerPacket("b", 1, 1, {}, {}, {})),
             WorldModel::Input::Nothing);
    QCOMPARE(w.trackerCounts().otherSource, std::int64_t(1));
    QCOMPARE(w.takeWarnings().size(), 1);
    QCOMPARE(w.situation().own.size(), std::size_t(1)); // kept the first tracker's
    QCOMPARE(w.feedTracker("\xff\xff"), WorldModel::Input::Bad);
}

void TestSslWorld::trackerThroughALiveSession()
{
    PlanbaseReadResult read =
        readPlanbaseFile(QStringLiteral(SC_TEST_DATA_DIR "/ssl/replay.planbase.xml"));
    QVERIFY(read.value);
    Coach coach(std::move(*read.value));
    LiveSession session(coach, TeamColor::Blue);
    const Endpoint vision{QHostAddress::LocalHost, freePort()};
    const Endpoint referee{QHostAddress::LocalHost, freePort()};
    const Endpoint tracker{QHostAddress::LocalHost, freePort()};
    QString error;
    QVERIFY2(session.listen(vision, referee, &error, tracker), qPrintable(error));
    int frames = 0;
    QStringList warnings;
    session.onWarning = [&](const QString &w) { warnings.append(w); };
    std::vector<Robot> own;
    session.onFrame = [&](const Frame &f) {
        ++frames;
        own = f.situation.own;
    };
    QUdpSocket out;
    out.writeDatagram(loggen::geometryPacket(Field()), QHostAddress::LocalHost, vision.port);
    // Vision detections give no frame when a tracker is used.
    out.writeDatagram(camera(0, 1, {{7, Vec2(0, 0)}}), QHostAddress::LocalHost, vision.port);
    QTRY_COMPARE(session.counts().visionFrames, std::int64_t(2));
    QCOMPARE(frames, 0);
    out.writeDatagram(loggen::trackerPacket("t", 1, 1, {}, {}, {{5, Vec2(1000, 500)}}),
                      QHostAddress::LocalHost, tracker.port);
    QTRY_COMPARE(frames, 1);
    QCOMPARE(own.size(), std::size_t(1));
    QCOMPARE(own[0].id, 5);
    QVERIFY((own[0].position - Vec2(1000, 500)).norm() < 0.01);
    QVERIFY(session.world().isComplete());
    // A second tracker: warned once, its frames ignored.
    for (std::uint32_t i = 0; i < 2; ++i)
        out.writeDatagram(loggen::trackerPacket("other", i, 1, {}, {}, {}), QHostAddress::LocalHost,
                          tracker.port);
    QTRY_COMPARE(session.counts().visionFrames, std::int64_t(5));
    QCOMPARE(warnings.size(), 1);
    QVERIFY(warnings[0].contains(u"second tracker"));
    QCOMPARE(frames, 1);
}

void TestSslWorld::replayTakesTrackerRecordsWhenAsked()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("tracked.log"));
    {
        LogWriter log;
        QVERIFY(log.open(path));
        const std::int64_t start = 1734000000LL * 1000000000LL;
        log.write(start, std::int32_t(LogMessageType::Vision2014), loggen::geometryPacket(Field()));
        for (int i = 0; i < 30; ++i) {
            const std::int64_t ns = start + i * 16666667LL;
            log.write(ns, std::int32_t(LogMessageType::Vision2014),
                      visionPacket(0, std::uint32_t(i), double(ns) * 1e-9, {}, {}, {},
                                   {{7, Vec2(-1000, 0)}}));
            log.write(ns + 1000, std::int32_t(LogMessageType::Tracker2020),
                      loggen::trackerPacket("t", std::uint32_t(i), double(ns) * 1e-9, {}, {},
                                            {{5, Vec2(1000, 500)}}));
        }
        QVERIFY(log.close());
    }
    PlanbaseReadResult read =
        readPlanbaseFile(QStringLiteral(SC_TEST_DATA_DIR "/ssl/replay.planbase.xml"));
    QVERIFY(read.value);
    Coach coach(std::move(*read.value));
    for (bool tracker : {false, true}) {
        Replay replay(coach, TeamColor::Blue);
        replay.useTracker(tracker);
        QString error;
        QVERIFY2(replay.open(path, &error), qPrintable(error));
        int frames = 0;
        replay.run({}, [&](const Frame &f) {
            ++frames;
            return f.situation.own.size() == 1 && f.situation.own[0].id == (tracker ? 5 : 7);
        });
        QCOMPARE(frames, 30);
        QCOMPARE(replay.counts().skipped, std::int64_t(tracker ? 0 : 30));
        QCOMPARE(replay.counts().bad, std::int64_t(0));
    }
}

void TestSslWorld::filterReducesJitter()
{
    // Robot 1 drives along x at 500 mm/s, seen with up to ±20 mm of jitter.
    double raw = 0;
    double filtered = 0;
    for (bool filter : {false, true}) {
        VisionMerger m;
        m.setFiltering(filter);
        double squares = 0;
        for (int i = 0; i < 180; ++i) {
            const double t = i / 60.0;
            const Vec2 truth(-2000 + 500 * t, 300);
            const Vec2 noise(20 * std::sin(i * 2.7), 20 * std::cos(i * 1.9));
            m.feed(camera(0, 10 + t, {{1, truth + noise}}));
            if (i >= 60) // after a second of settling
                squares += (m.frame().blue[0].position - truth).squaredNorm();
        }
        (filter ? filtered : raw) = std::sqrt(squares / 120);
    }
    QVERIFY2(filtered < 0.6 * raw, qPrintable(QStringLiteral("%1 vs %2").arg(filtered).arg(raw)));
}

void TestSslWorld::filterCarriesTheBallThroughADropout()
{
    VisionMerger m;
    m.setFiltering(true);
    auto ballAt = [](int i) { return Vec2(-1000 + 2000 * i / 60.0, 0); }; // 2 m/s
    for (int i = 0; i < 40; ++i) {
        const bool dropped = i == 30 || i == 31;
        m.feed(camera(0, 5 + i / 60.0, {{1, Vec2(0, 2000)}},
                      dropped ? std::vector<Vec2>{} : std::vector<Vec2>{ballAt(i)}, {0.9f}));
        QVERIFY(m.frame().ball);
        if (dropped) // predicted on, not left where it was last seen (33 mm behind)
            QVERIFY2((*m.frame().ball - ballAt(i)).norm() < 10,
                     qPrintable(QString::number((*m.frame().ball - ballAt(i)).norm())));
    }
}

void TestSslWorld::filterIgnoresAOneFrameFalseBall()
{
    VisionMerger m;
    m.setFiltering(true);
    const Vec2 ball(1000, 0);
    const Vec2 reflection(-3000, 2000);
    double t = 5;
    auto frame = [&](std::vector<Vec2> balls, std::vector<float> confidence) {
        t += 1 / 60.0;
        m.feed(camera(0, t, {{1, Vec2(0, 2000)}}, balls, confidence));
        return *m.frame().ball;
    };
    for (int i = 0; i < 30; ++i)
        frame({ball}, {0.9f});
    // One frame with only a false ball, one where it is the surer candidate.
    QVERIFY((frame({reflection}, {0.9f}) - ball).norm() < 1);
    QVERIFY((frame({reflection, ball}, {0.95f, 0.5f}) - ball).norm() < 1);
    QVERIFY((frame({ball}, {0.9f}) - ball).norm() < 1);
    // A ball that stays elsewhere (placed there) is taken after two frames.
    frame({reflection}, {0.9f});
    QVERIFY((frame({reflection}, {0.9f}) - reflection).norm() < 1);
}

void TestSslWorld::filterLetsTheSurestBallTakeOverAFalseOne()
{
    // The filter starts on a false ball (the only candidate at first) that
    // stays seen; once the real ball is seen, more confident, for
    // ballSwitchFrames frames, the track moves to it (before, it stayed on
    // the false ball for ever: a 4-camera log had no ball carrier at all).
    VisionMerger m;
    m.setFiltering(true);
    const Vec2 ball(1000, 0);
    const Vec2 falseBall(4000, 2500);
    double t = 5;
    auto frame = [&](std::vector<Vec2> balls, std::vector<float> confidence) {
        t += 1 / 60.0;
        m.feed(camera(0, t, {{1, Vec2(0, 2000)}}, balls, confidence));
        return *m.frame().ball;
    };
    for (int i = 0; i < 10; ++i)
        frame({falseBall}, {0.3f});
    const int frames = VisionFilter::Parameters{}.ballSwitchFrames;
    for (int i = 1; i < frames; ++i)
        QVERIFY((frame({ball, falseBall}, {0.9f, 0.3f}) - falseBall).norm() < 1);
    QVERIFY((frame({ball, falseBall}, {0.9f, 0.3f}) - ball).norm() < 1);
    QVERIFY((frame({ball, falseBall}, {0.9f, 0.3f}) - ball).norm() < 50);
}

void TestSslWorld::filterKeepsTwoDisagreeingCamerasStable()
{
    // Robot 3 stands in the overlap; camera 1 sees it 10 mm further in x,
    // and the cameras' confidences take turns being higher.
    for (bool filter : {false, true}) {
        VisionMerger m;
        m.setFiltering(filter);
        double jump = 0;
        std::optional<Vec2> before;
        for (int i = 0; i < 120; ++i) {
            const float c0 = i % 2 ? 0.8f : 0.9f;
            const double t = 20 + i / 60.0;
            m.feed(camera(0, t, {{3, Vec2(0, 0), c0}}));
            m.feed(camera(1, t, {{3, Vec2(10, 0), 1.7f - c0}}));
            const Vec2 p = m.frame().blue[0].position;
            if (i >= 60 && before)
                jump = std::max(jump, (p - *before).norm());
            before = p;
        }
        if (filter) {
            QVERIFY2(jump < 1, qPrintable(QString::number(jump)));
            QVERIFY(std::abs(before->x() - 5) < 1); // between the two
        } else {
            QCOMPARE(jump, 10.0); // the detections as they are jump between the cameras
        }
    }
}

QTEST_GUILESS_MAIN(TestSslWorld)
#include "tst_ssl_world.moc"
