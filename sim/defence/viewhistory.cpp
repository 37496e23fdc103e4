// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/defence/viewhistory.h"

namespace sc::sim {

void ViewHistory::push(const WorldView &view)
{
    if (view.time < mViews.back().time)
        mViews.clear();
    mViews.push_back(view);
    // Keep the newest view at or before time - kKeep: at() needs it.
    while (mViews.size() > 1 && mViews[1].time <= view.time - kKeep)
        mViews.pop_front();
}

const WorldView &ViewHistory::at(double time) const
{
    for (auto it = mViews.rbegin(); it != mViews.rend(); ++it)
        if (it->time <= time)
            return *it;
    return mViews.front();
}

} // namespace sc::sim
