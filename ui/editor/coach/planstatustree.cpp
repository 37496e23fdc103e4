// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/planstatustree.h"

#include "engine/selection/beta22.h"

#include <QHeaderView>
#include <QPainter>
#include <QResizeEvent>
#include <QStyledItemDelegate>

#include <algorithm>

namespace sc {

namespace {

/// Paints a probability as a bar behind its number.
class ProbabilityBarDelegate : public QStyledItemDelegate
{
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    void paint(QPainter *painter, const QStyleOptionViewItem &option,
               const QModelIndex &index) const override
    {
        const QVariant value = index.data(PlanStatusTree::kSortRole);
        if (value.isValid() && index.data(PlanStatusTree::kPlanRole).toInt() >= 0) {
            const double p = std::clamp(value.toDouble(), 0.0, 1.0);
            QRectF bar = QRectF(option.rect).adjusted(2, 3, -2, -3);
            bar.setWidth(bar.width() * p);
            painter->save();
            painter->setPen(Qt::NoPen);
            // On a selected row the highlight is the background: draw in its text colour.
            const bool selected = option.state & QStyle::State_Selected;
            QColor fill =
                option.palette.color(selected ? QPalette::HighlightedText : QPalette::Highlight);
            fill.setAlpha(selected ? 150 : 110);
            painter->setBrush(fill);
            painter->drawRoundedRect(bar, 2, 2);
            painter->restore();
        }
        QStyledItemDelegate::paint(painter, option, index);
    }
};

/// Sorts by the number a column holds where it has one, else by text.
class PlanItem : public QTreeWidgetItem
{
public:
    using QTreeWidgetItem::QTreeWidgetItem;

    bool operator<(const QTreeWidgetItem &other) const override
    {
        const int column = treeWidget() ? treeWidget()->sortColumn() : 0;
        const QVariant a = data(column, PlanStatusTree::kSortRole);
        const QVariant b = other.data(column, PlanStatusTree::kSortRole);
        if (a.isValid() && b.isValid())
            return a.toDouble() < b.toDouble();
        if (a.isValid() != b.isValid())
            return b.isValid(); // rows without a number sort first, ascending
        return text(column).localeAwareCompare(other.text(column)) < 0;
    }
};

QString groupTitle(CoachSession::Group group, int count)
{
    switch (group) {
    case CoachSession::Group::Applicable:
        return PlanStatusTree::tr("Applicable (%1)").arg(count);
    case CoachSession::Group::NotConsistent:
        return PlanStatusTree::tr("Possibly applicable, not consistent (%1)").arg(count);
    case CoachSession::Group::NotPossible:
        return PlanStatusTree::tr("Not possibly applicable (%1)").arg(count);
    }
    return {};
}

QString bindingText(const Binding &binding)
{
    QStringList parts;
    for (auto it = binding.cbegin(); it != binding.cend(); ++it)
        parts << QStringLiteral("%1\u2192%2").arg(it.key()).arg(it.value());
    return parts.join(QStringLiteral("  "));
}

void setNumber(QTreeWidgetItem *item, int column, double value, int decimals = 3)
{
    item->setText(column, QString::number(value, 'f', decimals));
    item->setData(column, PlanStatusTree::kSortRole, value);
    item->setTextAlignment(column, Qt::AlignRight | Qt::AlignVCenter);
}

} // namespace

PlanStatusTree::PlanStatusTree(CoachSession *session, QWidget *parent)
    : QTreeWidget(parent), mSession(session)
{
    setObjectName(QStringLiteral("planStatusTree"));
    setColumnCount(ColumnCount);
    // Short headers keep the numbers in view in a side panel; the tooltips say it all.
    setHeaderLabels({tr("Plan"), tr("Prob."), tr("Score"), tr("Why not"), tr("Var."), tr("Binding"),
                     tr("Dribble"), tr("Pass"), tr("Shot"), tr("Std.")});
    const QStringList tips = {
        tr("The plan; its tooltip and the line under the list say everything about it"),
        tr("The chance the Coach picks this plan: score / sum of scores"),
        tr("The product of the four experts"),
        tr("The first reason the plan does not apply (every variant's in its tooltip)"),
        tr("The first consistent variant"),
        tr("Which robot plays which role"),
        tr("Dribble expert: product of the dribble records' Beta 2-2 modes"),
        tr("Pass expert: product of the pass records' Beta 2-2 modes"),
        tr("Goalshot expert: product of the goalshot records' modes"),
        tr("Standard expert: the plan's own record")};
    for (int c = 0; c < ColumnCount; ++c)
        headerItem()->setToolTip(c, tips[c]);
    setRootIsDecorated(true);
    setUniformRowHeights(true);
    setAlternatingRowColors(true);
    setItemDelegateForColumn(ProbabilityColumn, new ProbabilityBarDelegate(this));
    setTextElideMode(Qt::ElideRight);
    header()->setSectionsClickable(true);
    header()->setSortIndicatorShown(true);
    header()->setSortIndicator(-1, Qt::DescendingOrder);
    header()->setStretchLastSection(false);
    header()->setMinimumSectionSize(30);
    for (int c = PlanColumn; c < ColumnCount; ++c)
        header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    // The name (fitColumns()) and the reason share what the numbers leave:
    // the tree never scrolls sideways, a long text is cut and whole in its
    // tooltip.
    header()->setSectionResizeMode(PlanColumn, QHeaderView::Interactive);
    header()->setSectionResizeMode(ReasonColumn, QHeaderView::Stretch);
    header()->setSectionResizeMode(ProbabilityColumn, QHeaderView::Fixed);
    // The bar behind its number: wide enough for "0.000" and a short bar.
    header()->resizeSection(ProbabilityColumn,
                            fontMetrics().horizontalAdvance(QStringLiteral("0.000")) + 28);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setIndentation(14);
    connect(header(), &QHeaderView::sectionClicked, this, &PlanStatusTree::sortBy);
    connect(this, &QTreeWidget::currentItemChanged, this,
            [this] { emit currentPlanChanged(currentPlan()); });
    connect(session, &CoachSession::reportChanged, this, &PlanStatusTree::refreshRows);
    rebuild();
}

bool PlanStatusTree::detailColumnsShown() const
{
    return !isColumnHidden(VariantColumn);
}

void PlanStatusTree::resizeEvent(QResizeEvent *event)
{
    QTreeWidget::resizeEvent(event);
    fitColumns();
}

void PlanStatusTree::fitColumns()
{
    // Room the essentials need: a name and a reason of 12 characters each.
    const int text = fontMetrics().horizontalAdvance(QLatin1Char('m')) * 12;
    int needed = 2 * text + indentation() * 2 + header()->sectionSize(ProbabilityColumn) +
                 std::max(sizeHintForColumn(ScoreColumn), header()->sectionSizeHint(ScoreColumn));
    for (int c = VariantColumn; c < ColumnCount; ++c)
        needed += std::max(sizeHintForColumn(c), header()->sectionSizeHint(c));
    const bool show = viewport()->width() >= needed;
    if (show != detailColumnsShown())
        for (int c = VariantColumn; c < ColumnCount; ++c)
            setColumnHidden(c, !show);
    // The name as wide as the longest, up to 40% of the width: the reason
    // gets the rest, and is whole in the tooltip and the details.
    int name = text;
    for (const Plan &plan : mSession->planbase().plans)
        name = std::max(name, fontMetrics().horizontalAdvance(plan.name));
    name += 2 * indentation() + 12;
    header()->resizeSection(PlanColumn, std::min(name, viewport()->width() * 40 / 100));
}

int PlanStatusTree::currentPlan() const
{
    const QTreeWidgetItem *item = currentItem();
    while (item && item->data(0, kPlanRole).toInt() < 0 && item->parent() &&
           item->parent()->parent())
        item = item->parent(); // an explanation line belongs to its plan
    return item ? item->data(0, kPlanRole).toInt() : -1;
}

void PlanStatusTree::selectPlan(int plan)
{
    if (QTreeWidgetItem *item = planItem(plan))
        setCurrentItem(item);
}

QTreeWidgetItem *PlanStatusTree::groupItem(CoachSession::Group group) const
{
    return mGroups.empty() ? nullptr : mGroups[std::size_t(group)];
}

QTreeWidgetItem *PlanStatusTree::planItem(int plan) const
{
    return plan >= 0 && plan < int(mItems.size()) ? mItems[std::size_t(plan)] : nullptr;
}

void PlanStatusTree::rebuild()
{
    clear();
    mGroups.clear();
    mItems.clear();
    for (int g = 0; g < 3; ++g) {
        auto *group = new QTreeWidgetItem(this);
        group->setData(0, kPlanRole, -1);
        group->setFirstColumnSpanned(true);
        QFont bold = group->font(0);
        bold.setBold(true);
        group->setFont(0, bold);
        group->setExpanded(g == 0);
        mGroups.push_back(group);
    }
    // One row per plan the report covers: none while the planbase is invalid.
    const Planbase &pb = mSession->planbase();
    const int plans = int(mSession->report().rows.size());
    for (int p = 0; p < plans; ++p) {
        auto *item = new PlanItem;
        item->setText(PlanColumn, pb.plans[std::size_t(p)].name);
        for (int c = 0; c < ColumnCount; ++c)
            item->setData(c, kPlanRole, p);
        mItems.push_back(item);
    }
    refreshRows();
}

void PlanStatusTree::refreshRows()
{
    const CoachSession::Report &report = mSession->report();
    if (report.rows.size() != mItems.size()) {
        rebuild();
        return;
    }
    const int current = currentPlan();
    std::array<int, 3> counts{};
    for (const CoachSession::PlanRow &row : report.rows) {
        QTreeWidgetItem *item = mItems[std::size_t(row.plan)];
        const QString &name = mSession->planbase().plans[std::size_t(row.plan)].name;
        if (item->text(PlanColumn) != name)
            item->setText(PlanColumn, name);
        QTreeWidgetItem *group = mGroups[std::size_t(row.group)];
        if (item->parent() != group) {
            if (item->parent())
                item->parent()->removeChild(item);
            group->addChild(item);
        }
        ++counts[std::size_t(row.group)];
        if (row.group == CoachSession::Group::Applicable)
            fillApplicable(item, row);
        else
            fillNotApplicable(item, row);
    }
    for (int g = 0; g < 3; ++g)
        mGroups[std::size_t(g)]->setText(
            0, groupTitle(CoachSession::Group(g), counts[std::size_t(g)]));
    if (mSortColumn >= 0)
        for (QTreeWidgetItem *group : mGroups)
            group->sortChildren(mSortColumn, mSortOrder);
    if (current >= 0 && currentPlan() != current)
        selectPlan(current);
    fitColumns();
}

void PlanStatusTree::fillApplicable(QTreeWidgetItem *item, const CoachSession::PlanRow &row)
{
    qDeleteAll(item->takeChildren());
    const Coach *coach = mSession->coach();
    const PlanAssessment &a = mSession->report().assessed[std::size_t(row.assessment)];
    const Plan &plan = mSession->planbase().plans[std::size_t(row.plan)];
    item->setText(VariantColumn, QString::number(a.applicable.variant + 1));
    item->setData(VariantColumn, kSortRole, a.applicable.variant + 1);
    item->setText(BindingColumn, bindingText(row.binding));
    item->setText(ReasonColumn, QString());
    for (std::size_t e = 0; e < a.experts.size() && e < 4; ++e) {
        const int column = DribbleColumn + int(e);
        setNumber(item, column, a.experts[e]);
        // The records behind the value: success, failure and their Beta 2-2 mode.
        const Expert &expert = *coach->experts()[e];
        QStringList lines;
        for (const RecordUse &use : expert.recordsFor(plan, coach->compiled(row.plan))) {
            const Record r = mSession->memory().record(expert.name(), use.key);
            lines << tr("%1 \u00d7%2: success %3, failure %4, Beta 2-2 mode %5")
                         .arg(use.key)
                         .arg(use.uses)
                         .arg(Record::countText(r.success))
                         .arg(Record::countText(r.failure))
                         .arg(Beta22(r, mSession->factors()).mode(), 0, 'f', 3);
        }
        item->setToolTip(column, lines.isEmpty() ? tr("no %1 action: 1").arg(expert.name())
                                                 : lines.join(QLatin1Char('\n')));
    }
    setNumber(item, ScoreColumn, a.score, 4);
    setNumber(item, ProbabilityColumn, a.probability);
    const QString details = detailsText(row.plan);
    for (int c :
         {PlanColumn, ProbabilityColumn, ScoreColumn, ReasonColumn, VariantColumn, BindingColumn})
        item->setToolTip(c, details);
}

void PlanStatusTree::fillNotApplicable(QTreeWidgetItem *item, const CoachSession::PlanRow &row)
{
    for (int c = ScoreColumn; c < ColumnCount; ++c) {
        if (c == ReasonColumn)
            continue;
        item->setText(c, QString());
        item->setData(c, kSortRole, QVariant());
        item->setToolTip(c, QString());
    }
    // One line per variant: the first condition no binding satisfies.
    const auto &variants = row.why.variants;
    QStringList lines;
    if (row.budgetExhausted)
        lines << tr("the search gave up at its node budget (%1) this cycle: counted as not "
                    "applicable")
                     .arg(mSession->checkOptions().nodeBudget);
    for (const VariantExplanation &v : variants)
        lines << tr("variant %1: %2").arg(v.variant + 1).arg(v.text);
    // The first reason on the row itself, all of them in its tooltip.
    const QString first = row.budgetExhausted ? tr("search gave up (node budget)")
                          : variants.empty()  ? QString()
                                              : variants.front().text;
    item->setText(ReasonColumn, first);
    for (int c : {PlanColumn, ProbabilityColumn, ScoreColumn, ReasonColumn})
        item->setToolTip(c, lines.join(QLatin1Char('\n')));
    while (item->childCount() > int(lines.size()))
        delete item->takeChild(item->childCount() - 1);
    for (int i = 0; i < int(lines.size()); ++i) {
        QTreeWidgetItem *child =
            i < item->childCount() ? item->child(i) : new QTreeWidgetItem(item);
        child->setFirstColumnSpanned(true);
        child->setData(0, kPlanRole, -1);
        if (child->text(0) != lines[i])
            child->setText(0, lines[i]);
        child->setToolTip(0, lines[i]);
    }
    item->setData(ScoreColumn, kSortRole, 0.0);
    item->setData(ProbabilityColumn, kSortRole, 0.0);
}

QString PlanStatusTree::detailsText(int plan) const
{
    const CoachSession::Report &report = mSession->report();
    if (plan < 0 || plan >= int(report.rows.size()))
        return {};
    const CoachSession::PlanRow &row = report.rows[std::size_t(plan)];
    const QString &name = mSession->planbase().plans[std::size_t(plan)].name;
    if (row.group != CoachSession::Group::Applicable) {
        QStringList lines{tr("%1 does not apply:").arg(name)};
        const QTreeWidgetItem *item = planItem(plan);
        for (int i = 0; item && i < item->childCount(); ++i)
            lines << item->child(i)->text(0);
        return lines.join(QLatin1Char('\n'));
    }
    const PlanAssessment &a = report.assessed[std::size_t(row.assessment)];
    QStringList lines{tr("%1, variant %2: %3")
                          .arg(name)
                          .arg(a.applicable.variant + 1)
                          .arg(bindingText(row.binding))};
    const Coach *coach = mSession->coach();
    const QTreeWidgetItem *item = planItem(plan);
    for (std::size_t e = 0; e < a.experts.size() && e < coach->experts().size(); ++e) {
        // Its value and its records, as the expert's own column shows them.
        const int column = DribbleColumn + int(e);
        const QString records = item && column < ColumnCount ? item->toolTip(column) : QString();
        lines << tr("%1 %2 \u2014 %3")
                     .arg(coach->experts()[e]->name())
                     .arg(a.experts[e], 0, 'f', 3)
                     .arg(QString(records).replace(QLatin1Char('\n'), QStringLiteral("; ")));
    }
    lines << tr("score %1 \u00b7 probability %2")
                 .arg(a.score, 0, 'g', 6)
                 .arg(a.probability, 0, 'f', 3);
    return lines.join(QLatin1Char('\n'));
}

void PlanStatusTree::sortBy(int column)
{
    mSortOrder = column == mSortColumn && mSortOrder == Qt::DescendingOrder ? Qt::AscendingOrder
                                                                            : Qt::DescendingOrder;
    mSortColumn = column;
    header()->setSortIndicator(column, mSortOrder);
    for (QTreeWidgetItem *group : mGroups)
        group->sortChildren(column, mSortOrder);
}

} // namespace sc
