// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/shell/mainwindow.h"

#include "ui/editor/plan/planplayer.h"
#include "ui/editor/shell/aboutbox.h"

#include "ui/canvas/fieldcanvas.h"
#include "ui/editor/coach/coachcontroller.h"
#include "ui/editor/coach/coachpanel.h"
#include "ui/editor/coach/memorypanel.h"
#if SC_HAVE_PHYSICS
#include "ui/editor/coach/physicspanel.h"
#endif
#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/filecontroller.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/documents/recoverymanager.h"
#include "ui/editor/documents/situationdocument.h"
#include "ui/editor/live/liveactions.h"
#include "ui/editor/live/livecontroller.h"
#include "ui/editor/live/timelinebar.h"
#include "ui/editor/plan/boardcontroller.h"
#include "ui/editor/plan/elementlist.h"
#include "ui/editor/plan/inspector.h"
#include "ui/editor/plan/palette.h"
#include "ui/editor/plan/planactions.h"
#include "ui/editor/plan/planbasetree.h"
#include "ui/editor/plan/planplayer.h"
#include "ui/editor/plan/stepstrip.h"
#include "ui/editor/plan/thumbnailrenderer.h"
#include "ui/editor/shell/exportactions.h"
#include "ui/editor/shell/problemspanel.h"
#include "ui/editor/situation/situationactions.h"
#include "ui/editor/situation/situationcontroller.h"
#include "ui/editor/situation/situationpalette.h"
#include "ui/editor/tools/abstracttool.h"
#include "ui/editor/tools/toolmanager.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QSignalBlocker>
#include <QStackedWidget>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoGroup>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

namespace sc {

MainWindow::MainWindow(QWidget *parent, const QString &recoveryDirectory)
    : QMainWindow(parent), mManager(new DocumentManager(this)),
      mFiles(new FileController(mManager, this, this)),
      mRecovery(new RecoveryManager(mManager, this, recoveryDirectory)), mCanvas(new FieldCanvas),
      mBoard(new BoardController(mManager, mCanvas, this)), mTools(new ToolManager(mBoard, this)),
      mTree(new PlanbaseTree(mManager)), mPlanActions(new PlanActions(mManager, mTree, this)),
      mElements(new ElementList(mManager)), mInspector(new Inspector(mManager)),
      mSteps(new StepStrip(mManager)), mProblems(new ProblemsPanel(mManager)),
      mPalette(new Palette(mTools, mBoard)),
      mSituation(new SituationController(mManager, mCanvas, this)),
      mSituationActions(new SituationActions(mSituation, this, this)),
      mSituationPalette(new SituationPalette(mSituation)),
      mLive(new LiveController(mSituation, this)),
      mLiveActions(new LiveActions(mLive, mSituationActions, mSituation, this, this)),
      mExports(new ExportActions(mManager, mCanvas, this, this)), mPalettes(new QStackedWidget)
{
    setObjectName(QStringLiteral("strategistMainWindow"));
    setUpCanvas();
    createMenus();
    createDocks();
    createStatusBar();
    connectReports();
    connectTitle();
    restoreWindowState();
}

void MainWindow::setUpCanvas()
{
    mCanvas->setObjectName(QStringLiteral("fieldCanvas"));
    mCanvas->setMinimumSize(480, 320);
    setCentralWidget(mCanvas);
    mPalette->acceptDropsOn(mCanvas);
    mSituationPalette->acceptDropsOn(mCanvas);
    mPalettes->addWidget(mPalette);
    mPalettes->addWidget(mSituationPalette);
    mThumbnails = std::make_unique<ThumbnailRenderer>();
    mSteps->setThumbnailRenderer(
        [this](const Planbase &planbase, int plan, int variant, int step, QSize size) {
            return mThumbnails->render(planbase, plan, variant, step, size);
        });
}

void MainWindow::createMenus()
{
    createFileMenu();
    createEditMenu();
    createPlanMenu();
    QMenu *toolsMenu = menuBar()->addMenu(tr("&Tools"));
    toolsMenu->addActions(mTools->actions());
    createViewMenu();
    createToolBars();
    createStepShortcuts();
    connectSituation();
    connectLive();
    addHelpMenu(this);
}

void MainWindow::createPlanMenu()
{
    QMenu *plan = menuBar()->addMenu(tr("&Plan"));
    mPlanActions->populate(plan);
    // The same commands on the tree's context menu.
    mTree->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(mTree, &QWidget::customContextMenuRequested, this, [this](const QPoint &pos) {
        QMenu menu;
        mPlanActions->populate(&menu);
        menu.exec(mTree->viewport()->mapToGlobal(pos));
    });
    plan->addSeparator();
    addStepActions(plan);
    addPlayAction(plan);
}

void MainWindow::addStepActions(QMenu *plan)
{
    QAction *addStep = plan->addAction(tr("Add &step"), mSteps, &StepStrip::addStep);
    addStep->setObjectName(QStringLiteral("addStepAction"));
    addStep->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    QAction *deleteStep = plan->addAction(tr("Delete st&ep"), mSteps, &StepStrip::removeStep);
    deleteStep->setObjectName(QStringLiteral("deleteStepAction"));
    // As the strip's + and − buttons: only with a plan to add to or delete from.
    connect(mSteps, &StepStrip::stepButtonsChanged, this,
            [addStep, deleteStep](bool add, bool remove) {
                addStep->setEnabled(add);
                deleteStep->setEnabled(remove);
            });
    addStep->setEnabled(mSteps->canAddStep());
    deleteStep->setEnabled(mSteps->canRemoveStep());
}

void MainWindow::addPlayAction(QMenu *plan)
{
    // Playing the plan on the board, from the menu or the strip's buttons.
    mPlayer = new PlanPlayer(mBoard, this);
    mSteps->setPlayer(mPlayer);
    QAction *playPlan = plan->addAction(tr("Pla&y plan"), mPlayer, &PlanPlayer::togglePlay);
    playPlan->setObjectName(QStringLiteral("playPlanAction"));
    // F5: Ctrl+Space toggles the selection in the tree.
    playPlan->setShortcut(QKeySequence(Qt::Key_F5));
    connect(mPlayer, &PlanPlayer::stateChanged, playPlan, [this, playPlan] {
        playPlan->setEnabled(mPlayer->canPlay());
        playPlan->setText(mPlayer->isPlaying() ? tr("Pa&use plan") : tr("Pla&y plan"));
    });
}

void MainWindow::createDocks()
{
    // The step strip runs under the board only; the side panels take the full height.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    QDockWidget *treeDock = addPanel(tr("Planbases"), QStringLiteral("planbasesDock"),
                                     treeWithFilterBox(), Qt::LeftDockWidgetArea);
    addPanel(tr("Palette"), QStringLiteral("paletteDock"), mPalettes, Qt::LeftDockWidgetArea);
    createInspectorAndCoachDocks();
    QDockWidget *elementsDock =
        addPanel(tr("Conditions and actions"), QStringLiteral("elementsDock"), mElements,
                 Qt::RightDockWidgetArea);
    QDockWidget *historyDock = addPanel(tr("History"), QStringLiteral("historyDock"),
                                        createHistoryView(), Qt::RightDockWidgetArea);
    QDockWidget *stepsDock =
        addPanel(tr("Steps"), QStringLiteral("stepsDock"), mSteps, Qt::BottomDockWidgetArea);
    createTimelineDock(stepsDock);
    mProblemsDock = addPanel(tr("Problems"), QStringLiteral("problemsDock"), mProblems,
                             Qt::RightDockWidgetArea);
    tabifyDockWidget(elementsDock, historyDock);
    elementsDock->raise();
    resizeDocks({treeDock, mInspectorDock}, {250, 340}, Qt::Horizontal);
    resizeDocks({mInspectorDock, elementsDock, mProblemsDock}, {250, 300, 170}, Qt::Vertical);
    resizeDocks({treeDock}, {260}, Qt::Vertical);
    resizeDocks({stepsDock}, {mSteps->sizeHint().height()}, Qt::Vertical);
}

void MainWindow::createInspectorAndCoachDocks()
{
    // The form's rows change with the selection; they must not widen the
    // dock and so move the board beside it.
    mInspector->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    mInspectorDock = addPanel(tr("Inspector"), QStringLiteral("inspectorDock"), mInspector,
                              Qt::RightDockWidgetArea);
    // The Coach panel: what would the Coach pick here, and why.
    mCoach = new CoachController(mManager, mSituation, mInspector, this);
    mCoachDock = addPanel(tr("Coach"), QStringLiteral("coachDock"), mCoach->panel(),
                          Qt::RightDockWidgetArea);
    tabifyDockWidget(mInspectorDock, mCoachDock);
#if SC_HAVE_PHYSICS
    connect(mCoach->panel()->physics(), &PhysicsPanel::openInLive, mLiveActions,
            &LiveActions::openLog);
#endif
    mInspectorDock->raise();
}

QWidget *MainWindow::createHistoryView()
{
    auto *history = new QUndoView(mManager->undoGroup());
    history->setObjectName(QStringLiteral("undoHistory"));
    history->setEmptyLabel(tr("<opened>"));
    return history;
}

void MainWindow::createTimelineDock(QDockWidget *stepsDock)
{
    // Live mode's timeline, under the board and the steps, the board's full width.
    mTimelineDock = addPanel(tr("Timeline"), QStringLiteral("timelineDock"),
                             new TimelineBar(mLive, mLiveActions), Qt::BottomDockWidgetArea);
    splitDockWidget(stepsDock, mTimelineDock, Qt::Vertical);
    mTimelineDock->hide(); // until Live mode: Plan mode's layout stays as it was
}

void MainWindow::createStatusBar()
{
    mToolStatus = new QLabel;
    mToolStatus->setObjectName(QStringLiteral("toolStatus"));
    statusBar()->addWidget(mToolStatus, 1);
    connect(mBoard, &BoardController::statusTextChanged, this, [this](const QString &text) {
        if (mMode == EditorMode::Plan)
            mToolStatus->setText(text);
    });
    auto *regionStatus = new QLabel;
    regionStatus->setObjectName(QStringLiteral("regionStatus"));
    regionStatus->setMinimumWidth(90);
    statusBar()->addPermanentWidget(regionStatus);
    connect(mCanvas, &FieldCanvas::fieldHovered, regionStatus,
            [regionStatus](const Vec2 &, int region) {
                regionStatus->setText(region ? tr("Region %1").arg(region) : QString());
            });
    if (mBoard->tool())
        mToolStatus->setText(mBoard->tool()->statusText());
}

void MainWindow::connectReports()
{
    connect(mFiles, &FileController::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 4000); });
    connect(mFiles, &FileController::loadFailed, this, &MainWindow::showLoadFailure);
    connect(mFiles, &FileController::saveFailed, this, &MainWindow::showSaveFailure);
    connect(mExports, &ExportActions::saveFailed, this, &MainWindow::showSaveFailure);
    connect(mExports, &ExportActions::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 4000); });
    connect(mFiles, &FileController::recentFilesChanged, this, &MainWindow::updateRecentMenu);
    connect(mProblems, &ProblemsPanel::problemCountChanged, this, [this](int count) {
        mProblemsDock->setWindowTitle(count ? tr("Problems (%1)").arg(count) : tr("Problems"));
    });
}

void MainWindow::connectTitle()
{
    connect(mManager, &DocumentManager::currentChanged, this, &MainWindow::updateTitle);
    connect(mManager, &DocumentManager::documentAdded, this, [this](PlanbaseDocument *document) {
        connect(document, &PlanbaseDocument::modifiedChanged, this, &MainWindow::updateTitle);
        connect(document, &PlanbaseDocument::fileNameChanged, this, &MainWindow::updateTitle);
        connect(document, &PlanbaseDocument::changed, this, [this](const PlanbaseChange &change) {
            if (change.kind == PlanbaseChange::Kind::PropertiesChanged)
                updateTitle(); // the title shows the planbase's name
        });
    });
}

void MainWindow::restoreWindowState()
{
    // The first start fits the screen: on 1280x720 a 1400x900 window hid
    // the Coach dock's right half off the screen.
    QSize size(1400, 900);
    if (const QScreen *shown = screen())
        size = size.boundedTo(shown->availableGeometry().size());
    resize(size);
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
    mTimelineDock->setVisible(mMode == EditorMode::Live);
    updateRecentMenu();
    updateTitle();
}

MainWindow::~MainWindow()
{
    // A field still being edited would apply itself when its focus goes, in
    // the middle of the teardown: drop it (closeEvent() has applied it).
    if (QWidget *field = focusedField()) {
        const QSignalBlocker quiet(field);
        field->clearFocus();
    }
    // The board talks to the canvas and the strip to the renderer; take them down first.
    mSteps->setThumbnailRenderer({});
    delete mBoard;
    mBoard = nullptr;
}

CoachPanel *MainWindow::coachPanel() const
{
    return mCoach ? mCoach->panel() : nullptr;
}

int MainWindow::openFiles(const QStringList &fileNames)
{
    QStringList planbases, situations, logs;
    for (const QString &fileName : fileNames) {
        const bool log = fileName.endsWith(QStringLiteral(".log"), Qt::CaseInsensitive) ||
                         fileName.endsWith(QStringLiteral(".log.gz"), Qt::CaseInsensitive);
        (log                                                                        ? logs
         : fileName.endsWith(QStringLiteral(".situation.xml"), Qt::CaseInsensitive) ? situations
                                                                                    : planbases)
            << fileName;
    }
    // Planbases first: a situation is shown on the current planbase's field.
    int opened = planbases.isEmpty() ? 0 : mFiles->open(planbases);
    for (const QString &fileName : situations)
        if (mSituationActions->open(fileName)) {
            ++opened;
            setMode(EditorMode::Situation);
        }
    // The last log is the one shown.
    for (const QString &fileName : logs)
        if (mLiveActions->openLog(fileName)) {
            ++opened;
            setMode(EditorMode::Live);
        }
    return opened;
}

void MainWindow::setMode(EditorMode mode)
{
    if (mode == mMode)
        return;
    const bool situation = mode == EditorMode::Situation;
    const bool live = mode == EditorMode::Live;
    if (situation && !mSituation->document())
        mSituationActions->newSituation();
    mMode = mode;
    mBoard->setActive(mode == EditorMode::Plan);
    mSituation->setActive(situation);
    mLive->setActive(live);
    // The plan tools stay as they are, for Plan mode.
    for (QAction *action : mTools->actions())
        action->setEnabled(mode == EditorMode::Plan);
    mPalettes->setCurrentIndex(mode == EditorMode::Plan ? 0 : 1);
    // Nothing is dropped onto a frame: Copy as situation makes it editable.
    mPalettes->setEnabled(!live);
    mCanvas->setFocus();
    mSituationActions->modeAction()->setChecked(situation);
    mLiveActions->modeAction()->setChecked(live);
    if (live) {
        mTimelineDock->show();
        resizeDocks({mTimelineDock}, {mTimelineDock->widget()->sizeHint().height()}, Qt::Vertical);
    } else {
        mTimelineDock->hide();
    }
    showLiveFrameInPanel();
    mToolStatus->setText(situation        ? mSituation->statusText()
                         : live           ? tr("Live: the board shows the frame; Copy as "
                                                         "situation (Ctrl+Shift+C) to edit it")
                         : mBoard->tool() ? mBoard->tool()->statusText()
                                          : QString());
    // The Coach panel is what Situation and Live mode are for; the inspector is for plans.
    (mode == EditorMode::Plan ? mInspectorDock : mCoachDock)->raise();
    updateTitle();
    emit modeChanged(mode);
}

void MainWindow::followModeAction(QAction *action, EditorMode mode)
{
    connect(action, &QAction::toggled, this, [this, mode](bool on) {
        // Unchecked by a switch to another mode: that switch goes on.
        if (on || mMode == mode)
            setMode(on ? mode : EditorMode::Plan);
    });
}

void MainWindow::connectSituation()
{
    QMenu *menu = menuBar()->addMenu(tr("S&ituation"));
    mSituationActions->populateSituationMenu(menu);
    followModeAction(mSituationActions->modeAction(), EditorMode::Situation);
    connect(mSituation, &SituationController::statusTextChanged, this, [this](const QString &text) {
        if (mMode == EditorMode::Situation)
            mToolStatus->setText(text);
    });
    connect(mSituationActions, &SituationActions::loadFailed, this, &MainWindow::showLoadFailure);
    connect(mSituationActions, &SituationActions::saveFailed, this, &MainWindow::showSaveFailure);
    connect(mSituationActions, &SituationActions::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 4000); });
    connect(mSituationActions, &SituationActions::titleChanged, this, &MainWindow::updateTitle);
}

void MainWindow::connectLive()
{
    QMenu *menu = menuBar()->addMenu(tr("&Live"));
    mLiveActions->populateLiveMenu(menu);
    followModeAction(mLiveActions->modeAction(), EditorMode::Live);
    connect(mLive, &LiveController::frameChanged, this, &MainWindow::showLiveFrameInPanel);
    connect(mLive, &LiveController::sourceChanged, this, &MainWindow::updateTitle);
    connect(mLiveActions, &LiveActions::loadFailed, this, &MainWindow::showLoadFailure);
    connect(mLiveActions, &LiveActions::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 4000); });
    connect(mLiveActions, &LiveActions::situationCopied, this,
            [this] { setMode(EditorMode::Situation); });
}

void MainWindow::showLiveFrameInPanel()
{
    if (mMode != EditorMode::Live) {
        mCoach->setShownSituation(std::nullopt);
        return;
    }
    const auto &frame = mLive->frame();
    if (!frame) {
        mCoach->setShownSituation(Situation{});
        return;
    }
    followLiveOpponent(*frame);
    // The panel shows what the live Coach decided on this frame.
    const ssl::LiveDecision &d = frame->decision;
    CoachSession::LiveState live{{}, d.plan, d.step};
    if (d.waiting)
        live.idle = tr("waiting for every camera and the field");
    else if (!d.running)
        live.idle = d.command ? tr("play is stopped (%1): the Coach idles")
                                    .arg(ssl::RefereeState::commandName(*d.command))
                              : tr("no referee command yet: the Coach idles");
    mCoach->setShownSituation(frame->situation, live);
}

void MainWindow::followLiveOpponent(const ssl::Frame &frame)
{
    if (!frame.referee)
        return;
    const ssl::TeamColor theirs =
        mLive->team() == ssl::TeamColor::Blue ? ssl::TeamColor::Yellow : ssl::TeamColor::Blue;
    const QString name = frame.referee->team(theirs).name.trimmed();
    if (name.isEmpty() || name == mLiveOpponent)
        return;
    mLiveOpponent = name;
    coachPanel()->memoryPanel()->followOpponent(name);
}

void MainWindow::showLoadFailure(const QString &fileName, const Diagnostics &diagnostics)
{
    mProblems->addLoadDiagnostics(fileName, diagnostics);
    mProblemsDock->show();
    mProblemsDock->raise();
}

void MainWindow::showSaveFailure(const QString &fileName, const QString &error)
{
    QMessageBox::warning(this, tr("Could not save"),
                         tr("%1 could not be saved:\n%2").arg(fileName, error));
}

bool MainWindow::offerRecovery()
{
    const auto pending = mRecovery->pendingRecoveries();
    if (pending.empty())
        return false;
    QStringList names;
    for (const auto &r : pending)
        names << RecoveryManager::describe(r);
    const auto answer =
        QMessageBox::question(this, tr("Recover unsaved work?"),
                              tr("The Strategist did not close properly last time. Unsaved work "
                                 "can be recovered:\n\n%1\n\nRestore it?")
                                  .arg(names.join(u'\n')),
                              QMessageBox::Yes | QMessageBox::Discard, QMessageBox::Yes);
    bool restored = false;
    for (const auto &r : pending) {
        if (answer == QMessageBox::Yes)
            restored |= mRecovery->restore(r) != nullptr;
        else
            mRecovery->discard(r);
    }
    return restored;
}

QWidget *MainWindow::focusedField() const
{
    // Docks floating in windows of their own are still ours.
    QWidget *focused = QApplication::focusWidget();
    for (const QWidget *w = focused; w; w = w->parentWidget())
        if (w == this)
            return focused;
    return nullptr;
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    // The field being edited applies as it would on leaving it, so that a
    // note typed and not yet applied is asked about, not lost.
    if (QWidget *field = focusedField())
        field->clearFocus();
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState());
    // The Coach's memory first: the documents' prompts close them as they go.
    CoachPanel *coach = coachPanel();
    if ((coach && !coach->memoryPanel()->maybeSave()) || !mSituationActions->maybeDiscard() ||
        !mFiles->closeAll()) {
        event->ignore();
        return;
    }
    event->accept();
}

QDockWidget *MainWindow::addPanel(const QString &title, const QString &objectName, QWidget *panel,
                                  Qt::DockWidgetArea area)
{
    auto *dock = new QDockWidget(title, this);
    dock->setObjectName(objectName);
    dock->setWidget(panel);
    addDockWidget(area, dock);
    mPanelsMenu->addAction(dock->toggleViewAction());
    return dock;
}

QWidget *MainWindow::treeWithFilterBox()
{
    auto *panel = new QWidget;
    auto *layout = new QVBoxLayout(panel);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(mTree->createFilterBox(panel));
    layout->addWidget(mTree);
    return panel;
}

namespace {

/// A File menu entry on a standard key, with @p tip as tool and status tip.
template <class Slot>
QAction *addFileAction(QMenu *file, const QString &text, QKeySequence::StandardKey key,
                       const QString &tip, Slot slot)
{
    QAction *action = file->addAction(text, slot);
    // Some platforms leave a standard key unbound (Save As under a bare X
    // server): fall back to the common binding rather than to none.
    QList<QKeySequence> keys = QKeySequence::keyBindings(key);
    if (keys.isEmpty() && key == QKeySequence::SaveAs)
        keys = {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)};
    action->setShortcuts(keys);
    action->setToolTip(tip);
    action->setStatusTip(tip);
    return action;
}

} // namespace

void MainWindow::newPlanbase()
{
    // The name goes into the file and the playbook's footers: ask for it.
    bool ok = false;
    const QString name = QInputDialog::getText(
        this, tr("New planbase"), tr("Name of the planbase (the Inspector renames it later):"),
        QLineEdit::Normal, tr("New planbase"), &ok);
    if (ok)
        mFiles->newDocument(name);
}

void MainWindow::createFileMenu()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    auto add = [file](const QString &text, QKeySequence::StandardKey key, const QString &tip,
                      auto slot) { return addFileAction(file, text, key, tip, slot); };
    add(tr("&New planbase"), QKeySequence::New, tr("Start an empty planbase"), [this] {
        newPlanbase();
    })->setObjectName(QStringLiteral("newAction"));
    add(tr("&Open\u2026"), QKeySequence::Open, tr("Open one or more planbases"), [this] {
        mFiles->open(QFileDialog::getOpenFileNames(this, tr("Open planbases"), QString(),
                                                   FileController::fileFilter()));
    })->setObjectName(QStringLiteral("openAction"));
    mRecentMenu = file->addMenu(tr("Open &recent"));
    file->addSeparator();
    add(tr("&Save"), QKeySequence::Save, tr("Save the current planbase"), [this] {
        mFiles->save(mManager->currentDocument());
    })->setObjectName(QStringLiteral("saveAction"));
    add(tr("Save &as\u2026"), QKeySequence::SaveAs,
        tr("Save the current planbase under another name"),
        [this] { mFiles->saveAs(mManager->currentDocument()); })
        ->setObjectName(QStringLiteral("saveAsAction"));
    mExports->populateFileMenu(file);
    add(tr("&Close"), QKeySequence::Close, tr("Close the current planbase"), [this] {
        mFiles->close(mManager->currentDocument());
    })->setObjectName(QStringLiteral("closeAction"));
    file->addSeparator();
    mSituationActions->populateFileMenu(file);
    file->addSeparator();
    mLiveActions->populateFileMenu(file);
    file->addSeparator();
    add(tr("&Quit"), QKeySequence::Quit, tr("Quit the Strategist"), [this] { close(); });
}

void MainWindow::createEditMenu()
{
    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    QAction *undo = mManager->undoGroup()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setObjectName(QStringLiteral("undoAction"));
    QAction *redo = mManager->undoGroup()->createRedoAction(this, tr("&Redo"));
    // The platform's redo key (Ctrl+Shift+Z here) and Ctrl+Y, which most
    // editors take for redo too.
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    if (!redoKeys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y)))
        redoKeys << QKeySequence(Qt::CTRL | Qt::Key_Y);
    redo->setShortcuts(redoKeys);
    redo->setObjectName(QStringLiteral("redoAction"));
    edit->addActions({undo, redo});
}

void MainWindow::createViewMenu()
{
    mViewMenu = menuBar()->addMenu(tr("&View"));
    mViewMenu->addAction(mSituationActions->modeAction());
    mViewMenu->addAction(mLiveActions->modeAction());
    mViewMenu->addSeparator();
    QAction *fit = mViewMenu->addAction(tr("&Fit to window"), mCanvas, &FieldCanvas::fitToWindow);
    fit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    fit->setObjectName(QStringLiteral("fitAction"));
    fit->setToolTip(tr("Show the whole field (wheel zooms, middle button pans)"));
    QAction *zoomIn = mViewMenu->addAction(tr("Zoom &in"), this, [this] {
        mCanvas->zoomAt(QPointF(mCanvas->width() / 2.0, mCanvas->height() / 2.0), 1.25);
    });
    zoomIn->setShortcut(QKeySequence::ZoomIn);
    QAction *zoomOut = mViewMenu->addAction(tr("Zoom &out"), this, [this] {
        mCanvas->zoomAt(QPointF(mCanvas->width() / 2.0, mCanvas->height() / 2.0), 0.8);
    });
    zoomOut->setShortcut(QKeySequence::ZoomOut);
    mViewMenu->addSeparator();
    mPanelsMenu = mViewMenu->addMenu(tr("&Panels"));
}

void MainWindow::createToolBars()
{
    QToolBar *mode = addToolBar(tr("Mode"));
    mode->setObjectName(QStringLiteral("modeToolBar"));
    mode->setToolButtonStyle(Qt::ToolButtonTextOnly);
    mode->addAction(mSituationActions->modeAction());
    mode->addAction(mLiveActions->modeAction());
    QToolBar *tools = addToolBar(tr("Tools"));
    tools->setObjectName(QStringLiteral("toolsToolBar"));
    tools->setToolButtonStyle(Qt::ToolButtonIconOnly);
    tools->setIconSize(QSize(24, 24));
    for (QAction *action : mTools->actions()) {
        tools->addAction(action);
    }
    tools->addSeparator();
    tools->addAction(mPlanActions->mirrorPlan());
}

void MainWindow::createStepShortcuts()
{
    // Number keys jump to a step of the plan on the board.
    for (int n = 1; n <= 9; ++n) {
        auto *action = new QAction(tr("Go to step %1").arg(n), this);
        action->setShortcut(QKeySequence(Qt::Key_0 + n));
        action->setShortcutContext(Qt::WindowShortcut);
        connect(action, &QAction::triggered, this, [this, n] {
            PlanbaseDocument *document = mManager->currentDocument();
            const int plan = mManager->currentPath().plan;
            if (document && plan >= 0 && n <= int(document->plan(plan).steps.size()))
                mManager->setCurrent(document, ElementPath::ofStep(plan, n - 1));
        });
        addAction(action);
    }
}

void MainWindow::updateRecentMenu()
{
    mRecentMenu->clear();
    const QStringList files = mFiles->recentFiles();
    for (const QString &file : files)
        mRecentMenu
            ->addAction(QFileInfo(file).fileName(), this, [this, file] { mFiles->open({file}); })
            ->setToolTip(file);
    mRecentMenu->addSeparator();
    mRecentMenu->addAction(tr("Clear list"), mFiles, &FileController::clearRecentFiles)
        ->setEnabled(!files.isEmpty());
    mRecentMenu->setEnabled(!files.isEmpty());
}

void MainWindow::updateTitle()
{
    PlanbaseDocument *document = mManager->currentDocument();
    QString name = document ? document->displayName() : QString();
    bool modified = document && document->isModified();
    if (SituationDocument *situation = mSituation->document();
        situation && mMode == EditorMode::Situation) {
        name = name.isEmpty() ? situation->displayName()
                              : tr("%1 \u00b7 %2").arg(situation->displayName(), name);
        modified = situation->isModified();
    }
    if (mMode == EditorMode::Live) {
        const QString source = mLive->sourceName();
        const QString live = source.isEmpty() ? tr("Live") : tr("Live \u00b7 %1").arg(source);
        name = name.isEmpty() ? live : tr("%1 \u00b7 %2").arg(live, name);
    }
    setWindowTitle(name.isEmpty() ? tr("Strategist") : tr("%1[*] \u2014 Strategist").arg(name));
    setWindowModified(modified);
}

} // namespace sc
