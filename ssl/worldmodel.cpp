// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/worldmodel.h"

#include "ssl_tracker.pb.h"

#include <algorithm>
#include <cmath>

namespace sc::ssl {

namespace {

void toRobots(const std::vector<SeenRobot> &seen, FieldTurn turn, std::vector<Robot> &out)
{
    out.clear();
    for (const SeenRobot &s : seen)
        out.push_back({s.id, turn.toPlanbase(s.position), 0});
    // By id, so that a robot keeps its index from frame to frame while the
    // same robots are seen (the Executor binds roles to indices).
    std::sort(out.begin(), out.end(), [](const Robot &a, const Robot &b) { return a.id < b.id; });
}

/// A tracker position (m) in vision coordinates (mm); nullopt when impossible.
std::optional<Vec2> fromMetres(bool has, float x, float y)
{
    const Vec2 p = Vec2(x, y) * 1000.0;
    if (!has || !std::isfinite(p.x()) || !std::isfinite(p.y()) ||
        std::abs(p.x()) > Field::kMaxSize || std::abs(p.y()) > Field::kMaxSize)
        return std::nullopt;
    return p;
}

/// One message object per thread, reused, as for the referee.
tracker::TrackerWrapperPacket &trackerMessage()
{
    thread_local tracker::TrackerWrapperPacket message;
    return message;
}

bool hasId(const std::vector<SeenRobot> &robots, int id)
{
    return std::any_of(robots.begin(), robots.end(),
                       [id](const SeenRobot &r) { return r.id == id; });
}

} // namespace

WorldModel::Input WorldModel::feedVision(QByteArrayView payload)
{
    const VisionMerger::Result result = mVision.feed(payload);
    noteField();
    switch (result) {
    case VisionMerger::Result::Bad:
        return Input::Bad;
    case VisionMerger::Result::Nothing:
        return Input::Nothing;
    case VisionMerger::Result::NewFrame:
        break;
    }
    const MergedFrame &f = mVision.frame();
    buildSituation(f.yellow, f.blue, f.ball);
    return Input::NewFrame;
}

WorldModel::Input WorldModel::feedReferee(QByteArrayView payload)
{
    std::optional<RefereeState> state = RefereeState::parse(payload);
    if (!state)
        return Input::Bad;
    if (!state->isKnownCommand() && mUnknownCommands++ == 0)
        mWarnings.append(QStringLiteral("unknown referee command %1 (a newer game controller?): "
                                        "taken as play stopped")
                             .arg(state->command));
    mReferee = std::move(state);
    return Input::Referee;
}

WorldModel::Input WorldModel::feedTracker(QByteArrayView payload)
{
    tracker::TrackerWrapperPacket &message = trackerMessage();
    if (!message.ParseFromArray(payload.data(), int(payload.size())) ||
        !message.has_tracked_frame() || !message.tracked_frame().has_timestamp() ||
        !std::isfinite(message.tracked_frame().timestamp()) ||
        message.tracked_frame().robots_size() > 2 * VisionMerger::kMaxRobots)
        return Input::Bad;
    if (mTrackerUuid.empty()) {
        mTrackerUuid = message.uuid();
    } else if (message.uuid() != mTrackerUuid) {
        if (mTracker.otherSource++ == 0)
            mWarnings.append(QStringLiteral("a second tracker (uuid %1) on the tracker group: its "
                                            "frames are ignored, the first one's are kept")
                                 .arg(QString::fromStdString(message.uuid())));
        return Input::Nothing;
    }
    std::optional<Vec2> ball;
    if (!takeTracked(ball))
        return Input::Bad;
    ++mTracker.frames;
    buildSituation(mTrackedYellow, mTrackedBlue, ball);
    return Input::NewFrame;
}

bool WorldModel::takeTracked(std::optional<Vec2> &ball)
{
    const tracker::TrackedFrame &f = trackerMessage().tracked_frame();
    mTrackedYellow.clear();
    mTrackedBlue.clear();
    for (const tracker::TrackedRobot &r : f.robots()) {
        const std::optional<Vec2> p = fromMetres(r.has_pos(), r.pos().x(), r.pos().y());
        const tracker::RobotId &id = r.robot_id();
        const bool team = id.team() == tracker::YELLOW || id.team() == tracker::BLUE;
        auto &into = id.team() == tracker::BLUE ? mTrackedBlue : mTrackedYellow;
        if (!p || !id.has_id() || !team || hasId(into, int(id.id()))) {
            ++mTracker.droppedDetections;
            continue;
        }
        into.push_back({int(id.id()), *p, r.has_visibility() ? r.visibility() : 1.0f, 0});
    }
    if (int(mTrackedYellow.size()) > VisionMerger::kMaxRobots ||
        int(mTrackedBlue.size()) > VisionMerger::kMaxRobots)
        return false;
    float best = -1;
    for (const tracker::TrackedBall &b : f.balls()) {
        const std::optional<Vec2> p = fromMetres(b.has_pos(), b.pos().x(), b.pos().y());
        const float visibility = b.has_visibility() ? b.visibility() : 1.0f;
        if (!p || !(visibility >= 0)) {
            ++mTracker.droppedDetections;
        } else if (visibility > best) {
            best = visibility;
            ball = p;
        }
    }
    return true;
}

void WorldModel::setField(const Field &field)
{
    mGiven = field;
    noteField();
}

void WorldModel::noteField()
{
    if (field() == mLastField)
        return;
    mLastField = field();
    ++mFieldRevision;
}

bool WorldModel::isComplete() const
{
    return field() && (mTracker.frames > 0 || mVision.camerasComplete());
}

QStringList WorldModel::takeWarnings()
{
    QStringList out;
    const QStringList &vision = mVision.warnings();
    for (; mVisionWarnings < vision.size(); ++mVisionWarnings)
        out.append(vision[mVisionWarnings]);
    out.append(mWarnings);
    mWarnings.clear();
    return out;
}

void WorldModel::buildSituation(const std::vector<SeenRobot> &yellow,
                                const std::vector<SeenRobot> &blue, const std::optional<Vec2> &ball)
{
    const FieldTurn turn = this->turn();
    mSituation.field = field();
    if (ball)
        mSituation.ball = turn.toPlanbase(*ball);
    else
        mSituation.ball.reset();
    const bool ourBlue = mOurs == TeamColor::Blue;
    toRobots(ourBlue ? blue : yellow, turn, mSituation.own);
    toRobots(ourBlue ? yellow : blue, turn, mSituation.opponents);
    mSituation.ballCarrierId.reset();
}

} // namespace sc::ssl
