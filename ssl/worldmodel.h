// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/situation.h"
#include "ssl/fieldturn.h"
#include "ssl/refereestate.h"
#include "ssl/visionmerger.h"

#include <QStringList>

#include <optional>
#include <string>

namespace sc::ssl {

/// The game as vision and the referee show it, made into the engine's
/// Situation: the merged vision frames (or the tracker's frames) and the
/// latest referee message, one Situation per frame in planbase coordinates
/// (we attack +x). It makes no engine World: the Coach prepares that from
/// the Situation (Coach::prepare), as for any other situation.
///
/// When our goal is on +x (from `blue_team_on_positive_half` and our
/// colour) every position is turned by 180° about the centre (turn(),
/// FieldTurn). The field is
/// the one the geometry packets give (regions are relative to it), else
/// the one setField() gave; before either the situation names no field
/// and the planbase's applies. The ball carrier is left to the engine's
/// 200 mm rule (Situation::ballCarrierIndex()). Robots are listed by id.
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

    /// What the tracker input left out, by reason.
    struct TrackerCounts
    {
        std::int64_t frames = 0;            ///< tracked frames taken
        std::int64_t droppedDetections = 0; ///< NaN or impossible robots and balls, no team
        std::int64_t otherSource = 0;       ///< frames of a second tracker (another uuid)
    };

    explicit WorldModel(TeamColor ours) : mOurs(ours) {}

    Input feedVision(QByteArrayView payload);
    Input feedReferee(QByteArrayView payload);
    /// One `TrackerWrapperPacket` (positions in metres): a frame per tracked
    /// frame, as vision gives, robots by id and turned alike. Once a tracker
    /// is used (useTracker()), vision packets give the geometry only.
    Input feedTracker(QByteArrayView payload);
    /// The frames come from a tracker: vision detections are not merged.
    void useTracker(bool use) { mVision.setGeometryOnly(use); }
    bool usesTracker() const { return mVision.isGeometryOnly(); }

    /// The field to use until a geometry packet gives one (the planbase's).
    void setField(const Field &field);
    /// The geometry's field, else setField()'s; none before either.
    const std::optional<Field> &field() const { return mVision.field() ? mVision.field() : mGiven; }
    /// Increments whenever field() changes (a geometry packet or setField()).
    int fieldRevision() const { return mFieldRevision; }
    /// Every camera seen (VisionMerger::camerasComplete(), or a tracker's
    /// frames) and the field known: the Coach may decide on situation().
    bool isComplete() const;
    /// One-time warnings that arose since the last call (a second vision
    /// sender, an unknown referee command, a second tracker), each kind once.
    QStringList takeWarnings();
    /// Referee messages whose command this protocol version does not name.
    std::int64_t unknownCommands() const { return mUnknownCommands; }
    const TrackerCounts &trackerCounts() const { return mTracker; }

    TeamColor ours() const { return mOurs; }
    /// The latest referee message; none before the first.
    const std::optional<RefereeState> &referee() const { return mReferee; }
    const Situation &situation() const { return mSituation; }
    const VisionMerger &vision() const { return mVision; }
    VisionMerger &vision() { return mVision; }
    /// Vision to planbase coordinates: turned while our goal is on +x.
    FieldTurn turn() const { return {mReferee && mReferee->ownGoalOnPositiveX(mOurs)}; }

private:
    void buildSituation(const std::vector<SeenRobot> &yellow, const std::vector<SeenRobot> &blue,
                        const std::optional<Vec2> &ball);
    void noteField();
    bool takeTracked(std::optional<Vec2> &ball);

    TeamColor mOurs;
    VisionMerger mVision;
    std::optional<RefereeState> mReferee;
    Situation mSituation;
    std::optional<Field> mGiven;
    std::optional<Field> mLastField; ///< field() when fieldRevision() last moved
    int mFieldRevision = 0;
    int mVisionWarnings = 0; ///< of mVision.warnings(), those taken
    QStringList mWarnings;
    std::int64_t mUnknownCommands = 0;
    TrackerCounts mTracker;
    std::string mTrackerUuid;              ///< the first tracker's
    std::vector<SeenRobot> mTrackedYellow; ///< reused for each tracked frame
    std::vector<SeenRobot> mTrackedBlue;
};

} // namespace sc::ssl
