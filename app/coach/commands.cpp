// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"

namespace sc::cli {

const std::vector<Command> &commands()
{
    static const std::vector<Command> all{
        validateCommand(), applicableCommand(), assessCommand(),   pickCommand(),
        learnCommand(),    benchCommand(),      simulateCommand(), renderCommand(),
        mapCommand(),      replayCommand(),     liveCommand(),
    };
    return all;
}

} // namespace sc::cli
