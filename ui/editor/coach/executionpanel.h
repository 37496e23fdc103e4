// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/outcome.h"

#include <QWidget>

#include <optional>

class QLabel;
class QPushButton;
class QSpinBox;
class QVariantAnimation;

namespace sc {

class CoachSession;

/// Pick, execute and mark the outcome: a seeded draw that shows its random
/// number and every plan's interval; the picked (or selected) plan played
/// step by step on the field; the outcome marked by the coach or decided
/// by the opponent profile, and learnt at once through the engine.
class ExecutionPanel : public QWidget
{
    Q_OBJECT
public:
    explicit ExecutionPanel(CoachSession *session, QWidget *parent = nullptr);

    /// The plan the panel executes: the tree's current plan.
    void setPlan(int plan);
    int plan() const { return mPlan; }
    /// Seconds of playback per plan step (default 1).
    void setSecondsPerStep(double seconds) { mSecondsPerStep = seconds; }

    /// Draws with the seed shown, selects the picked plan and advances the seed.
    void pick();
    /// Starts playing the plan on the field.
    void execute();
    /// Learns @p outcome for the plan and stops the playback.
    void markOutcome(const Outcome &outcome);
    /// The profile decides the outcome of one execution.
    void decideByOpponent();
    /// Plays the episodes count shown, chosen by the Coach, decided by the profile.
    void runEpisodes();

    QLabel *pickLabel() const { return mPickLabel; }
    QLabel *statusLabel() const { return mStatus; }
    QSpinBox *seedBox() const { return mSeed; }
    QSpinBox *failedStepBox() const { return mFailedStep; }
    QSpinBox *failedActionBox() const { return mFailedAction; }
    QSpinBox *abortedStepBox() const { return mAbortedStep; }
    QSpinBox *episodesBox() const { return mEpisodes; }

signals:
    /// The Coach picked @p plan.
    void picked(int plan);
    /// Playback is at @p time (0 .. step count; see PlanTimeline::at).
    void playbackTime(double time);
    void playbackStopped();

private:
    QWidget *buildPickRow();
    QWidget *buildOutcomeRow();
    void updateEnabled();
    void stopPlayback();
    int stepCount() const;

    CoachSession *mSession;
    int mPlan = -1;
    double mSecondsPerStep = 1.0;
    QVariantAnimation *mPlayback = nullptr;
    QSpinBox *mSeed = nullptr;
    QLabel *mPickLabel = nullptr;
    QLabel *mStatus = nullptr;
    QPushButton *mExecute = nullptr;
    QList<QPushButton *> mOutcomeButtons;
    QSpinBox *mFailedStep = nullptr;
    QSpinBox *mFailedAction = nullptr;
    QSpinBox *mAbortedStep = nullptr;
    QSpinBox *mEpisodes = nullptr;
};

} // namespace sc
