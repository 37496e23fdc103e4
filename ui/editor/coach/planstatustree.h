// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/coach/coachsession.h"

#include <QTreeWidget>

#include <vector>

namespace sc {

/// Every plan of the planbase as the Coach sees the situation, in three
/// collapsible groups: applicable (variant, binding, each expert's value,
/// score and selection probability as a bar), possibly applicable but not
/// consistent, and not possibly applicable (each with why, per variant).
/// Rows are updated in place, so the tree follows a robot being dragged.
/// Clicking a header sorts the plans within each group.
class PlanStatusTree : public QTreeWidget
{
    Q_OBJECT
public:
    enum Column
    {
        PlanColumn,
        ProbabilityColumn, ///< first after the name: what a coach looks for
        VariantColumn,
        BindingColumn,
        DribbleColumn,
        PassColumn,
        GoalshotColumn,
        StandardColumn,
        ScoreColumn,
        ColumnCount
    };
    /// Item data role holding the plan index (plan rows) or -1.
    static constexpr int kPlanRole = Qt::UserRole + 1;
    /// Item data role holding the number a column sorts by.
    static constexpr int kSortRole = Qt::UserRole + 2;

    explicit PlanStatusTree(CoachSession *session, QWidget *parent = nullptr);

    /// The plan of the current row, -1 if none.
    int currentPlan() const;
    void selectPlan(int plan);
    QTreeWidgetItem *groupItem(CoachSession::Group group) const;
    QTreeWidgetItem *planItem(int plan) const;

signals:
    void currentPlanChanged(int plan);

private:
    void rebuild();
    void refreshRows();
    void fillApplicable(QTreeWidgetItem *item, const CoachSession::PlanRow &row);
    void fillNotApplicable(QTreeWidgetItem *item, const CoachSession::PlanRow &row);
    void sortBy(int column);

    CoachSession *mSession;
    std::vector<QTreeWidgetItem *> mGroups; ///< by CoachSession::Group
    std::vector<QTreeWidgetItem *> mItems;  ///< by plan index
    int mSortColumn = -1;
    Qt::SortOrder mSortOrder = Qt::DescendingOrder;
};

} // namespace sc
