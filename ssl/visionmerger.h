// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/field.h"

#include <QByteArrayView>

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
/// A packet that does not parse, or holds a NaN, an infinity, a
/// coordinate beyond Field::kMaxSize, a camera id past kMaxCameras, more
/// than kMaxRobots robots of a team or a geometry outside the engine's
/// field limits is bad: it changes nothing.
class VisionMerger
{
public:
    enum class Result
    {
        Bad,
        Nothing,  ///< good, no new frame (more cameras to come, or geometry only)
        NewFrame, ///< frame() holds a new merged frame
    };

    static constexpr int kMaxCameras = 32;
    static constexpr int kMaxRobots = 64; ///< per team and packet
    double staleAfter = 0.5;              ///< s of capture time
    double holdFor = 0.25;                ///< s a lost robot or ball is kept
    /// Capture time going back by more than this (s) restarts the merge.
    static constexpr double kClockJump = 10;
    /// Captures closer than this (s) belong to the same frame.
    static constexpr double kSameCapture = 0.004;

    VisionMerger();
    ~VisionMerger();
    /// A copy carries the merge state (cameras, the frames, the field) so
    /// that a log can be re-read from a saved point (ssl::LogTimeline); the
    /// parse buffer is not state and each copy gets its own.
    VisionMerger(const VisionMerger &other);
    VisionMerger &operator=(const VisionMerger &other);

    Result feed(QByteArrayView payload);

    const MergedFrame &frame() const { return mFrame; }
    /// From the latest geometry packet; none before the first.
    const std::optional<Field> &field() const { return mField; }
    std::int64_t geometryPackets() const { return mGeometryPackets; }

private:
    struct Camera;
    struct Packet;
    bool takeGeometry();
    Result takeDetection();
    bool complete() const;
    void merge();
    void holdLost();

    std::unique_ptr<Packet> mPacket; ///< parsed message, reused
    std::vector<Camera> mCameras;
    std::uint64_t mPending = 0; ///< cameras (by index) reported since the last frame
    double mNewest = -1e300;
    double mPendingNewest = -1e300; ///< newest capture time in the frame under way
    MergedFrame mFrame;
    MergedFrame mPrevious; ///< the frame before, for what the cameras lost
    std::optional<Field> mField;
    std::int64_t mGeometryPackets = 0;
};

} // namespace sc::ssl
