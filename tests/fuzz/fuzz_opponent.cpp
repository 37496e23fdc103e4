// SPDX-License-Identifier: GPL-3.0-or-later
// Opponent reader: read, write back, re-read (equal), a few simulated
// episodes with it.
#include "fuzzcommon.h"

#include "engine/execution/simulator.h"
#include "engine/model/opponentprofile.h"

using namespace sc;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const OpponentReadResult read = readOpponent(fuzz::bytes(data, size), QStringLiteral("f"));
    fuzz::require(read.value.has_value() != hasErrors(read.diagnostics),
                  "a profile or an error, never both or neither");
    if (!read.value)
        return 0;
    const QByteArray written = writeOpponent(*read.value);
    const OpponentReadResult again = readOpponent(written, QStringLiteral("f2"));
    fuzz::require(again.value && *again.value == *read.value, "write, re-read: equal");
    Coach coach(fuzz::fixedPlanbase());
    Simulator simulator(coach, fuzz::fixedSituation(), *read.value);
    const SimulationReport report = simulator.run(SimulationPolicy::Coach, 5, 1);
    fuzz::require(report.successes <= report.episodes, "successes within episodes");
    return 0;
}
