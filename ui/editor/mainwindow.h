// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMainWindow>
#include <QStringList>

class QDockWidget;

namespace sc {

class DocumentManager;
class ElementList;
class PlanbaseTree;
class ProblemsPanel;

/// Assembles the panels and the menus around the canvas; the work is done
/// by the documents, the tools and the panels themselves.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    DocumentManager *documentManager() const { return mManager; }
    PlanbaseTree *planbaseTree() const { return mTree; }
    ElementList *elementList() const { return mElements; }
    ProblemsPanel *problemsPanel() const { return mProblems; }

    /// Opens each file; those that fail are listed with their diagnostics in
    /// the problems panel. Returns the number of files opened.
    int openFiles(const QStringList &fileNames);

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    QDockWidget *addPanel(const QString &title, const QString &objectName, QWidget *panel,
                          Qt::DockWidgetArea area);
    void createMenus();
    void openWithDialog();
    void updateTitle();

    DocumentManager *mManager;
    PlanbaseTree *mTree;
    ElementList *mElements;
    ProblemsPanel *mProblems;
    QDockWidget *mProblemsDock = nullptr;
    QMenu *mViewMenu = nullptr;
};

} // namespace sc
