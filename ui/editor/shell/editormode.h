// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace sc {

/// What the canvas edits: the plans of the planbase, or a situation to try
/// them in; or what it shows: the frames of a log or a game (Live).
enum class EditorMode
{
    Plan,
    Situation,
    Live
};

} // namespace sc
