// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/mainwindow.h"

#include "ui/editor/documentmanager.h"
#include "ui/editor/elementlist.h"
#include "ui/editor/planbasedocument.h"
#include "ui/editor/planbasetree.h"
#include "ui/editor/problemspanel.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

namespace sc {

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent), mManager(new DocumentManager(this)), mTree(new PlanbaseTree(mManager)),
      mElements(new ElementList(mManager)), mProblems(new ProblemsPanel(mManager))
{
    setObjectName(QStringLiteral("strategistMainWindow"));
    auto *placeholder = new QLabel(tr("The field canvas will be drawn here."));
    placeholder->setAlignment(Qt::AlignCenter);
    placeholder->setMinimumSize(480, 320);
    setCentralWidget(placeholder);

    createMenus();
    addPanel(tr("Planbases"), QStringLiteral("planbasesDock"), mTree, Qt::LeftDockWidgetArea);
    addPanel(tr("Conditions and actions"), QStringLiteral("elementsDock"), mElements,
             Qt::RightDockWidgetArea);
    mProblemsDock = addPanel(tr("Problems"), QStringLiteral("problemsDock"), mProblems,
                             Qt::BottomDockWidgetArea);

    connect(mManager, &DocumentManager::currentChanged, this, &MainWindow::updateTitle);
    connect(mProblems, &ProblemsPanel::problemCountChanged, this, [this](int count) {
        mProblemsDock->setWindowTitle(count ? tr("Problems (%1)").arg(count) : tr("Problems"));
    });
    statusBar()->showMessage(tr("Open a planbase to browse its plans."));

    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
    updateTitle();
}

MainWindow::~MainWindow() = default;

int MainWindow::openFiles(const QStringList &fileNames)
{
    int opened = 0;
    for (const QString &fileName : fileNames) {
        if (PlanbaseDocument *open = mManager->findByFileName(fileName)) {
            mManager->setCurrent(open, mManager->currentPath());
            ++opened;
            continue;
        }
        Diagnostics diagnostics;
        std::unique_ptr<PlanbaseDocument> document = PlanbaseDocument::load(fileName, &diagnostics);
        if (!document) {
            mProblems->addLoadDiagnostics(fileName, diagnostics);
            mProblemsDock->show();
            mProblemsDock->raise();
            continue;
        }
        mManager->addDocument(std::move(document));
        ++opened;
    }
    statusBar()->showMessage(
        tr("Opened %1 of %n file(s).", nullptr, int(fileNames.size())).arg(opened), 5000);
    return opened;
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState());
    event->accept();
}

QDockWidget *MainWindow::addPanel(const QString &title, const QString &objectName, QWidget *panel,
                                  Qt::DockWidgetArea area)
{
    auto *dock = new QDockWidget(title, this);
    dock->setObjectName(objectName);
    dock->setWidget(panel);
    addDockWidget(area, dock);
    mViewMenu->addAction(dock->toggleViewAction());
    return dock;
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    QAction *open = file->addAction(tr("&Open\u2026"), this, &MainWindow::openWithDialog);
    open->setShortcut(QKeySequence::Open);
    open->setToolTip(tr("Open one or more planbases"));
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    mViewMenu = menuBar()->addMenu(tr("&View"));
}

void MainWindow::openWithDialog()
{
    const QStringList fileNames = QFileDialog::getOpenFileNames(
        this, tr("Open planbases"), QString(), tr("Planbases (*.planbase.xml);;XML files (*.xml)"));
    const int opened = openFiles(fileNames);
    if (opened < fileNames.size())
        QMessageBox::warning(this, tr("Could not open"),
                             tr("%n file(s) could not be opened; the Problems panel says why.",
                                nullptr, int(fileNames.size() - opened)));
}

void MainWindow::updateTitle()
{
    PlanbaseDocument *document = mManager->currentDocument();
    setWindowTitle(document ? tr("%1[*] \u2014 Strategist").arg(document->displayName())
                            : tr("Strategist"));
    setWindowModified(document && document->isModified());
}

} // namespace sc
