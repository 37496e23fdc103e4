// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/memory.h"

namespace sc {

Record CoachMemory::record(const QString &expert, const QString &key) const
{
    const auto table = mTables.constFind(expert);
    if (table == mTables.constEnd())
        return {};
    return table->value(key);
}

} // namespace sc
