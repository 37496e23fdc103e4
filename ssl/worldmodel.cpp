// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/worldmodel.h"

#include <algorithm>

namespace sc::ssl {

namespace {

void toRobots(const std::vector<SeenRobot> &seen, double sign, std::vector<Robot> &out)
{
    out.clear();
    for (const SeenRobot &s : seen)
        out.push_back({s.id, s.position * sign, 0});
    // By id, so that a robot keeps its index from frame to frame while the
    // same robots are seen (the Executor binds roles to indices).
    std::sort(out.begin(), out.end(), [](const Robot &a, const Robot &b) { return a.id < b.id; });
}

} // namespace

WorldModel::Input WorldModel::feedVision(QByteArrayView payload)
{
    switch (mVision.feed(payload)) {
    case VisionMerger::Result::Bad:
        return Input::Bad;
    case VisionMerger::Result::Nothing:
        return Input::Nothing;
    case VisionMerger::Result::NewFrame:
        break;
    }
    buildSituation();
    return Input::NewFrame;
}

WorldModel::Input WorldModel::feedReferee(QByteArrayView payload)
{
    std::optional<RefereeState> state = RefereeState::parse(payload);
    if (!state)
        return Input::Bad;
    mReferee = std::move(state);
    return Input::Referee;
}

void WorldModel::buildSituation()
{
    const MergedFrame &f = mVision.frame();
    const double sign = isTurned() ? -1.0 : 1.0;
    mSituation.field = mVision.field();
    if (f.ball)
        mSituation.ball = *f.ball * sign;
    else
        mSituation.ball.reset();
    const bool blue = mOurs == TeamColor::Blue;
    toRobots(blue ? f.blue : f.yellow, sign, mSituation.own);
    toRobots(blue ? f.yellow : f.blue, sign, mSituation.opponents);
    mSituation.ballCarrierId.reset();
}

} // namespace sc::ssl
