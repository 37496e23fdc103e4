// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "ssl/visionfilter.h"

#include <QByteArrayView>
#include <QStringList>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace sc::ssl {

/// One robot as the cameras saw it, in vision coordinates (mm).
struct SeenRobot
{
    int id = 0;
    Vec2 position = Vec2::Zero();
    float confidence = 0;
    double seen = 0; ///< capture time of the detection, s
};

/// The detections of every live camera joined into one picture.
struct MergedFrame
{
    double tCapture = 0; ///< newest capture time among the cameras, s
    std::optional<Vec2> ball;
    double ballSeen = 0; ///< capture time of the ball's detection, s
    std::vector<SeenRobot> yellow;
    std::vector<SeenRobot> blue;
    int cameras = 0; ///< cameras that contributed
};

/// What the merger left out of the packets it took, by reason.
struct VisionCounts
{
    std::int64_t droppedDetections = 0; ///< NaN or impossible robots and balls
    std::int64_t offClock = 0;    ///< packets ignored: capture time or frame number off the clock
    std::int64_t restarts = 0;    ///< the clock restarted (a new clock held)
    std::int64_t otherSender = 0; ///< packets of a second sender on the group
};

/// Merges the per-camera `SSL_WrapperPacket`s of ssl-vision (or a
/// simulator) into frames.
///
/// Each camera's latest detections are kept. A merged frame is complete
/// when every live camera has reported since the last one; a packet of a
/// later capture (a camera that reports again, or a capture time more than
/// kSameCapture newer) closes the frame under way before it is taken in,
/// so the cameras of a synchronised source (grSim) stay in one frame. A camera whose
/// capture time is more than staleAfter behind the newest is dropped. A
/// robot seen by several cameras is taken from the most confident
/// detection; the ball is the most confident ball candidate of all. A
/// robot or the ball that no camera sees any more stays where it was last
/// seen for holdFor (occluded by a robot, the ball under a dribbler), so
/// that one lost detection does not end a plan.
///
/// Each detection is judged on its own: a robot or ball with a NaN, an
/// infinity, a coordinate beyond Field::kMaxSize or a confidence outside
/// [0, 1] is dropped (counted) and the rest of the packet kept. A packet
/// that does not parse, lacks its camera id or capture time, names a camera
/// past kMaxCameras, holds more than kMaxRobots robots of a team or a
/// geometry outside the engine's field limits is bad: it changes nothing.
///
/// The clock: a capture time more than kOffClock away from the merge's
/// newest, or a frame number that goes back (or leaps ahead) on its camera,
/// is off the clock: the packet is ignored (counted). A new clock held by
/// kRestartPackets advancing packets while the old one is silent (a
/// simulator restarted) restarts the merge; one held while the old one
/// goes on is a second sender on the group: reported once (warnings()) and
/// its packets are ignored, so that the first sender's stream is kept.
class VisionMerger
{
public:
    enum class Result
    {
        Bad,
        Nothing,  ///< good, no new frame (more cameras to come, geometry only, ignored)
        NewFrame, ///< frame() holds a new merged frame
    };

    static constexpr int kMaxCameras = 32;
    static constexpr int kMaxRobots = 64; ///< per team and packet
    double staleAfter = 0.5;              ///< s of capture time
    double holdFor = 0.25;                ///< s a lost robot or ball is kept
    /// Capture times further than this (s) from the merge's clock are off it.
    static constexpr double kOffClock = 1.0;
    /// Advancing packets on a new clock that restart the merge.
    static constexpr int kRestartPackets = 3;
    /// Capture time (s) a new clock must span to restart the merge.
    static constexpr double kRestartSpan = 0.03;
    /// Without a calibrated camera for this long (s) the cameras seen are all there are.
    static constexpr double kDiscoveryLimit = 2.0;
    /// Captures closer than this (s) belong to the same frame.
    static constexpr double kSameCapture = 0.004;
    /// Without a calibration list: every camera is known once none appeared
    /// for this long (s of capture time).
    static constexpr double kDiscovery = 0.5;
    /// Frame numbers a camera may advance per second of capture time (ssl-vision runs at up to 100
    /// Hz).
    static constexpr double kMaxFrameRate = 200;

    VisionMerger();
    ~VisionMerger();
    /// A copy carries the merge state (cameras, the frames, the field) so
    /// that a log can be re-read from a saved point (ssl::LogTimeline); the
    /// parse buffer is not state and each copy gets its own.
    VisionMerger(const VisionMerger &other);
    VisionMerger &operator=(const VisionMerger &other);

    Result feed(QByteArrayView payload);
    /// With @p only, detections are not merged (a tracker gives the frames):
    /// packets give the geometry alone.
    void setGeometryOnly(bool only) { mGeometryOnly = only; }
    bool isGeometryOnly() const { return mGeometryOnly; }
    /// With @p on, the merged robots and ball go through a VisionFilter
    /// (smoothed, the ball gated); off by default: the detections as they are.
    void setFiltering(bool on) { mFiltering = on; }
    bool isFiltering() const { return mFiltering; }
    VisionFilter &filter() { return mFilter; }

    const MergedFrame &frame() const { return mFrame; }
    /// From the latest geometry packet; none before the first.
    const std::optional<Field> &field() const { return mField; }
    std::int64_t geometryPackets() const { return mGeometryPackets; }
    /// Increments whenever a geometry packet changes the field.
    int fieldRevision() const { return mFieldRevision; }
    /// Every camera has been seen: those the geometry's calibration list
    /// names when it has one, otherwise no new camera for kDiscovery.
    bool camerasComplete() const;
    const VisionCounts &counts() const { return mCounts; }
    /// One-time warnings (a second sender), each kind once.
    const QStringList &warnings() const { return mWarnings; }

private:
    struct Camera;
    struct Packet;
    /// Packets off our clock that keep to a clock of their own.
    struct AltClock
    {
        double first = 0;
        double last = 0;
        int packets = 0;
        double quietFirst = 0;          ///< since our clock's last packet:
        int quietPackets = 0;           ///< its packets
        std::int64_t quietAccepted = 0; ///< mAccepted then
    };
    bool takeGeometry();
    Result takeDetection();
    int cameraIndex(std::uint32_t id) const;
    bool onClock(int index) const;
    bool takeOffClock(int index);
    bool takeRenumbered(Camera &c);
    bool frameOffSequence(const Camera &c) const;
    void secondSender();
    void restart();
    void takeCamera(int index, bool closesPending);
    bool complete() const;
    void merge();
    bool isLive(const Camera &c) const;
    void filterFrame();
    void filterTeam(int team, std::vector<SeenRobot> &robots);
    void holdLost();

    std::unique_ptr<Packet> mPacket; ///< parsed message, reused
    std::vector<Camera> mCameras;
    std::uint64_t mPending = 0; ///< cameras (by index) reported since the last frame
    double mNewest = -1e300;
    double mPendingNewest = -1e300; ///< newest capture time in the frame under way
    double mLastNewCamera = 0;      ///< capture time a camera was first seen
    std::int64_t mAccepted = 0;     ///< detection packets taken on the clock
    AltClock mAlt;
    MergedFrame mFrame;
    MergedFrame mPrevious; ///< the frame before, for what the cameras lost
    std::optional<Field> mField;
    std::vector<std::uint32_t> mCalibrated; ///< camera ids of the geometry's calibration
    std::int64_t mGeometryPackets = 0;
    int mFieldRevision = 0;
    bool mGeometryOnly = false;
    bool mFiltering = false;
    VisionFilter mFilter;
    std::vector<Vec2> mScratch; ///< one robot's or the ball's detections, reused
    VisionCounts mCounts;
    QStringList mWarnings;
};

} // namespace sc::ssl
