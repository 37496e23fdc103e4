// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/robotcommand.h"

#include <deque>

namespace sc::sim {

/// The last few seconds of world views, so that each defender can react to
/// the world as it was its reaction time ago.
class ViewHistory
{
public:
    /// s kept behind the newest view: the longest reaction a file may give, and a margin.
    static constexpr double kKeep = 2.5;

    explicit ViewHistory(const WorldView &start) { mViews.push_back(start); }
    /// Adds @p view (times must not decrease; an earlier one restarts the
    /// history) and forgets views no reaction can reach any more.
    void push(const WorldView &view);
    /// The newest view at or before @p time; the oldest kept if none is.
    const WorldView &at(double time) const;
    const WorldView &newest() const { return mViews.back(); }

private:
    std::deque<WorldView> mViews; ///< never empty, times ascending
};

} // namespace sc::sim
