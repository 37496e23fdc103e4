// SPDX-License-Identifier: GPL-3.0-or-later
// Situation reader: read, write back, re-read (equal), one cycle.
#include "fuzzcommon.h"

using namespace sc;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const SituationReadResult read = readSituation(fuzz::bytes(data, size), QStringLiteral("f"));
    fuzz::require(read.value.has_value() != hasErrors(read.diagnostics),
                  "a situation or an error, never both or neither");
    if (!read.value)
        return 0;
    const QByteArray written = writeSituation(*read.value);
    const SituationReadResult again = readSituation(written, QStringLiteral("f2"));
    fuzz::require(again.value && *again.value == *read.value, "write, re-read: equal");
    static const Coach coach(fuzz::fixedPlanbase());
    fuzz::oneCycle(coach, *read.value);
    return 0;
}
