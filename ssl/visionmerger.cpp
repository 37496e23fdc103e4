// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/visionmerger.h"

#include "ssl_vision_wrapper.pb.h"

#include <algorithm>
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
    std::optional<std::uint32_t> frame; ///< the last frame number taken
    std::int64_t accepted = 0;          ///< packets taken
    std::uint32_t altFrame = 0;         ///< frame numbers off its sequence:
    int altPackets = 0;                 ///< how many in a row
    std::int64_t altAccepted = 0;       ///< accepted when they began
    std::vector<SeenRobot> yellow;
    std::vector<SeenRobot> blue;
    std::vector<SeenRobot> balls; ///< id unused
};

namespace {

bool sane(double v)
{
    return std::isfinite(v) && std::abs(v) <= Field::kMaxSize;
}

bool saneDetection(double x, double y, float confidence)
{
    return sane(x) && sane(y) && confidence >= 0 && confidence <= 1; // NaN fails both
}

/// The robots of @p robots that make sense; the others are counted in @p dropped.
void copyRobots(const google::protobuf::RepeatedPtrField<vision::DetectionRobot> &robots,
                double seen, std::vector<SeenRobot> &out, std::int64_t &dropped)
{
    out.clear();
    for (const auto &r : robots) {
        if (!saneDetection(r.x(), r.y(), r.confidence()))
            ++dropped;
        else if (r.has_robot_id()) // a robot without a pattern id is nobody we can bind
            out.push_back({int(r.robot_id()), Vec2(r.x(), r.y()), r.confidence(), seen});
    }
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

VisionMerger::VisionMerger(const VisionMerger &other) : mPacket(std::make_unique<Packet>())
{
    *this = other;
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
        mLastNewCamera = other.mLastNewCamera;
        mAccepted = other.mAccepted;
        mAlt = other.mAlt;
        mFrame = other.mFrame;
        mPrevious = other.mPrevious;
        mField = other.mField;
        mCalibrated = other.mCalibrated;
        mGeometryPackets = other.mGeometryPackets;
        mFieldRevision = other.mFieldRevision;
        mGeometryOnly = other.mGeometryOnly;
        mFiltering = other.mFiltering;
        mFilter = other.mFilter;
        mCounts = other.mCounts;
        mWarnings = other.mWarnings;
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
    const vision::GeometryData &data = mPacket->message.geometry();
    const vision::GeometryFieldSize &g = data.field();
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
    if (mField != f)
        ++mFieldRevision;
    mField = f;
    mCalibrated.clear();
    for (const auto &c : data.calib())
        if (c.has_camera_id() && c.camera_id() < std::uint32_t(kMaxCameras) &&
            std::find(mCalibrated.begin(), mCalibrated.end(), c.camera_id()) == mCalibrated.end())
            mCalibrated.push_back(c.camera_id());
    ++mGeometryPackets;
    return true;
}

int VisionMerger::cameraIndex(std::uint32_t id) const
{
    int index = 0;
    while (index < int(mCameras.size()) && mCameras[index].id != id)
        ++index;
    return index;
}

VisionMerger::Result VisionMerger::takeDetection()
{
    const vision::DetectionFrame &d = mPacket->message.detection();
    if (!d.has_camera_id() || d.camera_id() >= std::uint32_t(kMaxCameras) || !d.has_t_capture() ||
        !std::isfinite(d.t_capture()) || d.robots_yellow_size() > kMaxRobots ||
        d.robots_blue_size() > kMaxRobots)
        return Result::Bad;
    if (mGeometryOnly)
        return Result::Nothing;
    int index = cameraIndex(d.camera_id());
    if (!onClock(index)) {
        if (!takeOffClock(index))
            return Result::Nothing;
        index = cameraIndex(d.camera_id()); // a restart forgot the cameras
    }
    // A packet of the next capture (a camera reporting again, or a later
    // capture time) closes the frame under way first, so that a frame
    // never mixes two captures of a camera.
    const std::uint64_t bit = std::uint64_t(1) << index;
    const bool closesPending =
        mPending && ((mPending & bit) || d.t_capture() > mPendingNewest + kSameCapture);
    if (closesPending)
        merge();
    takeCamera(index, closesPending);
    if (!complete())
        return closesPending ? Result::NewFrame : Result::Nothing;
    // Complete with this packet (the other cameras are stale): the newer
    // frame replaces the one just closed.
    merge();
    mPending = 0;
    return Result::NewFrame;
}

void VisionMerger::takeCamera(int index, bool closesPending)
{
    const vision::DetectionFrame &d = mPacket->message.detection();
    if (index == int(mCameras.size())) {
        mCameras.push_back({});
        mCameras.back().id = d.camera_id();
        mLastNewCamera = d.t_capture();
    }
    Camera &c = mCameras[index];
    c.tCapture = d.t_capture();
    if (d.has_frame_number())
        c.frame = d.frame_number();
    ++c.accepted;
    ++mAccepted;
    copyRobots(d.robots_yellow(), c.tCapture, c.yellow, mCounts.droppedDetections);
    copyRobots(d.robots_blue(), c.tCapture, c.blue, mCounts.droppedDetections);
    c.balls.clear();
    for (const auto &b : d.balls()) {
        if (saneDetection(b.x(), b.y(), b.confidence()))
            c.balls.push_back({0, Vec2(b.x(), b.y()), b.confidence(), c.tCapture});
        else
            ++mCounts.droppedDetections;
    }
    const std::uint64_t bit = std::uint64_t(1) << index;
    mNewest = std::max(mNewest, c.tCapture);
    mPendingNewest = closesPending || !mPending ? c.tCapture : std::max(mPendingNewest, c.tCapture);
    mPending = closesPending ? bit : mPending | bit;
}

bool VisionMerger::onClock(int index) const
{
    if (mAccepted == 0)
        return true; // the first packet sets the clock
    const double t = mPacket->message.detection().t_capture();
    if (std::abs(t - mNewest) > kOffClock)
        return false;
    return index == int(mCameras.size()) || !frameOffSequence(mCameras[index]);
}

bool VisionMerger::frameOffSequence(const Camera &c) const
{
    const vision::DetectionFrame &d = mPacket->message.detection();
    if (!d.has_frame_number() || !c.frame)
        return false;
    if (d.frame_number() < *c.frame)
        return true;
    const double allowed = 2 + kMaxFrameRate * std::max(0.0, d.t_capture() - c.tCapture);
    return double(d.frame_number() - *c.frame) > allowed;
}

bool VisionMerger::takeOffClock(int index)
{
    const double t = mPacket->message.detection().t_capture();
    if (std::abs(t - mNewest) <= kOffClock)
        return takeRenumbered(mCameras[index]);
    if (mAlt.packets > 0 && std::abs(t - mAlt.last) <= kOffClock) {
        ++mAlt.packets;
        mAlt.last = std::max(mAlt.last, t);
    } else {
        mAlt = {t, t, 1, t, 0, mAccepted};
    }
    if (mAlt.quietAccepted != mAccepted) // our clock went on in between
        mAlt.quietPackets = 0;
    if (mAlt.quietPackets == 0) {
        mAlt.quietFirst = t;
        mAlt.quietAccepted = mAccepted;
    }
    ++mAlt.quietPackets;
    if (mAlt.quietPackets >= kRestartPackets && mAlt.last - mAlt.quietFirst >= kRestartSpan) {
        restart(); // ours is silent, the new clock holds: a restarted source
        return true;
    }
    if (mAlt.packets >= kRestartPackets && mAlt.last - mAlt.first >= kRestartSpan) {
        secondSender();
        return false;
    }
    ++mCounts.offClock;
    return false;
}

bool VisionMerger::takeRenumbered(Camera &c)
{
    const std::uint32_t f = mPacket->message.detection().frame_number();
    const bool continues = c.altPackets > 0 && f >= c.altFrame && f - c.altFrame <= kMaxFrameRate;
    if (!continues) {
        c.altPackets = 0;
        c.altAccepted = c.accepted;
    }
    c.altFrame = f;
    if (++c.altPackets < kRestartPackets) {
        ++mCounts.offClock;
        return false;
    }
    if (c.accepted != c.altAccepted) {
        secondSender(); // the camera's own sequence went on in between
        return false;
    }
    // The camera numbers its frames anew (its source restarted).
    c.frame.reset();
    c.altPackets = 0;
    return true;
}

void VisionMerger::secondSender()
{
    if (mCounts.otherSender++ == 0)
        mWarnings.append(QStringLiteral(
            "a second sender on the vision group (two interleaved clocks or frame sequences of one "
            "camera): its packets are ignored, the first sender's stream is kept"));
}

void VisionMerger::restart()
{
    mCameras.clear();
    mPending = 0;
    mNewest = -1e300;
    mPendingNewest = -1e300;
    mAccepted = 0;
    mAlt = {};
    mFrame = {};
    mPrevious = {};
    mFilter.clear();
    ++mCounts.restarts;
}

bool VisionMerger::camerasComplete() const
{
    if (mAccepted == 0)
        return false;
    const double quiet = mNewest - mLastNewCamera;
    if (mCalibrated.empty())
        return quiet >= kDiscovery;
    for (std::uint32_t id : mCalibrated)
        if (cameraIndex(id) == int(mCameras.size()))
            return quiet >= kDiscoveryLimit; // a calibrated camera that never sends
    return true;
}

bool VisionMerger::complete() const
{
    for (int i = 0; i < int(mCameras.size()); ++i) {
        if (isLive(mCameras[i]) && !(mPending & (std::uint64_t(1) << i)))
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
        if (!isLive(c))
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
    if (mFiltering)
        filterFrame();
    holdLost();
}

bool VisionMerger::isLive(const Camera &c) const
{
    return c.tCapture >= mNewest - staleAfter;
}

void VisionMerger::filterFrame()
{
    mFilter.begin(mNewest);
    filterTeam(0, mFrame.yellow);
    filterTeam(1, mFrame.blue);
    mScratch.clear();
    if (mFrame.ball)
        mScratch.push_back(*mFrame.ball); // the most confident first
    for (const Camera &c : mCameras)
        if (isLive(c))
            for (const SeenRobot &b : c.balls)
                if (!mFrame.ball || b.position != *mFrame.ball)
                    mScratch.push_back(b.position);
    if (mScratch.empty())
        mFrame.ballSeen = mPrevious.ballSeen;
    mFrame.ball = mFilter.ball(mScratch);
}

void VisionMerger::filterTeam(int team, std::vector<SeenRobot> &robots)
{
    for (SeenRobot &r : robots) {
        mScratch.clear();
        for (const Camera &c : mCameras)
            if (isLive(c))
                for (const SeenRobot &s : team == 1 ? c.blue : c.yellow)
                    if (s.id == r.id)
                        mScratch.push_back(s.position);
        r.position = mFilter.robot(team, r.id, mScratch);
    }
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
