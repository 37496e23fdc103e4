// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"

#include <QLabel>
#include <QPointer>

namespace sc {

class CoachSession;
struct Plan;

/// The paper's future work, while a plan is drawn: its true chance of
/// success against the opponent profile chosen in the Coach panel (the
/// simulator's product of action probabilities) beside the Coach's
/// current estimate from memory (the product of the experts' values).
class PlanEstimateView : public QLabel
{
    Q_OBJECT
public:
    explicit PlanEstimateView(CoachSession *session, QWidget *parent = nullptr);

    /// Shows @p plan (may be null: nothing to show) as drawn on @p field.
    void showPlan(const Plan *plan, const Field &field, int variant);
    /// The numbers last shown (for tests): -1 when not shown.
    double trueProbability() const { return mTrue; }
    double estimate() const { return mEstimate; }

private:
    QPointer<CoachSession> mSession;
    double mTrue = -1;
    double mEstimate = -1;
};

} // namespace sc
