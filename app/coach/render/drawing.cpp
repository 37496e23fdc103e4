// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/render/drawing.h"

namespace sc::cli {

namespace {

int noRenderer(const QString &command, Io &io)
{
    io.err << "coach " << command << ": this program has no field renderer; drawing runs in "
           << kRenderProgram << '\n';
    return InvalidInput;
}

Drawing &installed()
{
    static Drawing d{[](const PlanPicture &, const QString &, const QString &command, Io &io) {
                         return noRenderer(command, io);
                     },
                     [](const PlanPicture &, const QString &, int, const QString &command, Io &io) {
                         return noRenderer(command, io);
                     },
                     [](const Planbase &, const CoachMap &, QSize, const QString &,
                        const QString &command, Io &io) { return noRenderer(command, io); },
                     [](const Planbase &, const QString &, bool, const QString &command, Io &io) {
                         return noRenderer(command, io);
                     }};
    return d;
}

} // namespace

const Drawing &drawing()
{
    return installed();
}

void installDrawing(Drawing drawing)
{
    installed() = std::move(drawing);
}

} // namespace sc::cli
