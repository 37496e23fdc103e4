// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/diagnostic.h"
#include "ui/editor/shell/editormode.h"

#include <QMainWindow>
#include <QStringList>

#include <memory>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QStackedWidget;

namespace sc::ssl {
struct Frame;
}

namespace sc {

class BoardController;
class CoachController;
class CoachPanel;
class DocumentManager;
class ElementList;
class ExportActions;
class FieldCanvas;
class FileController;
class Inspector;
class LiveActions;
class LiveController;
class Palette;
class PlanActions;
class PlanbaseTree;
class PlanPlayer;
class ProblemsPanel;
class RecoveryManager;
class SituationActions;
class SituationController;
class SituationPalette;
class StepStrip;
class ThumbnailRenderer;
class ToolManager;

/// Assembles the canvas, the panels and the menus; the work is done by the
/// documents, the tools, the controllers and the panels themselves.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    /// @p recoveryDirectory: where unsaved work is kept (default: AppDataLocation).
    explicit MainWindow(QWidget *parent = nullptr, const QString &recoveryDirectory = {});
    ~MainWindow() override;

    DocumentManager *documentManager() const { return mManager; }
    FileController *fileController() const { return mFiles; }
    RecoveryManager *recoveryManager() const { return mRecovery; }
    BoardController *board() const { return mBoard; }
    FieldCanvas *canvas() const { return mCanvas; }
    ToolManager *tools() const { return mTools; }
    PlanActions *planActions() const { return mPlanActions; }
    PlanbaseTree *planbaseTree() const { return mTree; }
    ElementList *elementList() const { return mElements; }
    Inspector *inspector() const { return mInspector; }
    StepStrip *stepStrip() const { return mSteps; }
    PlanPlayer *planPlayer() const { return mPlayer; }
    ProblemsPanel *problemsPanel() const { return mProblems; }
    Palette *palette() const { return mPalette; }
    SituationController *situationController() const { return mSituation; }
    CoachController *coach() const { return mCoach; }
    CoachPanel *coachPanel() const;
    SituationActions *situationActions() const { return mSituationActions; }
    SituationPalette *situationPalette() const { return mSituationPalette; }
    LiveController *liveController() const { return mLive; }
    LiveActions *liveActions() const { return mLiveActions; }

    EditorMode mode() const { return mMode; }
    /// Plan mode: the board edits plans. Situation mode: the canvas shows the
    /// situation (a new kick-off if none is open) and its tool takes the input.
    /// Live mode: the canvas shows the frame of a log or a game, the timeline
    /// bar is under it and the Coach panel runs on the frame.
    void setMode(sc::EditorMode mode);

    /// Opens each file; failures are listed in the problems panel. A
    /// `*.situation.xml` opens as the situation, in Situation mode; a
    /// `*.log` or `*.log.gz` in Live mode's timeline.
    int openFiles(const QStringList &fileNames);
    /// Offers what a crashed editor left behind; true if something was restored.
    bool offerRecovery();

signals:
    void modeChanged(sc::EditorMode mode);

protected:
    void closeEvent(QCloseEvent *event) override;
    /// The widget of ours that has the keyboard focus, if any.
    QWidget *focusedField() const;

private:
    /// The plan tree under its filter box, for the Planbases panel.
    QWidget *treeWithFilterBox();
    QDockWidget *addPanel(const QString &title, const QString &objectName, QWidget *panel,
                          Qt::DockWidgetArea area);
    // The constructor's parts, in the order it calls them.
    /// The board in the middle, the palettes, the step strip's thumbnails.
    void setUpCanvas();
    void createMenus();
    void createFileMenu();
    /// File > New planbase: asks for the name, which goes into the file.
    void newPlanbase();
    void createEditMenu();
    /// The plan commands, also on the tree's context menu, and the step
    /// and play actions of the strip.
    void createPlanMenu();
    void addStepActions(QMenu *plan);
    void addPlayAction(QMenu *plan);
    /// The panels around the board, and their first sizes.
    void createDocks();
    void createInspectorAndCoachDocks();
    QWidget *createHistoryView();
    /// Live mode's timeline under @p stepsDock, hidden until Live mode.
    void createTimelineDock(QDockWidget *stepsDock);
    /// The active tool's status text and the hovered region.
    void createStatusBar();
    /// Messages and failures of loading, saving and exporting.
    void connectReports();
    /// The window title follows the current document's name and state.
    void connectTitle();
    /// The geometry and panel layout of the last session.
    void restoreWindowState();
    void createViewMenu();
    void createToolBars();
    void createStepShortcuts();
    /// @p action (checkable) switches to @p mode and, unchecked, back to Plan mode.
    void followModeAction(QAction *action, sc::EditorMode mode);
    void connectSituation();
    void connectLive();
    void showLiveFrameInPanel();
    /// The memory follows the opponent team the frame's referee names.
    void followLiveOpponent(const ssl::Frame &frame);
    void updateRecentMenu();
    void updateTitle();
    void showLoadFailure(const QString &fileName, const sc::Diagnostics &diagnostics);
    void showSaveFailure(const QString &fileName, const QString &error);

    DocumentManager *mManager;
    FileController *mFiles;
    RecoveryManager *mRecovery;
    FieldCanvas *mCanvas;
    BoardController *mBoard;
    ToolManager *mTools;
    PlanbaseTree *mTree;
    PlanActions *mPlanActions;
    ElementList *mElements;
    Inspector *mInspector;
    StepStrip *mSteps;
    PlanPlayer *mPlayer = nullptr;
    ProblemsPanel *mProblems;
    Palette *mPalette;
    SituationController *mSituation;
    SituationActions *mSituationActions;
    SituationPalette *mSituationPalette;
    LiveController *mLive;
    LiveActions *mLiveActions;
    ExportActions *mExports;
    QDockWidget *mTimelineDock = nullptr;
    CoachController *mCoach = nullptr;
    QDockWidget *mCoachDock = nullptr;
    /// Live mode: the opponent team the referee named last; the Coach's
    /// memory follows it once per change (asked at most once).
    QString mLiveOpponent;
    QDockWidget *mInspectorDock = nullptr;
    QStackedWidget *mPalettes;
    EditorMode mMode = EditorMode::Plan;
    std::unique_ptr<ThumbnailRenderer> mThumbnails;
    QDockWidget *mProblemsDock = nullptr;
    QMenu *mViewMenu = nullptr;
    QMenu *mPanelsMenu = nullptr;
    QMenu *mRecentMenu = nullptr;
    QLabel *mToolStatus = nullptr;
};

} // namespace sc
