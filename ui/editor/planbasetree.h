// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/planbase.h"

#include <QTreeWidget>

namespace sc {

class DocumentManager;
class PlanbaseDocument;

/// The open planbases, their plans, and each plan's variants and steps.
/// Selecting an item makes it the manager's current element.
class PlanbaseTree : public QTreeWidget
{
    Q_OBJECT
public:
    /// Item data roles: what an item stands for.
    enum Role
    {
        KindRole = Qt::UserRole + 1,
        PlanRole,
        VariantRole,
        StepRole
    };
    enum Kind
    {
        DocumentItem,
        PlanItem,
        VariantItem,
        StepItem
    };

    explicit PlanbaseTree(DocumentManager *manager, QWidget *parent = nullptr);

    /// The item for @p path of @p document, nullptr if none.
    QTreeWidgetItem *itemFor(const PlanbaseDocument *document, const ElementPath &path) const;
    /// The document and path an item stands for.
    PlanbaseDocument *documentOf(const QTreeWidgetItem *item) const;
    static ElementPath pathOf(const QTreeWidgetItem *item);

protected:
    void dropEvent(QDropEvent *event) override;

private:
    void renamed(QTreeWidgetItem *item);
    void addDocument(PlanbaseDocument *document);
    void removeDocument(PlanbaseDocument *document);
    void rebuild(PlanbaseDocument *document);
    void fillPlan(QTreeWidgetItem *planItem, const Plan &plan, int planIndex);
    void followCurrent();
    void selectionToCurrent();

    DocumentManager *mManager;
    bool mSyncing = false;
};

} // namespace sc
