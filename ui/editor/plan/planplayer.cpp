// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/plan/planplayer.h"

#include "ui/editor/plan/boardcontroller.h"

#include "ui/canvas/fieldcanvas.h"

#include <QEvent>
#include <QTimer>

#include <cmath>

namespace sc {

PlanPlayer::PlanPlayer(BoardController *board, QObject *parent)
    : QObject(parent), mBoard(board), mTimer(new QTimer(this))
{
    mTimer->setInterval(kFrameMs);
    mTimer->setTimerType(Qt::PreciseTimer);
    connect(mTimer, &QTimer::timeout, this, &PlanPlayer::tick);
    // Another page or an edit ends the playback: the board edits again.
    connect(mBoard, &BoardController::pageChanged, this, &PlanPlayer::stop);
    connect(mBoard, &BoardController::contentChanged, this, [this] {
        if (!mShowing && mTime)
            stop();
    });
    if (QObject *canvas = mBoard->canvas())
        canvas->installEventFilter(this);
}

bool PlanPlayer::eventFilter(QObject *watched, QEvent *event)
{
    if (mTime && event->type() == QEvent::MouseButtonPress)
        stop();
    return QObject::eventFilter(watched, event);
}

int PlanPlayer::stepCount() const
{
    const Plan *plan = mBoard->plan();
    return plan ? int(plan->steps.size()) : 0;
}

bool PlanPlayer::canPlay() const
{
    return stepCount() > 0;
}

void PlanPlayer::show(double time)
{
    mTime = time;
    mShowing = true;
    mBoard->setPlaybackTime(time);
    mShowing = false;
    emit stateChanged();
}

void PlanPlayer::play()
{
    if (!canPlay())
        return;
    double from = mTime.value_or(0);
    if (from >= stepCount())
        from = 0; // played to the end: again from the start
    mStartedAt = from;
    mClock.start();
    mPlaying = true;
    mTimer->start();
    show(from);
}

void PlanPlayer::pause()
{
    if (!mPlaying)
        return;
    mPlaying = false;
    mTimer->stop();
    emit stateChanged();
}

void PlanPlayer::togglePlay()
{
    if (mPlaying)
        pause();
    else
        play();
}

void PlanPlayer::stepForward()
{
    if (!canPlay())
        return;
    pause();
    const double next = std::floor(mTime.value_or(-1) + 1e-9) + 1;
    show(std::min(next, double(stepCount())));
}

void PlanPlayer::seek(double time)
{
    if (!canPlay())
        return;
    pause();
    show(std::clamp(time, 0.0, double(stepCount())));
}

void PlanPlayer::stop()
{
    const bool was = mTime.has_value();
    mPlaying = false;
    mTimer->stop();
    mTime.reset();
    if (was) {
        mShowing = true;
        mBoard->setPlaybackTime(std::nullopt);
        mShowing = false;
    }
    emit stateChanged();
}

void PlanPlayer::setLoop(bool loop)
{
    mLoop = loop;
    emit stateChanged();
}

void PlanPlayer::tick()
{
    const int steps = stepCount();
    if (steps == 0) {
        stop();
        return;
    }
    double t = mStartedAt + double(mClock.nsecsElapsed()) / 1e9 / kSecondsPerStep;
    if (t >= steps) {
        if (mLoop) {
            t = std::fmod(t, double(steps));
            mStartedAt = t;
            mClock.start();
        } else {
            t = steps;
            mPlaying = false;
            mTimer->stop();
        }
    }
    show(t);
}

} // namespace sc
