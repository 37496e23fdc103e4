// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/planmirror.h"

#include "engine/model/field.h"

namespace sc {

int mirroredRegion(int region)
{
    if (region < 1 || region > kRegionCount)
        return region;
    return (kRows - 1 - regionRow(region)) * kColumns + regionColumn(region) + 1;
}

RegionSet mirroredRegions(const RegionSet &regions)
{
    RegionSet out;
    for (int r : regions.toList())
        out.insert(mirroredRegion(r));
    return out;
}

namespace {

void mirrorRegions(Condition &c)
{
    if (const RegionSet *regions = conditionRegions(c))
        *const_cast<RegionSet *>(regions) = mirroredRegions(*regions);
}

void mirrorAction(Action &a)
{
    if (auto *d = std::get_if<DribbleAction>(&a))
        d->to = mirroredRegion(d->to);
    else if (auto *m = std::get_if<MoveAction>(&a))
        m->to = mirroredRegion(m->to);
}

} // namespace

Plan mirroredPlan(Plan plan)
{
    for (Variant &v : plan.variants)
        for (Condition &c : v.conditions)
            mirrorRegions(c);
    for (Step &s : plan.steps) {
        for (Condition &c : s.conditions)
            mirrorRegions(c);
        for (Action &a : s.actions)
            mirrorAction(a);
    }
    return plan;
}

} // namespace sc
