// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"

#include <QObject>

#include <memory>
#include <vector>

class QUndoGroup;

namespace sc {

class PlanbaseDocument;
struct PlanbaseChange;

/// The open planbases and what the coach is looking at: the current document
/// and the element selected in it. Panels are handed this object and listen
/// to it; nothing reaches it through a global.
class DocumentManager : public QObject
{
    Q_OBJECT
public:
    explicit DocumentManager(QObject *parent = nullptr);
    ~DocumentManager() override;

    int documentCount() const { return int(mDocuments.size()); }
    PlanbaseDocument *document(int index) const { return mDocuments.at(index).get(); }
    int indexOf(const PlanbaseDocument *document) const;
    /// The open document whose file is @p fileName (compared canonically), if any.
    PlanbaseDocument *findByFileName(const QString &fileName) const;

    /// Takes ownership and makes it current.
    PlanbaseDocument *addDocument(std::unique_ptr<PlanbaseDocument> document);
    void closeDocument(PlanbaseDocument *document);

    PlanbaseDocument *currentDocument() const { return mCurrent; }
    /// The selected element of the current document; plan -1 when none.
    const ElementPath &currentPath() const { return mCurrentPath; }
    void setCurrent(PlanbaseDocument *document, const ElementPath &path = {});
    void setCurrentPath(const ElementPath &path) { setCurrent(mCurrent, path); }

    /// The undo stacks of all documents; the active one follows the current document.
    QUndoGroup *undoGroup() const { return mUndoGroup; }

signals:
    void documentAdded(sc::PlanbaseDocument *document);
    void documentAboutToClose(sc::PlanbaseDocument *document);
    void currentChanged(sc::PlanbaseDocument *document, const sc::ElementPath &path);

private:
    /// Shows the plan that @p change (of @p document) was made to.
    void followPlanEdit(PlanbaseDocument *document, const PlanbaseChange &change);
    void keepPathValid(PlanbaseDocument *document);

    std::vector<std::unique_ptr<PlanbaseDocument>> mDocuments;
    PlanbaseDocument *mCurrent = nullptr;
    ElementPath mCurrentPath;
    QUndoGroup *mUndoGroup;
};

} // namespace sc
