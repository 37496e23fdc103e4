// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/memorysync.h"

#include <algorithm>

namespace sc {

namespace {

double clampedCount(double count)
{
    return std::clamp(count, 0.0, Record::kMaxCount);
}

/// Merges one record the writer changed from @p base to @p mine (absent:
/// nullptr) into @p file.
void mergeRecord(CoachMemory &file, const QString &expert, const QString &key, const Record &base,
                 const Record *mine)
{
    const bool inFile = file.tables().value(expert).contains(key);
    const Record current = file.record(expert, key);
    Record merged;
    if (current == base && mine) {
        merged = *mine; // nobody else changed it: exactly the writer's counts
    } else {
        const Record m = mine ? *mine : Record{};
        merged.success = clampedCount(current.success + m.success - base.success);
        merged.failure = clampedCount(current.failure + m.failure - base.failure);
    }
    if (!mine && merged == Record{}) {
        if (inFile)
            file.removeRecord(expert, key);
        return;
    }
    file.recordRef(expert, key) = merged;
}

} // namespace

CoachMemory mergedMemory(const CoachMemory &file, const CoachMemory &base, const CoachMemory &mine)
{
    CoachMemory merged = file;
    for (auto t = mine.tables().cbegin(); t != mine.tables().cend(); ++t)
        for (auto r = t->cbegin(); r != t->cend(); ++r) {
            const Record b = base.record(t.key(), r.key());
            const bool inBase = base.tables().value(t.key()).contains(r.key());
            if (!inBase || b != r.value())
                mergeRecord(merged, t.key(), r.key(), b, &r.value());
        }
    for (auto t = base.tables().cbegin(); t != base.tables().cend(); ++t)
        for (auto r = t->cbegin(); r != t->cend(); ++r)
            if (!mine.tables().value(t.key()).contains(r.key()))
                mergeRecord(merged, t.key(), r.key(), r.value(), nullptr);
    return merged;
}

MemorySync::MemorySync(QString path, MemoryLockOptions lock) : mPath(std::move(path)), mLock(lock)
{
}

MemoryReadResult MemorySync::load()
{
    MemoryReadResult read = readMemoryFile(mPath);
    mBase = read.value.value_or(CoachMemory{});
    return read;
}

bool MemorySync::save(CoachMemory &mine, QString *error)
{
    CoachMemory merged;
    const bool saved = updateMemoryFile(
        mPath,
        [&](CoachMemory &file) {
            file = mergedMemory(file, mBase, mine);
            merged = file;
        },
        error, mLock);
    if (!saved)
        return false;
    mBase = merged;
    mine = std::move(merged);
    return true;
}

CoachMemory MemorySync::send(const CoachMemory &mine)
{
    CoachMemory base = std::move(mBase);
    mBase = mine;
    return base;
}

void MemorySync::adopt(const CoachMemory &merged, CoachMemory &mine)
{
    mine = mergedMemory(merged, mBase, mine);
    mBase = merged;
}

} // namespace sc
