// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/planbase.h"

namespace sc {

int Planbase::indexOfPlan(QStringView name) const
{
    for (int i = 0; i < int(plans.size()); ++i)
        if (plans[i].name == name)
            return i;
    return -1;
}

} // namespace sc
