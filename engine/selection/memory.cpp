// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/selection/memory.h"

namespace sc {

Record CoachMemory::record(const QString &expert, const QString &key) const
{
    const auto table = mTables.constFind(expert);
    if (table == mTables.constEnd())
        return {};
    return table->value(key);
}

void CoachMemory::removeRecord(const QString &expert, const QString &key)
{
    const auto table = mTables.find(expert);
    if (table == mTables.end())
        return;
    table->remove(key);
    if (table->isEmpty())
        mTables.erase(table);
}

double CoachMemory::observations(const QString &expert) const
{
    double n = 0;
    if (const auto table = mTables.constFind(expert); table != mTables.constEnd())
        for (const Record &r : *table)
            n += r.success + r.failure;
    return n;
}

} // namespace sc
