// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/plan/planbasetree.h"

#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"

#include "ui/editor/documents/linkedcommand.h"
#include "ui/editor/documents/planbasecommands.h"

#include "engine/model/planfilter.h"
#include "ui/editor/plan/planedit.h"

#include <QApplication>
#include <QDropEvent>
#include <QGuiApplication>
#include <QHeaderView>
#include <QLineEdit>
#include <QPainter>
#include <QPointer>
#include <QStyledItemDelegate>
#include <QUndoStack>

#include <algorithm>

namespace sc {

namespace {

/// Draws a plan's tags in grey after its name, so that the item's text
/// stays the name alone (what renaming in place edits).
class TagsDelegate : public QStyledItemDelegate
{
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    void paint(QPainter *painter, const QStyleOptionViewItem &option,
               const QModelIndex &index) const override
    {
        QStyledItemDelegate::paint(painter, option, index);
        const QString tags = index.data(PlanbaseTree::TagsRole).toString();
        if (tags.isEmpty())
            return;
        QStyleOptionViewItem opt = option;
        initStyleOption(&opt, index);
        const QStyle *style = opt.widget ? opt.widget->style() : QApplication::style();
        const QRect text = style->subElementRect(QStyle::SE_ItemViewItemText, &opt, opt.widget);
        const int x = text.left() + opt.fontMetrics.horizontalAdvance(opt.text) + gap(opt);
        painter->save();
        painter->setPen(opt.palette.color(QPalette::Disabled, QPalette::Text));
        if (opt.state & QStyle::State_Selected)
            painter->setPen(opt.palette.color(QPalette::HighlightedText));
        painter->drawText(QRect(x, text.top(), std::max(0, text.right() - x), text.height()),
                          Qt::AlignLeft | Qt::AlignVCenter,
                          opt.fontMetrics.elidedText(tags, Qt::ElideRight, text.right() - x));
        painter->restore();
    }

    QSize sizeHint(const QStyleOptionViewItem &option, const QModelIndex &index) const override
    {
        QSize size = QStyledItemDelegate::sizeHint(option, index);
        const QString tags = index.data(PlanbaseTree::TagsRole).toString();
        if (!tags.isEmpty())
            size.rwidth() += gap(option) + option.fontMetrics.horizontalAdvance(tags);
        return size;
    }

private:
    static int gap(const QStyleOptionViewItem &option)
    {
        return option.fontMetrics.horizontalAdvance(QStringLiteral("  "));
    }
};

QTreeWidgetItem *makeItem(PlanbaseTree::Kind kind, const QString &text, const ElementPath &path)
{
    auto *item = new QTreeWidgetItem({text});
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled |
                   (kind == PlanbaseTree::DocumentItem || kind == PlanbaseTree::PlanItem
                        ? Qt::ItemIsDropEnabled
                        : Qt::NoItemFlags));
    item->setData(0, PlanbaseTree::KindRole, kind);
    item->setData(0, PlanbaseTree::PlanRole, path.plan);
    item->setData(0, PlanbaseTree::VariantRole, path.variant);
    item->setData(0, PlanbaseTree::StepRole, path.step);
    return item;
}

} // namespace

PlanbaseTree::PlanbaseTree(DocumentManager *manager, QWidget *parent)
    : QTreeWidget(parent), mManager(manager)
{
    setObjectName(QStringLiteral("planbaseTree"));
    setHeaderHidden(true);
    setItemDelegate(new TagsDelegate(this));
    setSelectionMode(QAbstractItemView::SingleSelection);
    setUniformRowHeights(true);
    for (int i = 0; i < manager->documentCount(); ++i)
        addDocument(manager->document(i));
    connect(manager, &DocumentManager::documentAdded, this, &PlanbaseTree::addDocument);
    connect(manager, &DocumentManager::documentAboutToClose, this, &PlanbaseTree::removeDocument);
    connect(manager, &DocumentManager::currentChanged, this, &PlanbaseTree::followCurrent);
    connect(this, &QTreeWidget::itemSelectionChanged, this, &PlanbaseTree::selectionToCurrent);
    connect(this, &QTreeWidget::itemChanged, this, &PlanbaseTree::renamed);
    // Plans are reordered by dragging them within their planbase.
    setDragDropMode(QAbstractItemView::InternalMove);
    setDefaultDropAction(Qt::MoveAction);
    setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::SelectedClicked);
}

void PlanbaseTree::renamed(QTreeWidgetItem *item)
{
    if (mSyncing || item->data(0, KindRole).toInt() != PlanItem)
        return;
    PlanbaseDocument *document = documentOf(item);
    const int index = item->data(0, PlanRole).toInt();
    const QString wanted = item->text(0).trimmed();
    const int other = document ? document->planbase().indexOfPlan(wanted) : -1;
    if (!document || wanted.isEmpty() || (other >= 0 && other != index)) {
        // Names are unique in a planbase: refuse and show the old one.
        QMetaObject::invokeMethod(
            this, [this, document] { rebuild(document); }, Qt::QueuedConnection);
        return;
    }
    // Not from inside the item's own change: the rename rebuilds the tree.
    if (wanted != document->plan(index).name)
        QMetaObject::invokeMethod(
            this,
            [document = QPointer(document), index, wanted] {
                if (document && index < document->planCount())
                    document->undoStack()->push(new RenamePlan(document, index, wanted));
            },
            Qt::QueuedConnection);
}

void PlanbaseTree::dropPlan(QDropEvent *event)
{
    // The tree never moves items itself: a drop becomes undo commands.
    QTreeWidgetItem *dragged = currentItem();
    QTreeWidgetItem *target = itemAt(event->position().toPoint());
    event->setDropAction(Qt::IgnoreAction);
    event->accept();
    if (!dragged || !target || dragged->data(0, KindRole).toInt() != PlanItem)
        return;
    PlanbaseDocument *document = documentOf(dragged);
    PlanbaseDocument *destination = documentOf(target);
    if (!document || !destination)
        return;
    const int from = dragged->data(0, PlanRole).toInt();
    const bool onPlan = target->data(0, KindRole).toInt() == PlanItem;
    if (destination != document) {
        // Onto another planbase: before the plan dropped on (after it in
        // its lower half), or at the end when dropped on the planbase.
        int to = onPlan ? target->data(0, PlanRole).toInt() : destination->planCount();
        if (onPlan && dropIndicatorPosition() == BelowItem)
            ++to;
        const bool copy =
            (event->modifiers() | QGuiApplication::keyboardModifiers()) & Qt::ControlModifier;
        QMetaObject::invokeMethod(
            this,
            [this, document = QPointer(document), destination = QPointer(destination), from, to,
             copy] {
                if (document && destination && from < document->planCount())
                    transferPlan(document, from, destination, to, copy);
            },
            Qt::QueuedConnection);
        return;
    }
    int to = onPlan ? target->data(0, PlanRole).toInt() : document->planCount() - 1;
    if (onPlan && dropIndicatorPosition() == BelowItem && to < from)
        ++to;
    if (onPlan && dropIndicatorPosition() == AboveItem && to > from)
        --to;
    if (to == from)
        return;
    QMetaObject::invokeMethod(
        this,
        [this, document, from, to] {
            document->undoStack()->push(new MovePlan(document, from, to));
            mManager->setCurrent(document, ElementPath::ofPlan(to));
        },
        Qt::QueuedConnection);
}

void PlanbaseTree::transferPlan(PlanbaseDocument *source, int from, PlanbaseDocument *destination,
                                int to, bool copy)
{
    Plan plan = source->plan(from);
    const QString name = plan.name;
    // Names are unique in a planbase: a clash gets "name 2".
    plan.name = planedit::uniquePlanName(destination->planbase(), plan.name);
    to = std::clamp(to, 0, destination->planCount());
    const QString text =
        copy ? tr("Copy plan \u201c%1\u201d from \u201c%2\u201d").arg(name, source->displayName())
             : tr("Move plan \u201c%1\u201d from \u201c%2\u201d").arg(name, source->displayName());
    auto add = std::make_unique<AddPlan>(destination, to, plan, text);
    if (copy) {
        destination->undoStack()->push(add.release());
    } else {
        // A move is one action: a step in each document's history, linked,
        // so that one undo in either puts the plan back where it was.
        auto remove = std::make_unique<RemovePlan>(source, from);
        remove->setText(
            tr("Move plan \u201c%1\u201d to \u201c%2\u201d").arg(name, destination->displayName()));
        const auto [in, out] = LinkedCommand::link(std::move(add), destination->undoStack(),
                                                   std::move(remove), source->undoStack());
        destination->undoStack()->push(in);
        source->undoStack()->push(out);
    }
    mManager->setCurrent(destination, ElementPath::ofPlan(to));
}

QTreeWidgetItem *PlanbaseTree::itemFor(const PlanbaseDocument *document,
                                       const ElementPath &path) const
{
    QTreeWidgetItem *item = topLevelItem(mManager->indexOf(document));
    if (!item || path.plan < 0)
        return item;
    QTreeWidgetItem *planItem = item->child(path.plan);
    if (!planItem || (path.variant < 0 && path.step < 0))
        return planItem;
    for (int i = 0; i < planItem->childCount(); ++i) {
        const ElementPath childPath = pathOf(planItem->child(i));
        if (childPath.variant == path.variant && childPath.step == path.step)
            return planItem->child(i);
    }
    return planItem;
}

PlanbaseDocument *PlanbaseTree::documentOf(const QTreeWidgetItem *item) const
{
    while (item && item->parent())
        item = item->parent();
    const int index = item ? indexOfTopLevelItem(const_cast<QTreeWidgetItem *>(item)) : -1;
    return index >= 0 && index < mManager->documentCount() ? mManager->document(index) : nullptr;
}

ElementPath PlanbaseTree::pathOf(const QTreeWidgetItem *item)
{
    if (!item)
        return {};
    ElementPath path;
    path.plan = item->data(0, PlanRole).toInt();
    path.variant = item->data(0, VariantRole).toInt();
    path.step = item->data(0, StepRole).toInt();
    return path;
}

void PlanbaseTree::addDocument(PlanbaseDocument *document)
{
    auto *item = makeItem(DocumentItem, document->displayName(), {});
    item->setToolTip(0, document->fileName());
    // Documents are added at the end, matching the manager's order.
    addTopLevelItem(item);
    rebuild(document);
    auto rebuildThis = [this, document] { rebuild(document); };
    // The tree lists plans, variants and steps, not what a condition says.
    connect(document, &PlanbaseDocument::changed, this,
            [rebuildThis](const PlanbaseChange &change) {
                if (change.kind != PlanbaseChange::Kind::ElementChanged)
                    rebuildThis();
            });
    connect(document, &PlanbaseDocument::fileNameChanged, this, rebuildThis);
    connect(document, &PlanbaseDocument::modifiedChanged, this, rebuildThis);
}

void PlanbaseTree::removeDocument(PlanbaseDocument *document)
{
    disconnect(document, nullptr, this, nullptr);
    delete topLevelItem(mManager->indexOf(document));
}

void PlanbaseTree::rebuild(PlanbaseDocument *document)
{
    QTreeWidgetItem *docItem = topLevelItem(mManager->indexOf(document));
    if (!docItem)
        return;
    mSyncing = true;
    QList<bool> expanded;
    for (int i = 0; i < docItem->childCount(); ++i)
        expanded.append(docItem->child(i)->isExpanded());
    qDeleteAll(docItem->takeChildren());
    docItem->setText(0, document->displayName() +
                            (document->isModified() ? QStringLiteral(" *") : QString()));
    docItem->setToolTip(0, document->fileName());
    for (int p = 0; p < document->planCount(); ++p) {
        const Plan &plan = document->plan(p);
        auto *planItem = makeItem(PlanItem, plan.name, ElementPath::ofPlan(p));
        planItem->setFlags(planItem->flags() | Qt::ItemIsEditable | Qt::ItemIsDragEnabled);
        planItem->setToolTip(0, plan.description);
        if (!plan.tags.isEmpty()) {
            planItem->setData(0, TagsRole, plan.tags.join(QStringLiteral("  ")));
            planItem->setToolTip(0, plan.description + QStringLiteral("\n") +
                                        tr("Tags: %1").arg(plan.tags.join(QStringLiteral(", "))));
        }
        docItem->addChild(planItem);
        fillPlan(planItem, plan, p);
        planItem->setExpanded(p < expanded.size() ? expanded[p] : true);
    }
    docItem->setExpanded(true);
    applyFilter(docItem, document);
    mSyncing = false;
    if (document == mManager->currentDocument())
        followCurrent();
}

void PlanbaseTree::fillPlan(QTreeWidgetItem *planItem, const Plan &plan, int planIndex)
{
    for (int v = 0; v < int(plan.variants.size()); ++v)
        planItem->addChild(makeItem(VariantItem, tr("Variant %1").arg(v + 1),
                                    ElementPath::ofVariant(planIndex, v)));
    for (int s = 0; s < int(plan.steps.size()); ++s)
        planItem->addChild(
            makeItem(StepItem, tr("Step %1").arg(s + 1), ElementPath::ofStep(planIndex, s)));
}

void PlanbaseTree::setFilter(const QString &query)
{
    if (query == mFilter)
        return;
    mFilter = query;
    for (int d = 0; d < topLevelItemCount() && d < mManager->documentCount(); ++d)
        applyFilter(topLevelItem(d), mManager->document(d));
}

void PlanbaseTree::applyFilter(QTreeWidgetItem *docItem, PlanbaseDocument *document)
{
    for (int p = 0; p < docItem->childCount() && p < document->planCount(); ++p)
        docItem->child(p)->setHidden(!planMatchesFilter(document->plan(p), mFilter));
}

QLineEdit *PlanbaseTree::createFilterBox(QWidget *parent)
{
    auto *box = new QLineEdit(parent);
    box->setObjectName(QStringLiteral("planFilter"));
    box->setPlaceholderText(tr("Filter: name, tag, region 19, pass\u2026"));
    box->setToolTip(tr("Shows the plans that match every word: a part of the name, description "
                       "or a tag; a region number (\u201cregion 19\u201d or \u201c19\u201d); "
                       "an action kind (pass, dribble, goalshot, move)"));
    box->setClearButtonEnabled(true);
    connect(box, &QLineEdit::textChanged, this, &PlanbaseTree::setFilter);
    return box;
}

void PlanbaseTree::followCurrent()
{
    PlanbaseDocument *document = mManager->currentDocument();
    ElementPath path = mManager->currentPath();
    // Conditions and actions live in the element list; the tree shows their owner.
    path.condition = -1;
    path.action = -1;
    QTreeWidgetItem *item = document ? itemFor(document, path) : nullptr;
    if (item == currentItem() && (!item || item->isSelected()))
        return;
    mSyncing = true;
    setCurrentItem(item);
    if (item)
        scrollToItem(item);
    mSyncing = false;
}

void PlanbaseTree::selectionToCurrent()
{
    if (mSyncing)
        return;
    const QList<QTreeWidgetItem *> selected = selectedItems();
    if (selected.isEmpty())
        return;
    QTreeWidgetItem *item = selected.first();
    PlanbaseDocument *document = documentOf(item);
    const ElementPath path = pathOf(item);
    const ElementPath current = mManager->currentPath();
    // Keep a selected condition or action if the coach re-clicks its owner.
    if (document == mManager->currentDocument() && current.plan == path.plan &&
        current.variant == path.variant && current.step == path.step)
        return;
    mManager->setCurrent(document, path);
}

} // namespace sc
