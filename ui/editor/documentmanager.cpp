// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/documentmanager.h"

#include "ui/editor/planbasedocument.h"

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
    // Undo may remove the plan or step the selection points at.
    connect(added, &PlanbaseDocument::changed, this, [this, added] { keepPathValid(added); });
    followPlanEdits(added);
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

void DocumentManager::followPlanEdits(PlanbaseDocument *document)
{
    // The board shows the plan an edit is made to. Edits from the board and
    // the Inspector are made to the shown plan already; Undo and Redo may
    // replay edits to another one, and the coach must see them happen.
    connect(document, &PlanbaseDocument::planAdded, this, [this, document](int index) {
        if (document == mCurrent)
            setCurrentPath(ElementPath::ofPlan(index));
    });
    // Removing a plan before the shown one keeps the same plan shown.
    connect(document, &PlanbaseDocument::planRemoved, this, [this, document](int index) {
        if (document == mCurrent && mCurrentPath.plan > index) {
            ElementPath path = mCurrentPath;
            --path.plan;
            setCurrentPath(path);
        }
    });
    connect(document, &PlanbaseDocument::planMoved, this, [this, document](int, int to) {
        if (document == mCurrent)
            setCurrentPath(ElementPath::ofPlan(to));
    });
    auto show = [this, document](int plan) {
        if (document == mCurrent && plan >= 0 && plan != mCurrentPath.plan &&
            plan < document->planCount())
            setCurrentPath(ElementPath::ofPlan(plan));
    };
    connect(document, &PlanbaseDocument::planChanged, this, show);
    connect(document, &PlanbaseDocument::elementChanged, this,
            [show](const ElementPath &path) { show(path.plan); });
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
