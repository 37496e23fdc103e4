// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"

namespace sc::cli {

Command validateCommand();
Command applicableCommand();
Command assessCommand();
Command pickCommand();
Command learnCommand();
Command benchCommand();
Command simulateCommand();
Command playCommand();
Command renderCommand();
Command mapCommand();
Command replayCommand();
Command liveCommand();

} // namespace sc::cli
