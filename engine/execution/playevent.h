// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <optional>

namespace sc {

/// Why a plan under way ended, as it was seen to happen (docs/ssl.md,
/// "What the live Coach learns from"). The first group ends a plan with an
/// outcome that is learned; the second ends it with nothing learned.
enum class PlayCause
{
    // Learned.
    Goal,        ///< the ball crossed the opponents' goal line between the posts
    Completed,   ///< the last step's actions all ended well
    Intercepted, ///< an opponent took the ball during a pass or a dribble
    Saved,       ///< an opponent touched a shot
    Missed,      ///< a shot crossed the goal line outside the posts
    Out,         ///< the ball left the field otherwise
    Lost,        ///< the ball carrier lost the ball otherwise (to a teammate the plan did not want)
    Violated,    ///< the next step's conditions stayed violated after its actions had time
    Timeout,     ///< a step outlasted the step timeout while the play moved
                 // Not learned.
    Stopped,     ///< the referee stopped play
    Unchanged,   ///< the plan ended in the frame it started, or nothing moved while it ran
    Vanished,    ///< a robot bound to a role is no longer seen
    RateLimit, ///< more outcomes than can happen in a game (LiveCoachOptions::maxOutcomesPerMinute)
};

/// "goal", "intercepted", ... as in the decision lines.
QString playCauseName(PlayCause cause);
/// Whether an outcome ending this way is learned at all.
bool isLearnedCause(PlayCause cause);

} // namespace sc
