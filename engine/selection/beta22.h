// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/selection/memory.h"

#include <utility>

namespace sc {

/// Success and failure factors: how much one observed success or failure
/// weighs when assessing (docs/formats.md, "5. Assessment and learning"). They are applied, never
/// stored.
struct Factors
{
    double success = 1;
    double failure = 1;
};

/// The Beta 2-2 distribution of one expert record: Beta(fs*s + 2, ff*f + 2),
/// a Beta distribution with one fair success and one fair failure added
/// to the prior (paper §4.2). Its mode is the expert's estimate.
class Beta22
{
public:
    Beta22(Record record, Factors factors = {})
        : mSuccess(factors.success * double(record.success)),
          mFailure(factors.failure * double(record.failure))
    {
    }

    double alpha() const { return mSuccess + 2; }
    double beta() const { return mFailure + 2; }

    /// (fs*s + 1) / (fs*s + ff*f + 2): the estimate the experts use.
    double mode() const { return (mSuccess + 1) / (mSuccess + mFailure + 2); }
    double mean() const { return alpha() / (alpha() + beta()); }
    /// Probability density at @p x in [0, 1] (for plotting how sure the expert is).
    double density(double x) const;
    /// Regularised incomplete beta function: P(X <= x).
    double cdf(double x) const;
    /// Inverse of cdf() by bisection on [0, 1], good to 1e-10.
    double quantile(double p) const;
    /// Equal-tailed credible interval holding @p mass of the probability.
    std::pair<double, double> credibleInterval(double mass = 0.9) const;

private:
    double mSuccess;
    double mFailure;
};

/// The regularised incomplete beta function I_x(a, b), a, b > 0.
double regularizedIncompleteBeta(double a, double b, double x);

} // namespace sc
