// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"

#include <QTreeWidget>

class QLineEdit;

namespace sc {

class DocumentManager;
class PlanbaseDocument;

/// The open planbases, their plans, and each plan's variants and steps.
/// Selecting an item makes it the manager's current element. Dragging a
/// plan reorders it within its planbase, or moves it to another open one
/// (Ctrl copies).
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
        StepRole,
        TagsRole ///< a plan's tags as shown after its name, empty for none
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

    /// Hides the plans that do not match @p query (planMatchesFilter()), in
    /// every open planbase; an empty query shows them all.
    void setFilter(const QString &query);
    QString filter() const { return mFilter; }
    /// A line edit that filters this tree as the coach types.
    QLineEdit *createFilterBox(QWidget *parent = nullptr);

    /// Plan @p from of @p source moved (or with @p copy copied) to index
    /// @p to of another open planbase, under a unique name there: what a
    /// drop onto another planbase does (Ctrl-drag copies).
    void transferPlan(PlanbaseDocument *source, int from, PlanbaseDocument *destination, int to,
                      bool copy);

    /// What a drop of the current plan at @p event's position does: reorder
    /// within its planbase, or move (Ctrl: copy) to another one.
    void dropPlan(QDropEvent *event);

protected:
    void dropEvent(QDropEvent *event) override { dropPlan(event); }

private:
    void renamed(QTreeWidgetItem *item);
    void addDocument(PlanbaseDocument *document);
    void removeDocument(PlanbaseDocument *document);
    void rebuild(PlanbaseDocument *document);
    void fillPlan(QTreeWidgetItem *planItem, const Plan &plan, int planIndex);
    void applyFilter(QTreeWidgetItem *docItem, PlanbaseDocument *document);
    void followCurrent();
    void selectionToCurrent();

    DocumentManager *mManager;
    bool mSyncing = false;
    QString mFilter;
};

} // namespace sc
