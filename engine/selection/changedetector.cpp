// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/changedetector.h"

#include "engine/selection/memory.h"

#include <algorithm>
#include <cmath>

namespace sc {

bool ChangeDetector::observe(const QString &plan, double p0, double observations, bool success)
{
    if (observations < kMinObservations || p0 <= 0 || p0 >= 1)
        return false;
    const double p1 = p0 * kDrop;
    const double step = success ? std::log(p1 / p0) : std::log((1 - p1) / (1 - p0));
    double &sum = mSums[plan];
    sum = std::max(0.0, sum + step);
    if (sum < kThreshold)
        return false;
    reset();
    return true;
}

void ChangeDetector::forget(CoachMemory &memory)
{
    memory.forEachRecord([](Record &record) {
        const double n = record.success + record.failure;
        if (n > kKeptObservations)
            record.discount(kKeptObservations / n);
    });
}

} // namespace sc
