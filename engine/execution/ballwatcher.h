// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/situation.h"

#include <optional>
#include <vector>

namespace sc {

/// Who has the ball and where it went, frame by frame: the observed events
/// a plan's outcome is judged by (PlanRun). Positions in planbase
/// coordinates: we attack +x.
///
/// A robot holds the ball when it is the robot of either team nearest to it
/// within Situation::kBallCarrierDistance (the 200 mm rule of the ball
/// carrier, applied to both teams; an own robot wins a tie) and the ball
/// moves with it: their speeds, each over the last kVelocityWindow, differ
/// by less than kControlSpeed. A ball that flies past a robot is nobody's;
/// one that a robot stops, traps or dribbles is its. A frame without a ball
/// keeps the holder (the ball under a dribbler, occluded).
/// The ball leaves the field when its centre is past a line by more than
/// its radius: through the opponents' goal (between the posts at +x), wide
/// of it (over the goal line at +x outside the posts), or anywhere else.
class BallWatcher
{
public:
    static constexpr double kBallRadius = 21.5;    ///< mm, the league's golf ball
    static constexpr double kVelocityWindow = 0.1; ///< s: vision noise averages out over it
    static constexpr double kControlSpeed = 1000;  ///< mm/s, ball relative to its holder

    struct Holder
    {
        enum class Team
        {
            Nobody,
            Own,
            Opponent
        };
        Team team = Team::Nobody;
        int id = -1;

        bool isOwn(int robotId) const { return team == Team::Own && id == robotId; }
        bool operator==(const Holder &) const = default;
    };

    enum class Exit
    {
        None,
        Goal,     ///< into the opponents' goal
        WideGoal, ///< over the opponents' goal line outside the posts
        Out       ///< over any other line
    };

    /// What changed on one frame.
    struct Change
    {
        bool holderChanged = false;
        Exit exit = Exit::None; ///< set on the frame the ball left the field
        /// An opponent touched the ball since the last frame while no own
        /// robot held it (touched()): a ball it deflected is not ours any more.
        bool opponentTouched = false;
    };

    /// Starts watching from @p situation at @p t (s; no change is reported
    /// for it; the ball's holder there is the nearest robot).
    void reset(double t, const Situation &situation, const Field &field);
    Change update(double t, const Situation &situation, const Field &field);
    /// Robot @p by touched the ball since the last frame. Vision cannot see
    /// a touch that does not stop the ball (a shot the keeper deflects); a
    /// world that knows its contacts (the physics simulator) says so here,
    /// and the next update() reports it.
    void touched(const Holder &by);

    const Holder &holder() const { return mHolder; }
    /// The own robot that held the ball last (-1: none since reset()).
    int lastOwnHolder() const { return mLastOwn; }
    bool isOut() const { return mOut; }

    /// The nearest robot within the 200 mm rule, regardless of speeds.
    static Holder holderOf(const Situation &situation);
    static Exit exitOf(const Vec2 &ball, const Field &field);

private:
    struct Seen
    {
        double t = 0;
        Situation situation;
    };
    /// Whether the ball moves with @p holder between the oldest frame kept and @p now.
    bool movesWith(const Holder &holder, const Seen &now) const;
    Holder controlledHolder(const Seen &now) const;

    std::vector<Seen> mHistory; ///< frames of the last kVelocityWindow, oldest first
    Holder mHolder;
    int mLastOwn = -1;
    bool mOut = false;
    bool mOpponentTouched = false; ///< touched() since the last update()
};

} // namespace sc
