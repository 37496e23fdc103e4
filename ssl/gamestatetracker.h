// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "engine/model/gamestate.h"
#include "ssl/refereestate.h"

#include <cstdint>
#include <optional>

namespace sc::ssl {

/// The game state (gamestate.h) the referee's commands put the game in,
/// seen from our team, frame by frame:
///
/// - HALT, STOP, timeouts, ball placement, goals and no message yet: play is
///   stopped (nullopt): the Coach idles.
/// - NORMAL_START and FORCE_START: running (docs/ssl.md, "Game state: set plays in a game": the
/// Coach runs
///   then, as it always did, whatever came before).
/// - PREPARE_KICKOFF_x / PREPARE_PENALTY_x: kickoff-/penalty-ours or -theirs
///   while the kick is prepared; a plan picked then goes on after the
///   NORMAL_START that lets the kick be taken.
/// - DIRECT_FREE_x / INDIRECT_FREE_x: direct-/indirect-free-ours or -theirs
///   for as long as the command lasts. The Coach is idle (docs/ssl.md) under
///   any command but NORMAL_START and FORCE_START, so a plan without a
///   gamestate condition never applies then. With @p playOnAfterFreeKick,
///   the league's rule instead: the free kick's state until the ball moves
///   (the command stays while play goes on), then running.
///
/// "The ball moves" is the rules' "in play": more than kBallMovedDistance
/// from where it was on the first frame of the free kick's command.
class GameStateTracker
{
public:
    static constexpr double kBallMovedDistance = 50; ///< mm

    explicit GameStateTracker(TeamColor ours, bool playOnAfterFreeKick = false)
        : mOurs(ours), mPlayOnAfterFreeKick(playOnAfterFreeKick)
    {
    }

    /// @p ball in any coordinates that do not change between frames.
    std::optional<GameState> update(const std::optional<RefereeState> &referee,
                                    const std::optional<Vec2> &ball);
    std::optional<GameState> state() const { return mState; }
    /// A kick-off or penalty is being prepared: the kick waits for NORMAL_START.
    bool isPreparing() const { return mPreparing; }

    /// The state a command starts, before the ball moves; nullopt for
    /// those that stop play.
    static std::optional<GameState> stateOf(int command, TeamColor ours);

private:
    void startCommand(int command);

    TeamColor mOurs;
    bool mPlayOnAfterFreeKick = false;
    std::optional<std::uint32_t> mCounter;
    int mCommand = -1;
    std::optional<GameState> mState;
    bool mWatchBall = false; ///< a set piece that ends when the ball moves
    bool mPreparing = false;
    std::optional<Vec2> mBallAtStart;
};

} // namespace sc::ssl
