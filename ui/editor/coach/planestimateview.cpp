// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/planestimateview.h"

#include "engine/execution/plantimeline.h"
#include "engine/execution/simulator.h"
#include "ui/editor/coach/coachsession.h"

namespace sc {

PlanEstimateView::PlanEstimateView(CoachSession *session, QWidget *parent)
    : QLabel(parent), mSession(session)
{
    setObjectName(QStringLiteral("planEstimate"));
    setWordWrap(true);
    setTextFormat(Qt::RichText);
    setTextInteractionFlags(Qt::TextSelectableByMouse);
}

void PlanEstimateView::showPlan(const Plan *plan, const Field &field, int variant)
{
    mTrue = mEstimate = -1;
    if (!plan || !mSession) {
        clear();
        hide();
        return;
    }
    show();
    // The Coach's estimate: the experts on this plan as it stands now.
    Coach coach{Planbase{}};
    coach.setMemory(mSession->memory());
    coach.setFactors(mSession->factors());
    const std::vector<double> experts = coach.assessPlan(*plan);
    mEstimate = 1;
    QStringList parts;
    for (std::size_t e = 0; e < experts.size(); ++e) {
        mEstimate *= experts[e];
        parts << QStringLiteral("%1 %2").arg(coach.experts()[e]->name()).arg(experts[e], 0, 'f', 3);
    }
    QString text = tr("<b>Coach's estimate</b> %1 (%2)")
                       .arg(mEstimate, 0, 'f', 4)
                       .arg(parts.join(QStringLiteral(" \u00b7 ")));
    const auto &profile = mSession->profile();
    if (!profile) {
        setText(text + tr("<br>Choose an opponent profile in the Coach panel to see this plan's "
                          "true chance against it."));
        return;
    }
    // The true chance: every action against the profile, where it is played.
    const PlanTimeline timeline(*plan, field, variant);
    mTrue = planSuccessProbability(timeline, *profile);
    QStringList actions;
    for (const PlanTimeline::ActionSpan &a : timeline.actions())
        if (a.kind != ActionKind::Move)
            actions << QStringLiteral("%1 in %2: %3")
                           .arg(actionKindName(a.kind))
                           .arg(a.targetRegion)
                           .arg(profile->successFor(a.kind, a.targetRegion, a.fromRegion), 0, 'f',
                                2);
    setText(tr("<b>True chance against %1</b> %2 (%3)<br>")
                .arg(profile->name.toHtmlEscaped())
                .arg(mTrue, 0, 'f', 4)
                .arg(actions.isEmpty() ? tr("no action it can stop")
                                       : actions.join(QStringLiteral(" \u00b7 "))) +
            text);
}

} // namespace sc
