// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/situation.h"
#include "sim/robotcommand.h"
#include "ui/render/scene/fieldscene.h"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>

#include <vector>

class QTimer;

namespace sc {

class SituationController;

/// Plays an episode recorded in physics on Situation mode's board: each
/// frame as the engine saw it (robots, ball, ids, carrier), with dotted
/// trails of where the ball and the robots went, at 1x to 8x real time;
/// pause and step a frame. The board is not edited meanwhile: a press on
/// it, an edit of the situation or leaving Situation mode stops the
/// playback and gives the board back to the situation.
class PhysicsPlayer : public QObject
{
    Q_OBJECT
public:
    static constexpr int kFrameMs = 33;

    explicit PhysicsPlayer(SituationController *situations, QObject *parent = nullptr);

    /// Takes an episode's frames (time from its start) and what the engine
    /// saw in each; shows the first one, paused.
    void setFrames(std::vector<sim::WorldView> frames, std::vector<Situation> situations);
    int frameCount() const { return int(mFrames.size()); }
    /// The frame shown, -1 when the board shows the situation.
    int frame() const { return mIndex; }
    double time() const;
    double duration() const;
    bool isActive() const { return mIndex >= 0; }
    bool isPlaying() const { return mPlaying; }
    /// Playback speed: 1 is real time.
    void setSpeed(double speed);
    double speed() const { return mSpeed; }

    void play();
    void pause();
    /// Pauses on the next frame.
    void stepForward();
    /// Back to the situation on the board.
    void stop();
    /// The scene of frame @p index: the frame with its trails.
    FieldScene sceneOf(int index) const;

signals:
    void stateChanged();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void tick();
    void show(int index);
    void addTrails(FieldScene &scene, int index) const;

    QPointer<SituationController> mSituations;
    QTimer *mTimer;
    QElapsedTimer mClock;
    std::vector<sim::WorldView> mFrames;
    std::vector<Situation> mFrameSituations;
    int mIndex = -1;
    double mStartedAt = 0; ///< episode time when the clock started
    double mSpeed = 1;
    bool mPlaying = false;
    bool mShowing = false; ///< our own scene change
};

} // namespace sc
