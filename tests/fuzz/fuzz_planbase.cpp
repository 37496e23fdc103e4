// SPDX-License-Identifier: GPL-3.0-or-later
// Planbase reader: read, write back, re-read (equal), validate, one cycle.
#include "fuzzcommon.h"

#include "engine/io/planbasewriter.h"

using namespace sc;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const PlanbaseReadResult read = readPlanbase(fuzz::bytes(data, size), QStringLiteral("f"));
    fuzz::require(read.value.has_value() != hasErrors(read.diagnostics),
                  "a planbase or an error, never both or neither");
    if (!read.value)
        return 0;
    fuzz::require(validatePlanbase(*read.value).empty(), "a loaded planbase is valid");
    const QByteArray written = writePlanbase(*read.value);
    const PlanbaseReadResult again = readPlanbase(written, QStringLiteral("f2"));
    fuzz::require(again.value && *again.value == *read.value, "write, re-read: equal");
    fuzz::require(writePlanbase(*again.value) == written, "write, read, write: same bytes");
    const Coach coach(*read.value);
    fuzz::oneCycle(coach, fuzz::fixedSituation());
    return 0;
}
