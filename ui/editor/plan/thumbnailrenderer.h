// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"

#include <QImage>
#include <QSize>

#include <memory>

namespace sc {

class OffscreenRenderer;

/// Draws one step of a plan small, with the shared renderer, for the step
/// strip. Keeps its offscreen context for the whole session.
class ThumbnailRenderer
{
public:
    ThumbnailRenderer();
    ~ThumbnailRenderer();

    /// A null image when no offscreen GL context could be made.
    QImage render(const Planbase &planbase, int plan, int variant, int step, QSize size);

private:
    std::unique_ptr<OffscreenRenderer> mRenderer;
};

} // namespace sc
