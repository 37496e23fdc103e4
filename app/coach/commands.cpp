// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/commands.h"

namespace sc::cli {

const std::vector<Command> &commands()
{
    static const std::vector<Command> all{
        validateCommand(), applicableCommand(), assessCommand(),   pickCommand(),
        learnCommand(),    benchCommand(),      simulateCommand(), playCommand(),
        renderCommand(),   mapCommand(),        replayCommand(),   liveCommand(),
    };
    return all;
}

QString helperProgram(const QStringList &args)
{
    if (args.isEmpty())
        return {};
    for (const Command &c : commands())
        if (c.name == args.constFirst())
            return c.program ? c.program(args.mid(1)) : QString();
    return {};
}

} // namespace sc::cli
