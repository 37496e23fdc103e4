// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/selection/rng.h"

namespace sc {

/// Random variates on the project's Rng, so that a seed gives the same
/// numbers on every platform (the standard library's distributions differ
/// between implementations). They use only +, *, /, sqrt, log and (for a
/// Gamma shape below 1) pow, which IEEE 754 libraries agree on in practice.

/// A standard normal variate (Marsaglia's polar method).
double sampleStandardNormal(Rng &rng);
/// A Gamma(@p shape, 1) variate, shape > 0 (Marsaglia and Tsang 2000;
/// shape < 1 through Gamma(shape + 1) * U^(1/shape)).
double sampleGamma(double shape, Rng &rng);
/// A Beta(@p a, @p b) variate, a, b > 0: X / (X + Y) with X ~ Gamma(a),
/// Y ~ Gamma(b).
double sampleBeta(double a, double b, Rng &rng);

} // namespace sc
