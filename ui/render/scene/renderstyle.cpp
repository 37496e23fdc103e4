// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/scene/renderstyle.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sc::style {

QColor roleColor(int index)
{
    // Chalk sticks: bright enough on slate, distinct from each other and
    // from the opponents' red and the ball's orange.
    static const std::array<QColor, kRoleColorCount> palette = {
        QColor(0xff, 0xd8, 0x4d), // yellow
        QColor(0x5c, 0xd6, 0xe8), // cyan
        QColor(0xf4, 0x8f, 0xc4), // pink
        QColor(0x9c, 0xe0, 0x6a), // lime
        QColor(0xb9, 0x9c, 0xff), // violet
        QColor(0xff, 0xb8, 0x7a), // apricot
        QColor(0x7d, 0xe8, 0xb9), // mint
        QColor(0xe8, 0xe8, 0x9c), // pale straw
    };
    return palette[std::size_t(std::max(index, 0)) % palette.size()];
}

QColor heatColor(double t)
{
    // A perceptually ordered ramp close to matplotlib's "inferno", sampled
    // at five stops and interpolated linearly.
    static const std::array<std::array<double, 3>, 5> stops = {{
        {0.10, 0.05, 0.25},
        {0.42, 0.10, 0.43},
        {0.74, 0.22, 0.33},
        {0.96, 0.49, 0.12},
        {0.99, 0.89, 0.40},
    }};
    if (!std::isfinite(t))
        t = 0;
    t = std::clamp(t, 0.0, 1.0) * double(stops.size() - 1);
    const int i = std::min(int(t), int(stops.size()) - 2);
    const double f = t - i;
    const auto &a = stops[std::size_t(i)];
    const auto &b = stops[std::size_t(i) + 1];
    return QColor::fromRgbF(float(a[0] + (b[0] - a[0]) * f), float(a[1] + (b[1] - a[1]) * f),
                            float(a[2] + (b[2] - a[2]) * f));
}

} // namespace sc::style
