// SPDX-License-Identifier: GPL-3.0-or-later
// Memory reader: read, write back, re-read (equal), one cycle with it, and
// learning never decreases a count nor leaves the memory unreadable.
#include "fuzzcommon.h"

#include "engine/io/memoryio.h"

using namespace sc;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const MemoryReadResult read = readMemory(fuzz::bytes(data, size), QStringLiteral("f"));
    fuzz::require(read.value.has_value() != hasErrors(read.diagnostics),
                  "a memory or an error, never both or neither");
    if (!read.value)
        return 0;
    const QByteArray written = writeMemory(*read.value);
    const MemoryReadResult again = readMemory(written, QStringLiteral("f2"));
    fuzz::require(again.value && *again.value == *read.value, "write, re-read: equal");
    Coach coach(fuzz::fixedPlanbase());
    coach.setMemory(*read.value);
    fuzz::oneCycle(coach, fuzz::fixedSituation());
    coach.learn(0, Outcome{Outcome::Kind::Success});
    coach.learn(1, Outcome{Outcome::Kind::Failed, 1, 1});
    for (auto t = coach.memory().tables().cbegin(); t != coach.memory().tables().cend(); ++t)
        for (auto r = t->cbegin(); r != t->cend(); ++r) {
            const Record old = read.value->record(t.key(), r.key());
            fuzz::require(r->success >= old.success && r->failure >= old.failure,
                          "learning never decreases a count");
        }
    fuzz::require(readMemory(writeMemory(coach.memory()), QStringLiteral("f3")).value.has_value(),
                  "a learnt memory stays readable");
    return 0;
}
