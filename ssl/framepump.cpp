// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/framepump.h"

namespace sc::ssl {

FramePump::FramePump(TeamColor ours, Coach *coach, LiveCoachOptions options) : mWorld(ours)
{
    if (coach)
        mLive = std::make_unique<LiveCoach>(*coach, ours, options);
}

FramePump::~FramePump() = default;
FramePump::FramePump(FramePump &&) noexcept = default;

FramePump::Fed FramePump::vision(QByteArrayView payload, double t, bool decide)
{
    return fed(mWorld.feedVision(payload), t, decide);
}

FramePump::Fed FramePump::tracker(QByteArrayView payload, double t, bool decide)
{
    return fed(mWorld.feedTracker(payload), t, decide);
}

FramePump::Fed FramePump::fed(WorldModel::Input in, double t, bool decide)
{
    switch (in) {
    case WorldModel::Input::Bad:
        return Fed::Bad;
    case WorldModel::Input::NewFrame:
        return newFrame(t, decide);
    default:
        return Fed::Nothing;
    }
}

FramePump::Fed FramePump::referee(QByteArrayView payload)
{
    return mWorld.feedReferee(payload) == WorldModel::Input::Bad ? Fed::Bad : Fed::Nothing;
}

FramePump::Fed FramePump::record(const LogRecord &record, double t, bool decide)
{
    switch (LogMessageType(record.type)) {
    case LogMessageType::Vision2014:
        return vision(record.payload, t, decide);
    case LogMessageType::Referee2013:
        return referee(record.payload);
    case LogMessageType::Tracker2020:
        return mWorld.usesTracker() ? tracker(record.payload, t, decide) : Fed::Nothing;
    default:
        return Fed::Nothing;
    }
}

FramePump::Fed FramePump::newFrame(double t, bool decide)
{
    mFrame.index = mFrames++;
    mFrame.t = t;
    mFrame.situation = mWorld.situation();
    mFrame.referee = mWorld.referee();
    mFrame.turn = mWorld.turn();
    mFrame.complete = mWorld.isComplete();
    if (mLive && decide) {
        mFrame.decision = mLive->update(t, mFrame.situation, mFrame.referee, mFrame.complete);
        mFrame.situation.gameState = mFrame.decision.gameState.value_or(GameState::Running);
    }
    return Fed::Frame;
}

} // namespace sc::ssl
