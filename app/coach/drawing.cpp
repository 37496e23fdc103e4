// SPDX-License-Identifier: GPL-3.0-or-later
#include "drawing.h"

namespace sc::cli {

namespace {

int noRenderer(const QString &command, Io &io)
{
    io.err << "coach " << command << ": this program has no field renderer; drawing runs in "
           << "coach-render\n";
    return InvalidInput;
}

Drawing &installed()
{
    static Drawing d{[](const PlanPicture &, const QString &, const QString &command, Io &io) {
                         return noRenderer(command, io);
                     },
                     [](const Planbase &, const CoachMap &, QSize, const QString &,
                        const QString &command, Io &io) { return noRenderer(command, io); },
                     [](const Planbase &, const QString &, const QString &command, Io &io) {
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

bool drawsPicture(const QStringList &args)
{
    if (args.isEmpty())
        return false;
    if (args.constFirst() == u"render")
        return true;
    if (args.constFirst() != u"map")
        return false;
    // As QCommandLineParser reads options: "--output", "-output", "--output=F".
    for (qsizetype i = 1; i < args.size(); ++i) {
        if (args[i] == u"--")
            return false;
        if (args[i].startsWith(u"--output") || args[i].startsWith(u"-output"))
            return true;
    }
    return false;
}

} // namespace sc::cli
