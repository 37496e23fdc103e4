// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPointer>
#include <QTemporaryDir>
#include <QWidget>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace sc {

class CoachSession;
class PhysicsPlayer;
class PhysicsRun;
class PlanStatusTree;
class SituationController;

/// The Coach panel's Physics tab ("does the plan work when robots really
/// move?"): Play in physics plays the plan selected in the Plans tab from
/// the situation on the board, against the chosen opponent profile's
/// defence (the default defence without one), and shows it on the board
/// with its outcome and cause; Run N plays N episodes of every applicable
/// plan in a worker thread and sets each plan's success rate in physics
/// beside its expert score. The episodes are recorded as an SSL log that
/// Open in Live mode hands to Live mode. The outcomes are the engine's
/// PlanRun's, tallied by sim's tallyEpisodes() as `coach play` does.
class PhysicsPanel : public QWidget
{
    Q_OBJECT
public:
    /// Table columns of the Run N results.
    enum Column
    {
        PlanColumn,
        ScoreColumn,
        RateColumn,
        IntervalColumn,
        CausesColumn,
        ColumnCount
    };

    PhysicsPanel(CoachSession *session, SituationController *situations, PlanStatusTree *tree,
                 QWidget *parent = nullptr);
    ~PhysicsPanel() override;

    PhysicsPlayer *player() const { return mPlayer; }
    QTableWidget *table() const { return mTable; }
    QLabel *outcomeLabel() const { return mOutcome; }
    QSpinBox *episodesBox() const { return mEpisodes; }
    PhysicsRun *currentRun() const { return mRun; }
    bool isRunning() const;
    /// The log of the last Play or Run, empty before either.
    QString lastLog() const { return mLastLog; }

    /// Plays the plan selected in the Plans tab; false (saying why) when it cannot.
    bool playSelected();
    /// Starts Run N; false (saying why) when it cannot.
    bool startRun();
    void cancelRun();
    /// Opens the last log in Live mode (through openInLive).
    bool openLastLog();

signals:
    /// The recorded episodes at @p fileName should open in Live mode.
    void openInLive(const QString &fileName);
    /// Run N ended (finished or cancelled).
    void runFinished();

private:
    QWidget *buildPlayRow();
    QWidget *buildRunRow();
    void updatePlayState();
    void runDone();
    void fillTable();
    QString logPath(const QString &name) const;
    bool canPlay(QString *why) const;

    CoachSession *mSession;
    QPointer<SituationController> mSituations;
    QPointer<PlanStatusTree> mTree;
    PhysicsPlayer *mPlayer = nullptr;
    QPushButton *mPlay = nullptr;
    QPushButton *mPause = nullptr;
    QPushButton *mStep = nullptr;
    QPushButton *mStop = nullptr;
    QComboBox *mSpeed = nullptr;
    QLabel *mTime = nullptr;
    QLabel *mOutcome = nullptr;
    QSpinBox *mEpisodes = nullptr;
    QSpinBox *mSeed = nullptr;
    QPushButton *mRunButton = nullptr;
    QPushButton *mCancel = nullptr;
    QProgressBar *mProgress = nullptr;
    QTableWidget *mTable = nullptr;
    QPushButton *mOpenLive = nullptr;
    QLabel *mStatus = nullptr;
    PhysicsRun *mRun = nullptr;
    QTemporaryDir mLogs;
    QString mLastLog;
};

} // namespace sc
