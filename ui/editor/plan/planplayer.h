// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QElapsedTimer>
#include <QObject>

#include <optional>

class QTimer;

namespace sc {

class BoardController;

/// Plays the plan on the board: the roles and the ball move along the
/// actions, one second a step (PlanTimeline::at, the model the renderer,
/// the simulator and `coach render --animate` share). Play, pause, step to
/// the next step, loop; stop (or any edit, or another page) returns the
/// board to editing.
class PlanPlayer : public QObject
{
    Q_OBJECT
public:
    static constexpr double kSecondsPerStep = 1;
    static constexpr int kFrameMs = 33;

    explicit PlanPlayer(BoardController *board, QObject *parent = nullptr);

    bool isPlaying() const { return mPlaying; }
    /// Whether the board shows the playback (playing or paused), not the page.
    bool isActive() const { return mTime.has_value(); }
    std::optional<double> time() const { return mTime; }
    bool loops() const { return mLoop; }
    /// Whether there is a plan to play.
    bool canPlay() const;

    void play();
    void pause();
    void togglePlay();
    /// Pauses at the start of the next step (or the end of the plan).
    void stepForward();
    void stop();
    void setLoop(bool loop);
    /// Shows the plan at @p time (0 .. step count), paused.
    void seek(double time);

signals:
    void stateChanged();

protected:
    /// A press on the board during the playback stops it first, so that the
    /// tool edits the page it shows, not a frame of the animation.
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void tick();
    void show(double time);
    int stepCount() const;

    BoardController *mBoard;
    QTimer *mTimer;
    QElapsedTimer mClock;
    double mStartedAt = 0; ///< playback time when play() started the clock
    std::optional<double> mTime;
    bool mPlaying = false;
    bool mLoop = false;
    bool mShowing = false; ///< our own board change, not an edit
};

} // namespace sc
