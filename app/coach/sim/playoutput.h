// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"

#include "engine/model/planbase.h"
#include "sim/episode/episodesource.h"

#include <vector>

namespace sc::cli {

/// What `coach play` prints (docs/cli.md, "coach play"): a line per episode
/// and a summary, as text or as JSON lines with their keys in the order
/// the documentation gives them.
class PlayOutput
{
public:
    PlayOutput(const Planbase &planbase, bool json, Io &io)
        : mPlanbase(planbase), mJson(json), mIo(io)
    {
    }

    /// Episode @p number (1-based) as it ended.
    void episode(int number, const sim::PlayedEpisode &played) const;
    /// The summary of @p played, @p wallSeconds after the first episode began.
    void summary(const std::vector<sim::PlayedEpisode> &played, double wallSeconds) const;

private:
    const Planbase &mPlanbase;
    bool mJson;
    Io &mIo;
};

} // namespace sc::cli
