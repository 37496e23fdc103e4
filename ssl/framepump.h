// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ssl/frame.h"
#include "ssl/livecoach.h"
#include "ssl/logreader.h"
#include "ssl/worldmodel.h"

#include <memory>

namespace sc::ssl {

/// The one SSL frame loop: datagrams or log records into the WorldModel,
/// every merged frame through the LiveCoach (when there is a Coach), and
/// the Frame out. `coach replay` (Replay), `coach live` (LiveSession) and
/// the Strategist's Live mode (LogTimeline, LiveSession) all run on it, so
/// they cannot disagree about a frame.
class FramePump
{
public:
    enum class Fed
    {
        Bad,     ///< the payload did not parse or held impossible values
        Nothing, ///< good, no new frame
        Frame,   ///< frame() holds a new frame
    };

    /// Without @p coach the frames carry no decision. The Coach must
    /// outlive the pump.
    explicit FramePump(TeamColor ours, Coach *coach = nullptr, LiveCoachOptions options = {});
    ~FramePump();
    FramePump(FramePump &&) noexcept;

    /// A vision packet received at @p t (s); with @p decide false a new
    /// frame is merged but the Coach does not see it (before a replay's
    /// window).
    Fed vision(QByteArrayView payload, double t, bool decide = true);
    /// A tracker packet (`TrackerWrapperPacket`) at @p t, as vision().
    Fed tracker(QByteArrayView payload, double t, bool decide = true);
    Fed referee(QByteArrayView payload);
    /// A log record: vision 2014 and referee 2013 are taken, tracker 2020
    /// when the world model uses the tracker; any other type changes
    /// nothing (Nothing).
    Fed record(const LogRecord &record, double t, bool decide = true);

    const Frame &frame() const { return mFrame; }
    const WorldModel &world() const { return mWorld; }
    WorldModel &world() { return mWorld; }
    /// Null without a Coach.
    const LiveCoach *liveCoach() const { return mLive.get(); }

private:
    Fed fed(WorldModel::Input in, double t, bool decide);
    Fed newFrame(double t, bool decide);

    WorldModel mWorld;
    std::unique_ptr<LiveCoach> mLive;
    Frame mFrame;
    int mFrames = 0;
};

} // namespace sc::ssl
