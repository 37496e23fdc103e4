// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/gamestatetracker.h"

namespace sc::ssl {

namespace {

// Referee.Command values (ssl/proto/ssl_referee.proto, Referee.Command).
enum Command
{
    kNormalStart = 2,
    kForceStart = 3,
    kPrepareKickoffYellow = 4,
    kPreparePenaltyYellow = 6,
    kDirectFreeYellow = 8,
    kIndirectFreeYellow = 10,
    kIndirectFreeBlue = 11
};

/// Commands 4-11 come in pairs, yellow's even, blue's odd.
bool isOurs(int command, TeamColor ours)
{
    return (command % 2 == 0) == (ours == TeamColor::Yellow);
}

} // namespace

std::optional<GameState> GameStateTracker::stateOf(int command, TeamColor ours)
{
    if (command == kNormalStart || command == kForceStart)
        return GameState::Running;
    if (command < kPrepareKickoffYellow || command > kIndirectFreeBlue)
        return std::nullopt;
    const bool our = isOurs(command, ours);
    switch ((command - kPrepareKickoffYellow) / 2 * 2 + kPrepareKickoffYellow) {
    case kPrepareKickoffYellow:
        return our ? GameState::KickoffOurs : GameState::KickoffTheirs;
    case kPreparePenaltyYellow:
        return our ? GameState::PenaltyOurs : GameState::PenaltyTheirs;
    case kDirectFreeYellow:
        return our ? GameState::DirectFreeOurs : GameState::DirectFreeTheirs;
    default:
        return our ? GameState::IndirectFreeOurs : GameState::IndirectFreeTheirs;
    }
}

void GameStateTracker::startCommand(int command)
{
    mState = stateOf(command, mOurs);
    mPreparing = command >= kPrepareKickoffYellow && command < kDirectFreeYellow;
    // A free kick is taken under its own command, which stays while play
    // goes on: by the league's rule it ends as the ball moves. A kick-off or
    // penalty is taken after NORMAL_START, which is running play (docs/ssl.md,
    // "Game state: set plays in a game").
    mWatchBall =
        mPlayOnAfterFreeKick && command >= kDirectFreeYellow && command <= kIndirectFreeBlue;
    mBallAtStart.reset();
}

std::optional<GameState> GameStateTracker::update(const std::optional<RefereeState> &referee,
                                                  const std::optional<Vec2> &ball)
{
    if (!referee) {
        mState.reset();
        mPreparing = false;
        return mState;
    }
    // A new command is a new counter (the same command may come again).
    if (referee->commandCounter != mCounter || referee->command != mCommand) {
        mCounter = referee->commandCounter;
        mCommand = referee->command;
        startCommand(referee->command);
    }
    if (mWatchBall && ball) {
        if (!mBallAtStart) {
            mBallAtStart = *ball;
        } else if ((*ball - *mBallAtStart).squaredNorm() >
                   kBallMovedDistance * kBallMovedDistance) {
            mState = GameState::Running;
            mWatchBall = false;
        }
    }
    return mState;
}

} // namespace sc::ssl
