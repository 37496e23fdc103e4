// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/selection/beta22.h"

#include <vector>

namespace sc {

class Coach;
class Rng;
struct PlanAssessment;

/// Thompson sampling over assessed plans (SelectionRule::Thompson).
///
/// One draw samples every record the plans read once from its Beta 2-2
/// distribution Beta(fs*s + 2, ff*f + 2), whose mode (fs*s + 1) /
/// (fs*s + ff*f + 2) is the paper's estimate (docs/formats.md, "5. Assessment and learning"); a
/// record two plans share gets one sample, as it stands for one unknown success rate. A context
/// record use samples the context record alone, not blended with its kind-wide record: the back-off
/// (blendedEstimate()) steadies a point estimate drawn from few observations, while a sample's
/// spread is what should say how few they are, and that spread is what makes an untried context get
/// tried. A plan's sampled score is the product of its samples, one per use; the plan with the best
/// sampled score is chosen (the first on a tie). With sharpening (CoachOptions::sharpen) fs and ff
/// are Coach::thompsonFactors(): the counts weigh more as the Coach remembers more plays, so the
/// spread narrows faster than the counts alone narrow it.
class ThompsonSampler
{
public:
    /// Reads the records from @p coach's memory, factors and experts.
    ThompsonSampler(const Coach &coach, const std::vector<PlanAssessment> &assessments);

    /// One draw: the index of the chosen assessment; -1 if there is none.
    int choose(Rng &rng);
    /// The share of @p samples draws each assessment wins.
    std::vector<double> estimate(int samples, Rng &rng);

private:
    struct Term
    {
        int record = -1; ///< into mRecords: the kind-wide or the context record
        int uses = 1;
    };
    int indexOf(const QString &table, const QString &key, const Coach &coach);

    Factors mFactors; ///< the draw's: Coach::thompsonFactors()
    std::vector<Beta22> mRecords;
    std::vector<std::pair<QString, QString>> mKeys; ///< table, key per record
    std::vector<std::vector<Term>> mPlans;
    std::vector<double> mSamples;
};

} // namespace sc
