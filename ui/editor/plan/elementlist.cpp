// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/plan/elementlist.h"

#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/plan/elementpathdata.h"
#include "ui/editor/plan/elementtext.h"

#include <QTreeWidgetItemIterator>

namespace sc {

namespace {

QTreeWidgetItem *makeItem(QTreeWidgetItem *parent, const QString &text, const ElementPath &path)
{
    auto *item = new QTreeWidgetItem(parent, {text});
    item->setData(0, ElementList::PathRole, elementPathToVariant(path));
    return item;
}

ElementPath ownerOf(ElementPath p)
{
    p.condition = -1;
    p.action = -1;
    return p;
}

} // namespace

ElementList::ElementList(DocumentManager *manager, QWidget *parent)
    : QTreeWidget(parent), mManager(manager)
{
    setObjectName(QStringLiteral("elementList"));
    setHeaderHidden(true);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setRootIsDecorated(false);
    connect(manager, &DocumentManager::currentChanged, this, &ElementList::followCurrent);
    connect(this, &QTreeWidget::itemSelectionChanged, this, &ElementList::selectionToCurrent);
    followCurrent();
}

ElementPath ElementList::pathOf(const QTreeWidgetItem *item)
{
    return item ? elementPathFromVariant(item->data(0, PathRole)) : ElementPath{};
}

void ElementList::setDocument(PlanbaseDocument *document)
{
    mDocument.follow(document, [this](PlanbaseDocument *followed) {
        return std::vector{
            connect(followed, &PlanbaseDocument::changed, this, &ElementList::rebuild)};
    });
}

void ElementList::rebuild()
{
    mSyncing = true;
    clear();
    if (mDocument && mShown.plan >= 0 && mShown.plan < mDocument->planCount()) {
        const Plan &plan = mDocument->plan(mShown.plan);
        if (mShown.variant >= 0 && mShown.variant < int(plan.variants.size())) {
            addVariant(plan, mShown.plan, mShown.variant);
        } else if (mShown.step >= 0 && mShown.step < int(plan.steps.size())) {
            addStep(plan, mShown.plan, mShown.step);
        } else {
            for (int v = 0; v < int(plan.variants.size()); ++v)
                addVariant(plan, mShown.plan, v);
            for (int s = 0; s < int(plan.steps.size()); ++s)
                addStep(plan, mShown.plan, s);
        }
    }
    expandAll();
    mSyncing = false;
    followCurrent();
}

void ElementList::addVariant(const Plan &plan, int planIndex, int variant)
{
    auto *group = makeItem(invisibleRootItem(), tr("Variant %1 \u2014 conditions").arg(variant + 1),
                           ElementPath::ofVariant(planIndex, variant));
    group->setFlags(Qt::ItemIsEnabled);
    const auto &conditions = plan.variants[variant].conditions;
    for (int c = 0; c < int(conditions.size()); ++c)
        makeItem(group, describeCondition(conditions[c]),
                 ElementPath::ofVariantCondition(planIndex, variant, c));
}

void ElementList::addStep(const Plan &plan, int planIndex, int step)
{
    const Step &s = plan.steps[step];
    if (!s.conditions.empty()) {
        auto *group = makeItem(invisibleRootItem(), tr("Step %1 \u2014 conditions").arg(step + 1),
                               ElementPath::ofStep(planIndex, step));
        group->setFlags(Qt::ItemIsEnabled);
        for (int c = 0; c < int(s.conditions.size()); ++c)
            makeItem(group, describeCondition(s.conditions[c]),
                     ElementPath::ofStepCondition(planIndex, step, c));
    }
    auto *group = makeItem(invisibleRootItem(), tr("Step %1 \u2014 actions").arg(step + 1),
                           ElementPath::ofStep(planIndex, step));
    group->setFlags(Qt::ItemIsEnabled);
    for (int a = 0; a < int(s.actions.size()); ++a)
        makeItem(group, describeAction(s.actions[a]), ElementPath::ofAction(planIndex, step, a));
}

void ElementList::followCurrent()
{
    setDocument(mManager->currentDocument());
    const ElementPath path = mManager->currentPath();
    ElementPath shown = ownerOf(path);
    // A condition or action picked here keeps its owner's list on screen.
    if ((path.condition >= 0 || path.action >= 0) && mShown.plan == path.plan &&
        mShown.variant < 0 && mShown.step < 0)
        shown = mShown;
    if (shown != mShown) {
        mShown = shown;
        rebuild();
        return;
    }
    mSyncing = true;
    clearSelection();
    for (QTreeWidgetItemIterator it(this); *it; ++it) {
        if ((path.condition >= 0 || path.action >= 0) && pathOf(*it) == path) {
            setCurrentItem(*it);
            scrollToItem(*it);
        }
    }
    mSyncing = false;
}

void ElementList::selectionToCurrent()
{
    if (mSyncing)
        return;
    const QList<QTreeWidgetItem *> selected = selectedItems();
    if (!selected.isEmpty())
        mManager->setCurrentPath(pathOf(selected.first()));
}

} // namespace sc
