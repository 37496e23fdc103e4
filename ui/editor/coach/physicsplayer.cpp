// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/physicsplayer.h"

#include "ui/editor/situation/situationcontroller.h"

#include "ui/canvas/fieldcanvas.h"
#include "ui/render/scene/renderstyle.h"
#include "ui/render/scene/situationscene.h"

#include <QEvent>
#include <QTimer>

#include <algorithm>

namespace sc {

namespace {
constexpr double kTrailEvery = 0.1; ///< s between the dots of a trail
constexpr double kTrailLength = 3;  ///< s of trail behind each body

void addDot(FieldScene &scene, const Eigen::Vector2d &at, double radius, const QColor &color)
{
    scene.circles.push_back({Vec2(at.x(), at.y()), radius, color, false});
}
} // namespace

PhysicsPlayer::PhysicsPlayer(SituationController *situations, QObject *parent)
    : QObject(parent), mSituations(situations), mTimer(new QTimer(this))
{
    mTimer->setInterval(kFrameMs);
    mTimer->setTimerType(Qt::PreciseTimer);
    connect(mTimer, &QTimer::timeout, this, &PhysicsPlayer::tick);
    // An edit of the situation ends the playback; a rebuild of the board's
    // scene (the report, the overlay) must not hide the frame shown.
    connect(situations, &SituationController::situationChanged, this, &PhysicsPlayer::stop);
    connect(situations, &SituationController::sceneChanged, this, [this] {
        if (isActive() && !mShowing)
            show(mIndex);
    });
    if (QObject *canvas = situations->canvas())
        canvas->installEventFilter(this);
}

bool PhysicsPlayer::eventFilter(QObject *watched, QEvent *event)
{
    if (!isActive())
        return QObject::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress:
        stop(); // the press then edits the situation, as the board shows it again
        break;
    case QEvent::MouseMove:
    case QEvent::HoverMove:
        return true; // no hover decoration over the frame
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

void PhysicsPlayer::setFrames(std::vector<sim::WorldView> frames, std::vector<Situation> situations)
{
    stop();
    mFrames = std::move(frames);
    mFrameSituations = std::move(situations);
    if (!mFrames.empty() && mFrames.size() == mFrameSituations.size())
        show(0);
}

double PhysicsPlayer::time() const
{
    return mIndex >= 0 ? mFrames[std::size_t(mIndex)].time : 0;
}

double PhysicsPlayer::duration() const
{
    return mFrames.empty() ? 0 : mFrames.back().time;
}

void PhysicsPlayer::setSpeed(double speed)
{
    if (mPlaying) {
        mStartedAt = time();
        mClock.restart();
    }
    mSpeed = speed;
    emit stateChanged();
}

void PhysicsPlayer::play()
{
    if (mFrames.empty() || !mSituations || !mSituations->isActive())
        return;
    if (mIndex < 0 || mIndex + 1 >= frameCount())
        show(0);
    mStartedAt = time();
    mClock.start();
    mPlaying = true;
    mTimer->start();
    emit stateChanged();
}

void PhysicsPlayer::pause()
{
    mPlaying = false;
    mTimer->stop();
    emit stateChanged();
}

void PhysicsPlayer::stepForward()
{
    if (mFrames.empty())
        return;
    pause();
    show(std::min(mIndex + 1, frameCount() - 1));
}

void PhysicsPlayer::stop()
{
    if (mIndex < 0)
        return;
    mPlaying = false;
    mTimer->stop();
    mIndex = -1;
    if (mSituations)
        mSituations->refresh();
    emit stateChanged();
}

void PhysicsPlayer::tick()
{
    const double t = mStartedAt + mSpeed * double(mClock.nsecsElapsed()) * 1e-9;
    int i = std::max(mIndex, 0);
    while (i + 1 < frameCount() && mFrames[std::size_t(i) + 1].time <= t)
        ++i;
    show(i);
    if (i + 1 >= frameCount())
        pause();
}

void PhysicsPlayer::show(int index)
{
    if (!mSituations || !mSituations->isActive()) {
        stop(); // Situation mode left: the board is another's now
        return;
    }
    mIndex = index;
    mShowing = true;
    mSituations->canvas()->setScene(sceneOf(index));
    mShowing = false;
    emit stateChanged();
}

FieldScene PhysicsPlayer::sceneOf(int index) const
{
    const Situation &s = mFrameSituations[std::size_t(index)];
    FieldScene scene =
        buildSituationScene(s, mSituations->fieldOf(s),
                            tr("Physics: %1 s").arg(mFrames[std::size_t(index)].time, 0, 'f', 2));
    addTrails(scene, index);
    return scene;
}

void PhysicsPlayer::addTrails(FieldScene &scene, int index) const
{
    const double now = mFrames[std::size_t(index)].time;
    double next = std::max(0.0, now - kTrailLength);
    for (int i = 0; i <= index; ++i) {
        const sim::WorldView &v = mFrames[std::size_t(i)];
        if (v.time < next)
            continue;
        next = v.time + kTrailEvery;
        for (const sim::BodyState &b : v.ours)
            addDot(scene, b.position, 30, style::kOwnTeam);
        for (const sim::BodyState &b : v.theirs)
            addDot(scene, b.position, 30, style::kOpponent);
        addDot(scene, v.ball, 22, style::kBall);
    }
}

} // namespace sc
