// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "command.h"

#include "engine/binding.h"
#include "engine/coachmap.h"
#include "engine/planbase.h"
#include "engine/situation.h"

#include <QSize>
#include <QString>

#include <functional>
#include <optional>

namespace sc::cli {

/// One `coach render` picture: a plan, or the board at one of its steps.
struct PlanPicture
{
    const Planbase &planbase;
    int plan = -1;
    std::optional<int> step;
    const Situation *situation = nullptr;
    const Binding *binding = nullptr; ///< of variant `variant`, when a situation binds it
    int variant = 0;
    QSize size;
};

/// The helper program that draws: `coach` with the field renderer.
inline constexpr char kRenderProgram[] = "coach-render";

/// What the drawing commands (`render`, `map --output`) ask of the field
/// renderer. The renderer brings OpenGL, OSMesa and LLVM with it, so only
/// coach-render links it and installs these (renderdrawing.cpp); `coach`
/// hands every command line that draws to coach-render (Command::program)
/// and stays with Qt Core and the engine. Each returns an exit code and
/// says what went wrong on io.err as "coach COMMAND: ...".
struct Drawing
{
    std::function<int(const PlanPicture &, const QString &path, const QString &command, Io &)>
        writePlanPng;
    std::function<int(const Planbase &, const CoachMap &, QSize, const QString &path,
                      const QString &command, Io &)>
        writeCoachMapPng;
    std::function<int(const Planbase &, const QString &path, const QString &command, Io &)>
        writePlaybookPdf;
};

/// The installed drawing; without one (a `coach` run straight into a
/// drawing command, which main() never does), each says so and fails.
const Drawing &drawing();
void installDrawing(Drawing drawing);

} // namespace sc::cli
