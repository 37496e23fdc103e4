// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/coach/coachsession.h"

#include <QTreeWidget>

#include <vector>

namespace sc {

/// Every plan of the planbase as the Coach sees the situation, in three
/// collapsible groups: applicable, possibly applicable but not consistent,
/// and not possibly applicable (each with why, per variant).
/// Rows are updated in place, so the tree follows a robot being dragged.
/// Clicking a header sorts the plans within each group.
///
/// Made for the side dock: a row shows what a coach reads first (name,
/// selection probability as a bar, score, the first reason it does not
/// apply) without horizontal scrolling; the details (variant, binding, each
/// expert) are in the row's tooltip and in detailsText(), and show as
/// columns of their own only when the tree is wide enough for all of them.
class PlanStatusTree : public QTreeWidget
{
    Q_OBJECT
public:
    enum Column
    {
        PlanColumn,
        ProbabilityColumn, ///< first after the name: what a coach looks for
        ScoreColumn,
        ReasonColumn,  ///< the first reason a plan does not apply; empty when it does
        VariantColumn, ///< this one and those after it: details, shown when wide
        BindingColumn,
        DribbleColumn,
        PassColumn,
        GoalshotColumn,
        StandardColumn,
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
    /// Whether the detail columns (variant to standard expert) are shown:
    /// only when the tree is wide enough for every column.
    bool detailColumnsShown() const;
    /// What the row of @p plan says in full, one fact a line: its variant,
    /// binding, each expert with its records, score and probability, or
    /// every reason it does not apply. Empty for no such plan.
    QString detailsText(int plan) const;

signals:
    void currentPlanChanged(int plan);

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    void rebuild();
    /// Shows the detail columns when they fit beside the essential ones.
    void fitColumns();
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
