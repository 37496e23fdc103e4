// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"

#include <QVariant>

namespace sc {

/// An ElementPath carried in item data (five ints), for the panels' items.
inline QVariant elementPathToVariant(const ElementPath &p)
{
    return QVariantList{p.plan, p.variant, p.step, p.condition, p.action};
}

inline ElementPath elementPathFromVariant(const QVariant &v)
{
    const QVariantList l = v.toList();
    if (l.size() != 5)
        return {};
    return {l[0].toInt(), l[1].toInt(), l[2].toInt(), l[3].toInt(), l[4].toInt()};
}

} // namespace sc
