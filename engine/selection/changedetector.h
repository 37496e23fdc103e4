// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QHash>
#include <QString>

namespace sc {

class CoachMemory;

/// Notices that the opponent has changed against the plans the Coach plays
/// (CoachOptions::detectChange): Page's CUSUM test on each plan's outcomes.
///
/// For every outcome of a plan whose own record (the Standard expert's)
/// predicts success with probability p0, the statistic
///     S = max(0, S + log(P(outcome | p0 * kDrop) / P(outcome | p0)))
/// grows with each failure and shrinks with each success; it crosses
/// kThreshold when the plan has lately done far worse than its record
/// says, at kDrop of it, which an opponent that stays the same makes
/// rare (a false alarm about once in several thousand outcomes of a plan).
/// Forgetting by a discount follows a change slowly because every
/// record it forgets must be played again; a detected change instead
/// shrinks every record at once (forget()), so the Coach explores again.
///
/// Only drops are tested: a plan that does better than its record is
/// played more by itself. The sums live in the running Coach, not in the
/// memory file.
class ChangeDetector
{
public:
    /// The success probability under the alternative, as a share of p0.
    static constexpr double kDrop = 0.5;
    /// Where S raises the alarm.
    static constexpr double kThreshold = 6;
    /// A plan's record needs this many observations before it is trusted.
    static constexpr double kMinObservations = 8;
    /// After a change every record keeps at most this many observations.
    static constexpr double kKeptObservations = 2;

    /// Counts one outcome of @p plan, whose record predicted @p p0 from
    /// @p observations observations; true when it raises the alarm (the
    /// sums then start again).
    bool observe(const QString &plan, double p0, double observations, bool success);
    /// Scales every record of @p memory down to kKeptObservations
    /// observations, keeping its success rate.
    static void forget(CoachMemory &memory);
    double statistic(const QString &plan) const { return mSums.value(plan); }
    void reset() { mSums.clear(); }

private:
    QHash<QString, double> mSums;
};

} // namespace sc
