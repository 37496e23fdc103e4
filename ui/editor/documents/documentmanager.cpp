// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/documents/documentmanager.h"

#include "ui/editor/documents/planbasedocument.h"

#include <QFileInfo>
#include <QUndoGroup>

namespace sc {

DocumentManager::DocumentManager(QObject *parent)
    : QObject(parent), mUndoGroup(new QUndoGroup(this))
{
}

DocumentManager::~DocumentManager() = default;

int DocumentManager::indexOf(const PlanbaseDocument *document) const
{
    for (int i = 0; i < documentCount(); ++i)
        if (mDocuments[i].get() == document)
            return i;
    return -1;
}

PlanbaseDocument *DocumentManager::findByFileName(const QString &fileName) const
{
    const QString wanted = QFileInfo(fileName).canonicalFilePath();
    if (wanted.isEmpty())
        return nullptr;
    for (const auto &document : mDocuments)
        if (QFileInfo(document->fileName()).canonicalFilePath() == wanted)
            return document.get();
    return nullptr;
}

PlanbaseDocument *DocumentManager::addDocument(std::unique_ptr<PlanbaseDocument> document)
{
    PlanbaseDocument *added = document.get();
    added->setParent(nullptr);
    mDocuments.push_back(std::move(document));
    mUndoGroup->addStack(added->undoStack());
    connect(added, &PlanbaseDocument::changed, this, [this, added](const PlanbaseChange &change) {
        followPlanEdit(added, change);
        // Undo may remove the plan or step the selection points at.
        keepPathValid(added);
    });
    emit documentAdded(added);
    setCurrent(added, added->planCount() > 0 ? ElementPath::ofPlan(0) : ElementPath{});
    return added;
}

void DocumentManager::closeDocument(PlanbaseDocument *document)
{
    const int index = indexOf(document);
    if (index < 0)
        return;
    emit documentAboutToClose(document);
    mUndoGroup->removeStack(document->undoStack());
    std::unique_ptr<PlanbaseDocument> owned = std::move(mDocuments[index]);
    mDocuments.erase(mDocuments.begin() + index);
    if (mCurrent == document) {
        PlanbaseDocument *next =
            mDocuments.empty() ? nullptr
                               : mDocuments[std::min<size_t>(index, mDocuments.size() - 1)].get();
        setCurrent(next, next && next->planCount() > 0 ? ElementPath::ofPlan(0) : ElementPath{});
    }
}

void DocumentManager::setCurrent(PlanbaseDocument *document, const ElementPath &path)
{
    if (document == mCurrent && path == mCurrentPath)
        return;
    mCurrent = document;
    mCurrentPath = document ? path : ElementPath{};
    mUndoGroup->setActiveStack(document ? document->undoStack() : nullptr);
    emit currentChanged(mCurrent, mCurrentPath);
}

void DocumentManager::followPlanEdit(PlanbaseDocument *document, const PlanbaseChange &change)
{
    // The board shows the plan an edit is made to. Edits from the board and
    // the Inspector are made to the shown plan already; Undo and Redo may
    // replay edits to another one, and the coach must see them happen.
    if (document != mCurrent)
        return;
    using Kind = PlanbaseChange::Kind;
    switch (change.kind) {
    case Kind::PlanAdded:
        setCurrentPath(ElementPath::ofPlan(change.plan));
        break;
    case Kind::PlanRemoved:
        // Removing a plan before the shown one keeps the same plan shown.
        if (mCurrentPath.plan > change.plan) {
            ElementPath path = mCurrentPath;
            --path.plan;
            setCurrentPath(path);
        }
        break;
    case Kind::PlanMoved:
        setCurrentPath(ElementPath::ofPlan(change.to));
        break;
    case Kind::PlanChanged:
    case Kind::ElementChanged:
        if (change.plan >= 0 && change.plan != mCurrentPath.plan &&
            change.plan < document->planCount())
            setCurrentPath(ElementPath::ofPlan(change.plan));
        break;
    case Kind::PropertiesChanged:
        break;
    }
}

void DocumentManager::keepPathValid(PlanbaseDocument *document)
{
    if (document != mCurrent || mCurrentPath.plan < 0)
        return;
    ElementPath path = mCurrentPath;
    if (path.plan >= document->planCount()) {
        setCurrentPath(document->planCount() > 0 ? ElementPath::ofPlan(document->planCount() - 1)
                                                 : ElementPath{});
        return;
    }
    const Plan &plan = document->plan(path.plan);
    if (path.variant >= int(plan.variants.size()) || path.step >= int(plan.steps.size()))
        setCurrentPath(ElementPath::ofPlan(path.plan));
    else if (path.condition >= 0 || path.action >= 0) {
        const auto &conditions = path.variant >= 0 ? plan.variants[path.variant].conditions
                                                   : plan.steps[path.step].conditions;
        const bool stale =
            path.condition >= int(conditions.size()) ||
            (path.action >= 0 && path.action >= int(plan.steps[path.step].actions.size()));
        if (stale)
            setCurrentPath(path.variant >= 0 ? ElementPath::ofVariant(path.plan, path.variant)
                                             : ElementPath::ofStep(path.plan, path.step));
    }
}

} // namespace sc
