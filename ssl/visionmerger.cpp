// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/visionmerger.h"

#include "ssl_vision_wrapper.pb.h"

#include <cmath>

namespace sc::ssl {

struct VisionMerger::Packet
{
    vision::WrapperPacket message;
};

struct VisionMerger::Camera
{
    std::uint32_t id = 0;
    double tCapture = 0;
    std::vector<SeenRobot> yellow;
    std::vector<SeenRobot> blue;
    std::vector<SeenRobot> balls; ///< id unused
};

namespace {

bool sane(double v)
{
    return std::isfinite(v) && std::abs(v) <= Field::kMaxSize;
}

bool saneRobots(const google::protobuf::RepeatedPtrField<vision::DetectionRobot> &robots)
{
    if (robots.size() > VisionMerger::kMaxRobots)
        return false;
    for (const auto &r : robots)
        if (!sane(r.x()) || !sane(r.y()) || !std::isfinite(r.confidence()))
            return false;
    return true;
}

void copyRobots(const google::protobuf::RepeatedPtrField<vision::DetectionRobot> &robots,
                double seen, std::vector<SeenRobot> &out)
{
    out.clear();
    for (const auto &r : robots)
        if (r.has_robot_id()) // a robot without a pattern id is nobody we can bind
            out.push_back({int(r.robot_id()), Vec2(r.x(), r.y()), r.confidence(), seen});
}

/// Adds the robots of @p before that @p now lacks and that were seen since @p since.
void keepLost(std::vector<SeenRobot> &now, const std::vector<SeenRobot> &before, double since)
{
    const std::size_t current = now.size();
    for (const SeenRobot &b : before) {
        if (b.seen < since)
            continue;
        bool found = false;
        for (std::size_t i = 0; i < current && !found; ++i)
            found = now[i].id == b.id;
        if (!found)
            now.push_back(b);
    }
}

/// The most confident detection of each robot id, over all cameras.
void mergeRobots(std::vector<SeenRobot> &into, const std::vector<SeenRobot> &seen)
{
    for (const SeenRobot &s : seen) {
        bool found = false;
        for (SeenRobot &r : into) {
            if (r.id == s.id) {
                if (s.confidence > r.confidence)
                    r = s;
                found = true;
                break;
            }
        }
        if (!found)
            into.push_back(s);
    }
}

bool setDimension(bool has, std::int32_t value, double &into)
{
    if (!has)
        return true;
    if (value <= 0 || value > Field::kMaxSize)
        return false;
    into = value;
    return true;
}

} // namespace

VisionMerger::VisionMerger() : mPacket(std::make_unique<Packet>()) {}
VisionMerger::~VisionMerger() = default;

VisionMerger::VisionMerger(const VisionMerger &other)
    : staleAfter(other.staleAfter), holdFor(other.holdFor), mPacket(std::make_unique<Packet>()),
      mCameras(other.mCameras), mPending(other.mPending), mNewest(other.mNewest),
      mPendingNewest(other.mPendingNewest), mFrame(other.mFrame), mPrevious(other.mPrevious),
      mField(other.mField), mGeometryPackets(other.mGeometryPackets)
{
}

VisionMerger &VisionMerger::operator=(const VisionMerger &other)
{
    // Everything but the parse buffer, which stays this merger's own.
    if (this != &other) {
        staleAfter = other.staleAfter;
        holdFor = other.holdFor;
        mCameras = other.mCameras;
        mPending = other.mPending;
        mNewest = other.mNewest;
        mPendingNewest = other.mPendingNewest;
        mFrame = other.mFrame;
        mPrevious = other.mPrevious;
        mField = other.mField;
        mGeometryPackets = other.mGeometryPackets;
    }
    return *this;
}

VisionMerger::Result VisionMerger::feed(QByteArrayView payload)
{
    vision::WrapperPacket &m = mPacket->message;
    if (!m.ParseFromArray(payload.data(), int(payload.size())))
        return Result::Bad;
    if (m.has_geometry() && !takeGeometry())
        return Result::Bad;
    if (!m.has_detection())
        return m.has_geometry() ? Result::Nothing : Result::Bad;
    return takeDetection();
}

bool VisionMerger::takeGeometry()
{
    const vision::GeometryFieldSize &g = mPacket->message.geometry().field();
    if (!g.has_field_length() || !g.has_field_width() || g.field_length() < Field::kMinSize ||
        g.field_width() < Field::kMinSize)
        return false;
    Field f;
    const bool ok =
        setDimension(true, g.field_length(), f.length) &&
        setDimension(true, g.field_width(), f.width) &&
        setDimension(g.has_goal_width(), g.goal_width(), f.goalWidth) &&
        setDimension(g.has_goal_depth(), g.goal_depth(), f.goalDepth) &&
        setDimension(g.has_penalty_area_depth(), g.penalty_area_depth(), f.defenseDepth) &&
        setDimension(g.has_penalty_area_width(), g.penalty_area_width(), f.defenseWidth) &&
        setDimension(g.has_center_circle_radius(), g.center_circle_radius(), f.centerRadius);
    if (!ok)
        return false;
    mField = f;
    ++mGeometryPackets;
    return true;
}

VisionMerger::Result VisionMerger::takeDetection()
{
    const vision::DetectionFrame &d = mPacket->message.detection();
    if (!d.has_camera_id() || d.camera_id() >= std::uint32_t(kMaxCameras) || !d.has_t_capture() ||
        !std::isfinite(d.t_capture()) || !saneRobots(d.robots_yellow()) ||
        !saneRobots(d.robots_blue()))
        return Result::Bad;
    for (const auto &b : d.balls())
        if (!sane(b.x()) || !sane(b.y()) || !std::isfinite(b.confidence()))
            return Result::Bad;

    if (d.t_capture() < mNewest - kClockJump) {
        // The clock went back (a simulator restarted): start afresh.
        mCameras.clear();
        mPending = 0;
        mNewest = d.t_capture();
        mFrame = {};
        mPrevious = {};
    }
    int index = 0;
    while (index < int(mCameras.size()) && mCameras[index].id != d.camera_id())
        ++index;
    const std::uint64_t bit = std::uint64_t(1) << index;
    // A packet of the next capture (a camera reporting again, or a later
    // capture time) closes the frame under way first, so that a frame
    // never mixes two captures of a camera.
    const bool closesPending =
        mPending && ((mPending & bit) || d.t_capture() > mPendingNewest + kSameCapture);
    if (closesPending)
        merge();
    if (index == int(mCameras.size()))
        mCameras.push_back({d.camera_id(), 0, {}, {}, {}});
    Camera &c = mCameras[index];
    c.tCapture = d.t_capture();
    copyRobots(d.robots_yellow(), c.tCapture, c.yellow);
    copyRobots(d.robots_blue(), c.tCapture, c.blue);
    c.balls.clear();
    for (const auto &b : d.balls())
        c.balls.push_back({0, Vec2(b.x(), b.y()), b.confidence(), c.tCapture});
    mNewest = std::max(mNewest, c.tCapture);
    mPendingNewest = closesPending || !mPending ? c.tCapture : std::max(mPendingNewest, c.tCapture);
    mPending = closesPending ? bit : mPending | bit;
    if (!complete())
        return closesPending ? Result::NewFrame : Result::Nothing;
    // Complete with this packet (the other cameras are stale): the newer
    // frame replaces the one just closed.
    merge();
    mPending = 0;
    return Result::NewFrame;
}

bool VisionMerger::complete() const
{
    for (int i = 0; i < int(mCameras.size()); ++i) {
        const bool live = mCameras[i].tCapture >= mNewest - staleAfter;
        if (live && !(mPending & (std::uint64_t(1) << i)))
            return false;
    }
    return true;
}

void VisionMerger::merge()
{
    std::swap(mPrevious, mFrame); // both keep their vectors' storage
    mFrame.tCapture = mNewest;
    mFrame.yellow.clear();
    mFrame.blue.clear();
    mFrame.ball.reset();
    mFrame.cameras = 0;
    float bestBall = -1;
    for (const Camera &c : mCameras) {
        if (c.tCapture < mNewest - staleAfter)
            continue; // stale: its robots have moved on
        ++mFrame.cameras;
        mergeRobots(mFrame.yellow, c.yellow);
        mergeRobots(mFrame.blue, c.blue);
        for (const SeenRobot &b : c.balls) {
            if (b.confidence > bestBall) {
                bestBall = b.confidence;
                mFrame.ball = b.position;
                mFrame.ballSeen = b.seen;
            }
        }
    }
    holdLost();
}

void VisionMerger::holdLost()
{
    const double since = mNewest - holdFor;
    keepLost(mFrame.yellow, mPrevious.yellow, since);
    keepLost(mFrame.blue, mPrevious.blue, since);
    if (!mFrame.ball && mPrevious.ball && mPrevious.ballSeen >= since) {
        mFrame.ball = mPrevious.ball;
        mFrame.ballSeen = mPrevious.ballSeen;
    }
}

} // namespace sc::ssl
