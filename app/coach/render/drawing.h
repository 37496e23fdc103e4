// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"

#include "engine/model/binding.h"
#include "engine/model/planbase.h"
#include "engine/model/situation.h"
#include "engine/selection/coachmap.h"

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
    bool print = false; ///< the print theme (white board, dark lines) instead of the blackboard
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
    /// The plan played at @p fps as DIR/frame-0000.png, ...; also writes
    /// "DIR: N frames at F fps" on io.out.
    std::function<int(const PlanPicture &, const QString &dir, int fps, const QString &command,
                      Io &)>
        writePlanAnimation;
    std::function<int(const Planbase &, const CoachMap &, QSize, const QString &path,
                      const QString &command, Io &)>
        writeCoachMapPng;
    /// Also writes "PATH: N pages (M plans)" on io.out. @p print: the print
    /// theme, the playbook's default.
    std::function<int(const Planbase &, const QString &path, bool print, const QString &command,
                      Io &)>
        writePlaybookPdf;
};

/// The installed drawing; without one (a `coach` run straight into a
/// drawing command, which main() never does), each says so and fails.
const Drawing &drawing();
void installDrawing(Drawing drawing);

} // namespace sc::cli
