// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace sc {

/// What the canvas edits: the plans of the planbase, or a situation to try them in.
enum class EditorMode
{
    Plan,
    Situation
};

} // namespace sc
