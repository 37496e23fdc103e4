// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/shell/problemspanel.h"

#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/plan/elementpathdata.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QStyledItemDelegate>
#include <QTimer>

#include "engine/io/planbasevalidator.h"

namespace sc {

namespace {

enum Role
{
    DocumentRole = Qt::UserRole + 1,
    PathRole
};

// A tree row's height for its text wrapped at the column's width: the
// default delegate measures the text unwrapped, so long rows stayed one line.
class WrappingDelegate : public QStyledItemDelegate
{
public:
    explicit WrappingDelegate(QTreeView *view) : QStyledItemDelegate(view), mView(view) {}

    QSize sizeHint(const QStyleOptionViewItem &option, const QModelIndex &index) const override
    {
        int depth = mView->rootIsDecorated() ? 1 : 0;
        for (QModelIndex p = index.parent(); p.isValid(); p = p.parent())
            ++depth;
        QStyleOptionViewItem wrapped = option;
        const int width = mView->columnWidth(index.column()) - depth * mView->indentation();
        wrapped.rect = QRect(0, 0, std::max(60, width), 1); // valid: the style wraps
        wrapped.features |= QStyleOptionViewItem::WrapText;
        return QStyledItemDelegate::sizeHint(wrapped, index);
    }

private:
    QTreeView *mView;
};

} // namespace

ProblemsPanel::ProblemsPanel(DocumentManager *manager, QWidget *parent)
    : QTreeWidget(parent), mManager(manager)
{
    setObjectName(QStringLiteral("problemsPanel"));
    setHeaderHidden(true);
    setRootIsDecorated(true);
    setWordWrap(true);
    // Long messages wrap instead of being cut off.
    setUniformRowHeights(false);
    header()->setStretchLastSection(true);
    header()->setSectionResizeMode(QHeaderView::Stretch);
    setTextElideMode(Qt::ElideNone);
    setItemDelegate(new WrappingDelegate(this));
    for (int i = 0; i < manager->documentCount(); ++i)
        watch(manager->document(i));
    connect(manager, &DocumentManager::documentAdded, this, &ProblemsPanel::watch);
    connect(manager, &DocumentManager::documentAboutToClose, this, &ProblemsPanel::forget);
    connect(this, &QTreeWidget::itemActivated, this, &ProblemsPanel::activate);
    connect(this, &QTreeWidget::itemClicked, this, &ProblemsPanel::activate);
}

void ProblemsPanel::resizeEvent(QResizeEvent *event)
{
    QTreeWidget::resizeEvent(event);
    // Wrapped rows take their height from the width: lay them out again.
    scheduleDelayedItemsLayout();
}

void ProblemsPanel::addLoadDiagnostics(const QString &fileName, const Diagnostics &diagnostics)
{
    if (!mLoadRoot) {
        mLoadRoot = new QTreeWidgetItem(this, {tr("Files that could not be opened")});
        mLoadRoot->setIcon(0, style()->standardIcon(QStyle::SP_MessageBoxCritical));
    }
    auto *fileItem = new QTreeWidgetItem(mLoadRoot, {QFileInfo(fileName).fileName()});
    fileItem->setToolTip(0, fileName);
    for (const Diagnostic &d : diagnostics) {
        auto *item = new QTreeWidgetItem(fileItem, {d.toString()});
        item->setToolTip(0, d.toString());
    }
    expandAll();
    emitCount();
}

void ProblemsPanel::clearLoadDiagnostics()
{
    delete mLoadRoot;
    mLoadRoot = nullptr;
    emitCount();
}

int ProblemsPanel::problemCount() const
{
    int count = 0;
    for (int i = 0; i < topLevelItemCount(); ++i) {
        QTreeWidgetItem *group = topLevelItem(i);
        if (group == mAllClear)
            continue;
        if (group == mLoadRoot) {
            for (int f = 0; f < group->childCount(); ++f)
                count += group->child(f)->childCount();
        } else {
            count += group->childCount();
        }
    }
    return count;
}

void ProblemsPanel::watch(PlanbaseDocument *document)
{
    auto *group = new QTreeWidgetItem(this, {document->displayName()});
    group->setData(0, DocumentRole, QVariant::fromValue<QObject *>(document));
    group->setHidden(true);
    // Validation runs after the edit settles, not inside every drag event.
    auto *timer = new QTimer(group->treeWidget());
    timer->setSingleShot(true);
    timer->setInterval(150);
    timer->setObjectName(QStringLiteral("validationTimer"));
    connect(timer, &QTimer::timeout, this, [this, document] { validate(document); });
    connect(document, &PlanbaseDocument::changed, timer, qOverload<>(&QTimer::start));
    connect(document, &QObject::destroyed, timer, &QObject::deleteLater);
    validate(document);
}

void ProblemsPanel::forget(PlanbaseDocument *document)
{
    for (int i = 0; i < topLevelItemCount(); ++i)
        if (topLevelItem(i)->data(0, DocumentRole).value<QObject *>() == document)
            delete topLevelItem(i);
    disconnect(document, nullptr, this, nullptr);
    emitCount();
}

void ProblemsPanel::validate(PlanbaseDocument *document)
{
    QTreeWidgetItem *group = nullptr;
    for (int i = 0; i < topLevelItemCount(); ++i)
        if (topLevelItem(i)->data(0, DocumentRole).value<QObject *>() == document)
            group = topLevelItem(i);
    if (!group)
        return;
    qDeleteAll(group->takeChildren());
    for (const ValidationIssue &issue : validatePlanbase(document->planbase())) {
        auto *item = new QTreeWidgetItem(group, {issue.message});
        item->setIcon(0, style()->standardIcon(QStyle::SP_MessageBoxWarning));
        item->setData(0, DocumentRole, QVariant::fromValue<QObject *>(document));
        item->setData(0, PathRole, elementPathToVariant(issue.path));
        item->setToolTip(0, tr("%1\n\nClick to select the element at fault.").arg(issue.message));
    }
    group->setText(
        0,
        tr("%1 \u2014 %n problem(s)", nullptr, group->childCount()).arg(document->displayName()));
    group->setHidden(group->childCount() == 0);
    group->setExpanded(true);
    emitCount();
}

void ProblemsPanel::activate(QTreeWidgetItem *item)
{
    auto *document =
        qobject_cast<PlanbaseDocument *>(item->data(0, DocumentRole).value<QObject *>());
    if (!document || !item->parent())
        return;
    mManager->setCurrent(document, elementPathFromVariant(item->data(0, PathRole)));
}

void ProblemsPanel::emitCount()
{
    const int count = problemCount();
    // Say so when all is well, rather than show an empty box.
    if (!mAllClear) {
        mAllClear = new QTreeWidgetItem({tr("No problems: every open planbase is valid.")});
        mAllClear->setFlags(Qt::ItemIsEnabled);
        mAllClear->setIcon(0, style()->standardIcon(QStyle::SP_DialogApplyButton));
        addTopLevelItem(mAllClear);
    }
    mAllClear->setHidden(count > 0 || mManager->documentCount() == 0);
    emit problemCountChanged(count);
}

} // namespace sc
