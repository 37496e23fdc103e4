// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/situation.h"
#include "ssl/refereestate.h"
#include "ssl/visionmerger.h"

#include <optional>

namespace sc::ssl {

/// The world as the Coach sees it during a game: the merged vision frames
/// and the latest referee message, turned into engine situations in
/// planbase coordinates (we attack +x).
///
/// When our goal is on +x (from `blue_team_on_positive_half` and our
/// colour) every position is turned by 180° about the centre. The field is
/// the one the geometry packets give (regions are relative to it); before
/// the first geometry the situation names no field and the planbase's
/// applies. The ball carrier is left to the engine's 200 mm rule
/// (Situation::ballCarrierIndex()). Robots are listed by id.
class WorldModel
{
public:
    enum class Input
    {
        Bad,
        Nothing,  ///< good, nothing new for the Coach
        Referee,  ///< referee() changed
        NewFrame, ///< situation() holds a new frame
    };

    explicit WorldModel(TeamColor ours) : mOurs(ours) {}

    Input feedVision(QByteArrayView payload);
    Input feedReferee(QByteArrayView payload);

    TeamColor ours() const { return mOurs; }
    /// The latest referee message; none before the first.
    const std::optional<RefereeState> &referee() const { return mReferee; }
    const Situation &situation() const { return mSituation; }
    const VisionMerger &vision() const { return mVision; }
    VisionMerger &vision() { return mVision; }
    /// Every camera and the field are known, so the Coach may decide.
    bool isComplete() const { return true; }
    bool isTurned() const { return mReferee && mReferee->ownGoalOnPositiveX(mOurs); }

private:
    void buildSituation();

    TeamColor mOurs;
    VisionMerger mVision;
    std::optional<RefereeState> mReferee;
    Situation mSituation;
};

} // namespace sc::ssl
