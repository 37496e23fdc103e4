// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/render/drawing.h"

namespace sc::cli {

/// Installs the field renderer (sc::render, through OSMesa) as the
/// Drawing: what coach-render does before it runs a command.
void installFieldRenderer();

} // namespace sc::cli
