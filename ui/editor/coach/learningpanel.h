// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPointer>
#include <QWidget>

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace sc {

class CoachSession;
class LearningRun;
class LearningChart;

/// Learning curves: N simulated episodes of the coach, weights, uniform
/// and oracle policies against the chosen opponent profile, run in a
/// worker thread with a progress bar and Cancel, plotted as success rate
/// over episodes.
class LearningPanel : public QWidget
{
    Q_OBJECT
public:
    explicit LearningPanel(CoachSession *session, QWidget *parent = nullptr);
    ~LearningPanel() override;

    /// Starts a run; false (with the reason in the status line) when the
    /// planbase, situation or profile does not allow one.
    bool start();
    void cancel();
    /// The run under way or last finished, null before the first.
    LearningRun *currentRun() const;
    bool isRunning() const;

    QSpinBox *episodesBox() const { return mEpisodes; }
    QSpinBox *seedBox() const { return mSeed; }
    QLabel *statusLabel() const { return mStatus; }
    QProgressBar *progressBar() const { return mProgress; }
    LearningChart *chart() const { return mChart; }

signals:
    void runFinished();

private:
    void finished();
    /// Before a run, the status says what is missing or whom it plays:
    /// "Choose an opponent profile" only while none is chosen.
    void showReadiness();

    CoachSession *mSession;
    QPointer<LearningRun> mRun;
    QSpinBox *mEpisodes = nullptr;
    QSpinBox *mSeed = nullptr;
    QList<QCheckBox *> mPolicyBoxes;
    QCheckBox *mFromMemory = nullptr;
    QPushButton *mStart = nullptr;
    QPushButton *mCancel = nullptr;
    QProgressBar *mProgress = nullptr;
    QLabel *mStatus = nullptr;
    LearningChart *mChart = nullptr;
};

} // namespace sc
