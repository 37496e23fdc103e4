// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"
#include "ui/editor/documents/documentfollower.h"

#include <QTreeWidget>

namespace sc {

class DocumentManager;
class PlanbaseDocument;

/// The conditions and actions of the selected plan, variant or step, grouped
/// by their owner; selecting one makes it the current element.
class ElementList : public QTreeWidget
{
    Q_OBJECT
public:
    enum Role
    {
        PathRole = Qt::UserRole + 1
    };

    explicit ElementList(DocumentManager *manager, QWidget *parent = nullptr);

    static ElementPath pathOf(const QTreeWidgetItem *item);

private:
    void setDocument(PlanbaseDocument *document);
    void rebuild();
    void addVariant(const Plan &plan, int planIndex, int variant);
    void addStep(const Plan &plan, int planIndex, int step);
    void followCurrent();
    void selectionToCurrent();

    DocumentManager *mManager;
    DocumentFollower<PlanbaseDocument> mDocument;
    ElementPath mShown; ///< the plan, variant or step listed
    bool mSyncing = false;
};

} // namespace sc
