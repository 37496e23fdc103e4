// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/betasampling.h"

#include <cmath>

namespace sc {

double sampleStandardNormal(Rng &rng)
{
    // One of the pair is dropped: keeping no state keeps the draws a pure
    // function of the Rng's sequence.
    for (;;) {
        const double u = 2 * rng.uniform() - 1;
        const double v = 2 * rng.uniform() - 1;
        const double s = u * u + v * v;
        if (s > 0 && s < 1)
            return u * std::sqrt(-2 * std::log(s) / s);
    }
}

double sampleGamma(double shape, Rng &rng)
{
    if (shape < 1) {
        const double u = rng.uniform();
        return sampleGamma(shape + 1, rng) * std::pow(1 - u, 1 / shape);
    }
    const double d = shape - 1.0 / 3;
    const double c = 1 / std::sqrt(9 * d);
    for (;;) {
        double x = 0;
        double v = 0;
        do {
            x = sampleStandardNormal(rng);
            v = 1 + c * x;
        } while (v <= 0);
        v = v * v * v;
        const double u = 1 - rng.uniform(); // (0, 1]: log(u) is finite
        if (u < 1 - 0.0331 * (x * x) * (x * x))
            return d * v;
        if (std::log(u) < 0.5 * x * x + d * (1 - v + std::log(v)))
            return d * v;
    }
}

double sampleBeta(double a, double b, Rng &rng)
{
    const double x = sampleGamma(a, rng);
    const double y = sampleGamma(b, rng);
    return x + y > 0 ? x / (x + y) : 0.5;
}

} // namespace sc
