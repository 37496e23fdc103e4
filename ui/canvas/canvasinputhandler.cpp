// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/canvas/canvasinputhandler.h"

namespace sc {

CanvasInputHandler::~CanvasInputHandler() = default;

} // namespace sc
