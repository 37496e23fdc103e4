// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/situation.h"
#include "ssl/fieldturn.h"
#include "ssl/livecoach.h"
#include "ssl/refereestate.h"

#include <optional>

namespace sc::ssl {

/// One merged frame of a game or a log as the Coach saw it: what
/// `coach replay`, `coach live` and the Strategist's Live mode all hand on
/// (FramePump makes it).
struct Frame
{
    int index = -1; ///< merged frames before this one
    double t = 0;   ///< s since the first record of the log, or since listening
    /// In planbase coordinates (we attack +x); its game state is the one the
    /// Coach played in (running while play is stopped).
    Situation situation;
    std::optional<RefereeState> referee;
    /// How the world was turned from vision coordinates into the
    /// situation's (by 180° while our goal is on +x).
    FieldTurn turn;
    /// Every camera and the field are known (WorldModel::isComplete()).
    bool complete = true;
    /// The Coach's decision on this frame; empty when no Coach runs.
    LiveDecision decision;
};

} // namespace sc::ssl
