// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/diagnostic.h"
#include "engine/model/planbase.h"

#include <QPointer>
#include <QTreeWidget>

namespace sc {

class DocumentManager;
class PlanbaseDocument;

/// What is wrong: files that failed to load (FILE:LINE:COLUMN diagnostics)
/// and, live, the engine validator's verdict on every open planbase.
/// Activating a validation problem selects the element at fault.
class ProblemsPanel : public QTreeWidget
{
    Q_OBJECT
public:
    explicit ProblemsPanel(DocumentManager *manager, QWidget *parent = nullptr);

    /// Shows the diagnostics of a file that could not be opened.
    void addLoadDiagnostics(const QString &fileName, const Diagnostics &diagnostics);
    void clearLoadDiagnostics();
    int problemCount() const;

signals:
    void problemCountChanged(int count);

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    void watch(PlanbaseDocument *document);
    void forget(PlanbaseDocument *document);
    void validate(PlanbaseDocument *document);
    void activate(QTreeWidgetItem *item);
    void emitCount();

    DocumentManager *mManager;
    QTreeWidgetItem *mLoadRoot = nullptr;
    QTreeWidgetItem *mAllClear = nullptr;
};

} // namespace sc
