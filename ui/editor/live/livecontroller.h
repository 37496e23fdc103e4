// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"
#include "ssl/livesession.h"
#include "ssl/logtimeline.h"
#include "ui/render/scene/fieldscene.h"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <memory>
#include <optional>

namespace sc {

class Coach;
class SituationController;

/// Live mode's board: the frames of a log file (scrubbed on a timeline,
/// played at real time) or of a game (vision and referee over UDP, the
/// newest frame shown), drawn on the shared canvas through the situation
/// controller's scene (the same renderer, plan overlay and map layer as in
/// Situation mode). The board takes no edits; "Copy as situation" makes
/// one of the frame (LiveActions).
///
/// Frames are in planbase coordinates, turned so that we attack +x, as
/// ssl::Replay and `coach replay` see them: the log goes through an
/// ssl::LogTimeline, the game through an ssl::LiveSession.
class LiveController : public QObject
{
    Q_OBJECT
public:
    explicit LiveController(SituationController *situations, QObject *parent = nullptr);
    ~LiveController() override;

    /// Our colour: which robots are ours and which way we attack. Changing
    /// it reads the log again (keeping the time) or listens again.
    ssl::TeamColor team() const { return mTeam; }
    void setTeam(ssl::TeamColor team);

    /// Indexes @p path (streamed once) with the Coach on @p planbase
    /// deciding on every frame as `coach replay` does (no memory, seed 0),
    /// and shows its first frame; on failure keeps what was shown and sets
    /// @p error to a sentence.
    bool openLog(const QString &path, const Planbase &planbase, QString *error);
    /// Listens for vision and referee datagrams; the Coach of the session
    /// runs on @p planbase. False with @p error when a socket cannot bind.
    bool connectLive(const ssl::Endpoint &vision, const ssl::Endpoint &referee,
                     const Planbase &planbase, QString *error);
    /// Drops the log or the connection.
    void closeSource();

    const ssl::LogTimeline *timeline() const { return mTimeline.get(); }
    const ssl::LiveSession *liveSession() const { return mSession.get(); }
    bool isConnected() const { return mSession != nullptr; }
    /// The frame shown; none before the first.
    const std::optional<ssl::Frame> &frame() const { return mFrame; }
    /// Its index in the log; -1 without a log.
    int currentFrame() const { return mTimeline && mFrame ? mFrame->index : -1; }
    /// A sentence on what the source is ("kickoff.log", "vision 224.5.23.2:10006").
    QString sourceName() const;

    /// Shows log frame @p index (clamped).
    void seek(int index);
    void seekTime(double t);
    void step(int frames);
    /// To the next (previous) referee command change; false when there is none.
    bool nextEvent();
    bool previousEvent();
    /// Moves the log time on by @p seconds, as playing does between two ticks.
    void advance(double seconds);
    void setPlaying(bool playing);
    bool isPlaying() const { return mPlayTimer.isActive(); }

    bool isActive() const { return mActive; }
    /// Takes the canvas (draws on it, no tool takes its input) or lets it go.
    void setActive(bool active);
    /// The scene shown (or to be shown) for the frame.
    FieldScene scene() const;

signals:
    /// A log was opened, a connection made or either dropped.
    void sourceChanged();
    /// Another frame is shown.
    void frameChanged();
    void playingChanged(bool playing);
    /// Reading the log failed while scrubbing (it changed on disk).
    void failed(const QString &error);

private:
    void show(const ssl::Frame &frame);
    void refresh();
    void tick();
    void showLatestLive();

    QPointer<SituationController> mSituations;
    ssl::TeamColor mTeam = ssl::TeamColor::Blue;
    std::unique_ptr<ssl::LogTimeline> mTimeline;
    Planbase mLogPlanbase;
    std::unique_ptr<Coach> mLiveCoach;
    std::unique_ptr<ssl::LiveSession> mSession;
    ssl::Endpoint mVision;
    ssl::Endpoint mReferee;
    Planbase mLivePlanbase;
    std::optional<ssl::Frame> mFrame;
    std::optional<ssl::Frame> mLatestLive; ///< newest datagram frame, not yet shown
    int mLiveFrames = 0;
    QTimer mPlayTimer;
    QElapsedTimer mPlayClock;
    double mPlayTime = 0; ///< log time the playback has reached
    QTimer mLiveRefresh;  ///< shows the newest live frame once the datagrams are read
    bool mActive = false;
};

} // namespace sc
