// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/scene/coachmapscene.h"

#include <limits>

namespace sc {

FieldScene buildCoachMapScene(const Planbase &planbase, const CoachMap &map)
{
    FieldScene scene;
    scene.field = planbase.effectiveField();
    scene.title = QStringLiteral("What would the Coach pick here?");
    scene.subtitle = QStringLiteral("%1 \u00b7 ball and robot %2 moved to each region \u00b7 "
                                    "the likeliest plan and its probability")
                         .arg(planbase.name)
                         .arg(map.ballCarrierId);
    SceneHeatmap heat;
    heat.min = 0;
    heat.max = 1;
    heat.title = QStringLiteral("probability");
    heat.values.fill(std::numeric_limits<double>::quiet_NaN());
    for (const CoachMapCell &cell : map.cells) {
        if (cell.region < 1 || cell.region > kRegionCount || cell.top < 0 ||
            cell.top >= int(planbase.plans.size()))
            continue;
        const std::size_t i = std::size_t(cell.region - 1);
        heat.values[i] = cell.probability;
        heat.labels[i] = planbase.plans[std::size_t(cell.top)].name + u'\n' +
                         QString::number(cell.probability, 'f', 2);
    }
    scene.heatmap = heat;
    return scene;
}

} // namespace sc
