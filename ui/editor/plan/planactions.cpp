// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/plan/planactions.h"
#include "engine/model/planmirror.h"

#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasecommands.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/documents/plancommands.h"
#include "ui/editor/plan/planbasetree.h"
#include "ui/editor/plan/planedit.h"

#include "engine/model/planname.h"

#include <QAction>
#include <QMenu>
#include <QUndoStack>

namespace sc {

PlanActions::PlanActions(DocumentManager *manager, PlanbaseTree *tree, QObject *parent)
    : QObject(parent), mManager(manager), mTree(tree)
{
    mAddPlan = make(tr("&New plan"), QStringLiteral("addPlanAction"),
                    tr("Add an empty plan to the planbase"), &PlanActions::doAddPlan);
    mAddPlan->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    mDuplicate = make(tr("D&uplicate plan"), QStringLiteral("duplicatePlanAction"),
                      tr("Add a copy of the selected plan"), &PlanActions::doDuplicate);
    mDuplicate->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    mRename = make(tr("&Rename plan"), QStringLiteral("renamePlanAction"),
                   tr("Rename the selected plan"), &PlanActions::doRename);
    mRename->setShortcut(QKeySequence(Qt::Key_F2));
    mDelete = make(tr("De&lete plan"), QStringLiteral("deletePlanAction"),
                   tr("Delete the selected plan"), &PlanActions::doDelete);
    mDelete->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Delete));
    mMirror = make(tr("&Mirror plan"), QStringLiteral("mirrorPlanAction"),
                   tr("Left wing \u2194 right wing: every region across the long axis"),
                   &PlanActions::doMirror);
    mMirror->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
    mMirrorAsNew = make(tr("Mirror as ne&w plan"), QStringLiteral("mirrorPlanAsNewAction"),
                        tr("A mirrored copy of the selected plan, named for the other wing"),
                        &PlanActions::doMirrorAsNew);
    mMirrorAsNew->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
    mAddVariant =
        make(tr("Add &variant"), QStringLiteral("addVariantAction"),
             tr("Another set of entry conditions for the plan"), &PlanActions::doAddVariant);
    mDeleteVariant = make(tr("Delete varian&t"), QStringLiteral("deleteVariantAction"),
                          tr("Delete the selected variant"), &PlanActions::doDeleteVariant);
    mMoveUp = make(tr("Move plan &up"), QStringLiteral("movePlanUpAction"),
                   tr("Move the plan up the list"), &PlanActions::doMoveUp);
    mMoveUp->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Up));
    mMoveDown = make(tr("Move plan do&wn"), QStringLiteral("movePlanDownAction"),
                     tr("Move the plan down the list"), &PlanActions::doMoveDown);
    mMoveDown->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Down));
    connect(manager, &DocumentManager::currentChanged, this, &PlanActions::updateEnabled);
    updateEnabled();
}

QAction *PlanActions::make(const QString &text, const QString &objectName, const QString &tip,
                           void (PlanActions::*slot)())
{
    auto *action = new QAction(text, this);
    action->setObjectName(objectName);
    action->setToolTip(tip);
    action->setStatusTip(tip);
    connect(action, &QAction::triggered, this, slot);
    return action;
}

void PlanActions::populate(QMenu *menu) const
{
    menu->addActions({mAddPlan, mDuplicate, mRename, mDelete});
    menu->addSeparator();
    menu->addActions({mMoveUp, mMoveDown});
    menu->addSeparator();
    menu->addActions({mAddVariant, mDeleteVariant});
    menu->addSeparator();
    menu->addActions({mMirror, mMirrorAsNew});
}

void PlanActions::updateEnabled()
{
    PlanbaseDocument *document = mManager->currentDocument();
    const ElementPath path = mManager->currentPath();
    const bool plan = document && path.plan >= 0;
    mAddPlan->setEnabled(document);
    for (QAction *a : {mDuplicate, mRename, mDelete, mMirror, mMirrorAsNew, mAddVariant})
        a->setEnabled(plan);
    mMoveUp->setEnabled(plan && path.plan > 0);
    mMoveDown->setEnabled(plan && path.plan + 1 < document->planCount());
    mDeleteVariant->setEnabled(plan && path.variant >= 0 &&
                               document->plan(path.plan).variants.size() > 1);
}

void PlanActions::doAddPlan()
{
    PlanbaseDocument *document = mManager->currentDocument();
    if (!document)
        return;
    const int index = mManager->currentPath().plan >= 0 ? mManager->currentPath().plan + 1
                                                        : document->planCount();
    const Plan plan =
        planedit::emptyPlan(planedit::uniquePlanName(document->planbase(), tr("plan")));
    document->undoStack()->push(new AddPlan(document, index, plan));
    // The plan itself: the Inspector asks for its name first; the board
    // shows its first variant all the same.
    mManager->setCurrent(document, ElementPath::ofPlan(index));
}

void PlanActions::doDuplicate()
{
    PlanbaseDocument *document = mManager->currentDocument();
    const int index = mManager->currentPath().plan;
    if (!document || index < 0)
        return;
    Plan copy = document->plan(index);
    copy.name = planedit::uniquePlanName(document->planbase(), tr("%1 copy").arg(copy.name));
    document->undoStack()->push(
        new AddPlan(document, index + 1, copy,
                    tr("Duplicate plan \u201c%1\u201d").arg(document->plan(index).name)));
    mManager->setCurrent(document, ElementPath::ofPlan(index + 1));
}

void PlanActions::doRename()
{
    PlanbaseDocument *document = mManager->currentDocument();
    const int index = mManager->currentPath().plan;
    if (!document || index < 0)
        return;
    if (QTreeWidgetItem *item = mTree->itemFor(document, ElementPath::ofPlan(index)))
        mTree->editItem(item);
}

void PlanActions::doDelete()
{
    PlanbaseDocument *document = mManager->currentDocument();
    const int index = mManager->currentPath().plan;
    if (!document || index < 0)
        return;
    document->undoStack()->push(new RemovePlan(document, index));
    const int next = std::min(index, document->planCount() - 1);
    mManager->setCurrent(document, next >= 0 ? ElementPath::ofPlan(next) : ElementPath{});
}

void PlanActions::doMirror()
{
    PlanbaseDocument *document = mManager->currentDocument();
    const int index = mManager->currentPath().plan;
    if (document && index >= 0)
        document->undoStack()->push(new MirrorPlan(document, index));
}

void PlanActions::doMirrorAsNew()
{
    PlanbaseDocument *document = mManager->currentDocument();
    const int index = mManager->currentPath().plan;
    if (!document || index < 0)
        return;
    // The other wing's play beside this one, as Duplicate places its copy.
    Plan copy = mirroredPlan(document->plan(index));
    copy.name = planedit::uniquePlanName(document->planbase(), mirroredPlanName(copy.name));
    document->undoStack()->push(new AddPlan(document, index + 1, copy,
                                            tr("Mirror plan \u201c%1\u201d as \u201c%2\u201d")
                                                .arg(document->plan(index).name, copy.name)));
    mManager->setCurrent(document, ElementPath::ofPlan(index + 1));
}

void PlanActions::doAddVariant()
{
    PlanbaseDocument *document = mManager->currentDocument();
    const int index = mManager->currentPath().plan;
    if (!document || index < 0)
        return;
    // A new variant starts as a copy of the first: coaches usually vary one region.
    const Plan &plan = document->plan(index);
    const Variant variant = plan.variants.empty() ? Variant{} : plan.variants.front();
    document->undoStack()->push(new AddVariant(document, index, variant));
    mManager->setCurrent(
        document, ElementPath::ofVariant(index, int(document->plan(index).variants.size()) - 1));
}

void PlanActions::doDeleteVariant()
{
    PlanbaseDocument *document = mManager->currentDocument();
    const ElementPath path = mManager->currentPath();
    if (!document || path.plan < 0 || path.variant < 0)
        return;
    document->undoStack()->push(new RemoveVariant(document, path.plan, path.variant));
    mManager->setCurrent(document,
                         ElementPath::ofVariant(path.plan, std::max(0, path.variant - 1)));
}

void PlanActions::doMoveUp()
{
    move(-1);
}

void PlanActions::doMoveDown()
{
    move(+1);
}

void PlanActions::move(int delta)
{
    PlanbaseDocument *document = mManager->currentDocument();
    const int index = mManager->currentPath().plan;
    if (!document || index < 0 || index + delta < 0 || index + delta >= document->planCount())
        return;
    document->undoStack()->push(new MovePlan(document, index, index + delta));
    mManager->setCurrent(document, ElementPath::ofPlan(index + delta));
}

} // namespace sc
