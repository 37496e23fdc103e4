// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/selection/beta22.h"

#include <QString>

#include <cstdint>
#include <optional>

namespace sc {

/// How the Coach chooses among the assessed plans.
enum class SelectionRule
{
    /// The paper (§4.3): a draw in proportion to the scores.
    Proportional,
    /// Thompson sampling: every record's Beta(fs*s + 2, ff*f + 2) is sampled
    /// once, a plan's sampled score is the product of its samples, the best
    /// sampled score is chosen.
    Thompson,
    /// Always the plan with the highest score (the product of the modes);
    /// the first in planbase order on a tie. For comparison: it never explores.
    GreedyMode
};

/// "proportional", "thompson", "greedy-mode".
QString selectionRuleName(SelectionRule rule);
std::optional<SelectionRule> parseSelectionRule(QStringView text);

/// Everything that changes how the Coach assesses, chooses and learns. The
/// defaults are the paper's method exactly (docs/formats.md, "5. Assessment and learning"):
/// proportional draw, one record per action kind, no forgetting.
struct CoachOptions
{
    /// How many observations a context record needs before it weighs as
    /// much as the kind-wide record: w = n / (n + kContextStrength).
    static constexpr double kContextStrength = 4;
    /// Thompson draws used to estimate the selection probabilities shown.
    static constexpr int kDefaultSamples = 1000;
    /// The preset's sharpening: chosen over 2000 seeds (docs/adaptation.md).
    static constexpr double kAdaptiveSharpen = 100;

    Factors factors;
    SelectionRule selection = SelectionRule::Proportional;
    /// Records keyed by action kind and region as well (see actioncontext.h),
    /// backing off to the kind-wide record while they have few observations.
    bool context = false;
    /// Forgetting: at each update a record's counts are first multiplied by
    /// this (0 < discount <= 1; 1 keeps every count, the paper).
    double discount = 1;
    /// Change detection (changedetector.h): when a plan's outcomes fall far
    /// below its record, every record is shrunk so the Coach explores again.
    bool detectChange = false;
    /// Thompson, sharpening with experience (0 = off): a draw weighs every
    /// count by thompsonWeight(n), n the plays the Coach remembers, so it
    /// explores widely while it knows little and commits as it learns.
    double sharpen = 0;
    /// Thompson: draws behind each shown probability, and their seed.
    int samples = kDefaultSamples;
    std::uint64_t sampleSeed = 1;

    /// The preset `--adaptive`: the combination the adaptation benchmark
    /// found best (docs/adaptation.md): thompson, context, change detection
    /// and sharpening over 100 plays; factors 1, no discount.
    static CoachOptions adaptive();
    /// The weight of a count in a Thompson draw after @p plays remembered:
    /// (sharpen + plays) / (2 sharpen), half before the first play, the
    /// factors' own after `sharpen` plays, twice after 3 `sharpen`; 1 when
    /// sharpening is off.
    double thompsonWeight(double plays) const
    {
        return sharpen > 0 ? (sharpen + plays) / (2 * sharpen) : 1;
    }
    bool isPaper() const
    {
        return selection == SelectionRule::Proportional && !context && discount == 1 &&
               !detectChange;
    }
};

} // namespace sc
