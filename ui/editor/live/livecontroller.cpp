// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/live/livecontroller.h"

#include "engine/selection/coach.h"
#include "ui/canvas/fieldcanvas.h"
#include "ui/editor/situation/situationcontroller.h"

#include <QFileInfo>

#include <algorithm>

namespace sc {

namespace {
constexpr int kPlayTickMs = 16; ///< about one tick per 60 Hz vision frame
} // namespace

LiveController::LiveController(SituationController *situations, QObject *parent)
    : QObject(parent), mSituations(situations)
{
    mPlayTimer.setInterval(kPlayTickMs);
    connect(&mPlayTimer, &QTimer::timeout, this, &LiveController::tick);
    mLiveRefresh.setSingleShot(true);
    mLiveRefresh.setInterval(0);
    connect(&mLiveRefresh, &QTimer::timeout, this, &LiveController::showLatestLive);
    // The plan the Coach panel selects, the Coach map and the planbase's
    // field change the scene of the frame too.
    connect(situations, &SituationController::sceneChanged, this, &LiveController::refresh);
}

LiveController::~LiveController() = default;

void LiveController::setTeam(ssl::TeamColor team)
{
    if (team == mTeam)
        return;
    mTeam = team;
    QString error;
    if (mTimeline) {
        const double t = mFrame ? mFrame->t : 0;
        if (openLog(mTimeline->path(), mLogPlanbase, &error))
            seekTime(t);
        else
            emit failed(error);
    } else if (mSession) {
        const Planbase planbase = mLivePlanbase;
        if (!connectLive(mVision, mReferee, planbase, &error))
            emit failed(error);
    }
}

bool LiveController::openLog(const QString &path, const Planbase &planbase, QString *error)
{
    auto timeline = std::make_unique<ssl::LogTimeline>(mTeam);
    // The Coach learns while it indexes; it is the index's own.
    std::unique_ptr<Coach> coach;
    if (!planbase.plans.empty())
        coach = std::make_unique<Coach>(planbase);
    if (!timeline->open(path, error, coach.get()))
        return false;
    mLogPlanbase = planbase;
    setPlaying(false);
    mSession.reset();
    mLiveCoach.reset();
    mTimeline = std::move(timeline);
    mFrame.reset();
    emit sourceChanged();
    seek(0);
    if (!mFrame)
        refresh(); // a log without a vision frame: the empty field, titled
    return true;
}

bool LiveController::connectLive(const ssl::Endpoint &vision, const ssl::Endpoint &referee,
                                 const Planbase &planbase, QString *error)
{
    setPlaying(false);
    mSession.reset();
    mLiveCoach = std::make_unique<Coach>(planbase);
    auto session = std::make_unique<ssl::LiveSession>(*mLiveCoach, mTeam);
    if (!session->listen(vision, referee, error)) {
        mLiveCoach.reset();
        return false;
    }
    session->onFrame = [this](const ssl::Frame &f) {
        // Datagrams come faster than the panel needs: keep the newest and
        // show it once the pending ones are read.
        mLatestLive = f;
        mLatestLive->index = mLiveFrames++;
        mLiveRefresh.start();
    };
    mTimeline.reset();
    mSession = std::move(session);
    mVision = vision;
    mReferee = referee;
    mLivePlanbase = planbase;
    mLiveFrames = 0;
    mFrame.reset();
    emit sourceChanged();
    refresh();
    emit frameChanged();
    return true;
}

void LiveController::closeSource()
{
    setPlaying(false);
    mSession.reset();
    mLiveCoach.reset();
    mTimeline.reset();
    mFrame.reset();
    emit sourceChanged();
    refresh();
    emit frameChanged();
}

QString LiveController::sourceName() const
{
    if (mTimeline)
        return QFileInfo(mTimeline->path()).fileName();
    if (mSession)
        return tr("vision %1, referee %2").arg(mVision.toString(), mReferee.toString());
    return {};
}

void LiveController::seek(int index)
{
    if (!mTimeline || mTimeline->frameCount() == 0)
        return;
    index = std::clamp(index, 0, mTimeline->frameCount() - 1);
    if (mFrame && mFrame->index == index)
        return;
    QString error;
    const ssl::Frame *f = mTimeline->frame(index, &error);
    if (!f) {
        setPlaying(false);
        emit failed(error);
        return;
    }
    show(*f);
}

void LiveController::seekTime(double t)
{
    if (mTimeline)
        seek(mTimeline->frameAt(t));
}

void LiveController::step(int frames)
{
    if (mTimeline)
        seek(std::max(0, currentFrame()) + frames);
}

bool LiveController::nextEvent()
{
    const int frame = mTimeline ? mTimeline->nextEvent(currentFrame()) : -1;
    if (frame >= 0)
        seek(frame);
    return frame >= 0;
}

bool LiveController::previousEvent()
{
    const int frame = mTimeline ? mTimeline->previousEvent(currentFrame()) : -1;
    if (frame >= 0)
        seek(frame);
    return frame >= 0;
}

void LiveController::advance(double seconds)
{
    if (!mTimeline)
        return;
    // The playback keeps its own time: frames are not evenly spaced, and a
    // tick shorter than a frame must still add up.
    mPlayTime = std::max(mPlayTime, mFrame ? mFrame->t : 0.0) + seconds;
    seekTime(mPlayTime);
    if (mPlayTime >= mTimeline->duration())
        setPlaying(false);
}

void LiveController::setPlaying(bool playing)
{
    playing = playing && mTimeline && mTimeline->frameCount() > 0;
    if (playing == isPlaying())
        return;
    if (playing) {
        // From the start again once the end was reached.
        if (currentFrame() >= mTimeline->frameCount() - 1)
            seek(0);
        mPlayTime = mFrame ? mFrame->t : 0;
        mPlayClock.start();
        mPlayTimer.start();
    } else {
        mPlayTimer.stop();
    }
    emit playingChanged(playing);
}

void LiveController::tick()
{
    // Real time: the wall clock since the last tick, whatever the timer's jitter.
    const double elapsed = double(mPlayClock.nsecsElapsed()) * 1e-9;
    mPlayClock.restart();
    advance(elapsed);
}

void LiveController::showLatestLive()
{
    if (mLatestLive)
        show(*std::exchange(mLatestLive, std::nullopt));
}

void LiveController::show(const ssl::Frame &frame)
{
    mFrame = frame;
    refresh();
    emit frameChanged();
}

FieldScene LiveController::scene() const
{
    if (!mSituations)
        return {};
    QString title = sourceName();
    if (title.isEmpty())
        title = tr("Live: open a log or connect to a game");
    return mSituations->sceneOf(mFrame ? mFrame->situation : Situation{}, title);
}

void LiveController::refresh()
{
    if (mActive && mSituations)
        mSituations->canvas()->setScene(scene());
}

void LiveController::setActive(bool active)
{
    if (active == mActive)
        return;
    mActive = active;
    if (!active) {
        setPlaying(false);
        return;
    }
    FieldCanvas *canvas = mSituations->canvas();
    canvas->setInputHandler(nullptr);
    canvas->setCursor(Qt::ArrowCursor);
    refresh();
}

} // namespace sc
