// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "sim/robotcommand.h"

#include <QString>

#include <cstdint>
#include <memory>

namespace sc::ssl {
class LogWriter;
}

namespace sc::sim {

/// Writes simulated episodes as an `SSL_LOG_FILE` (`coach play --record`,
/// docs/simulation.md, "Recording"): what a league log holds, so that
/// `coach replay` and the Strategist read it like a game. Our team is blue
/// and attacks +x (blue's goal on -x); one camera sees everything; each
/// frame is a vision detection at the episode's frame rate; geometry
/// comes every 3 s; the referee says FORCE_START while an episode runs
/// (also every 0.1 s) and STOP for half a second between episodes. The log
/// clock starts at a fixed time, so the same episodes give the same bytes.
class Recorder
{
public:
    Recorder();
    ~Recorder();
    Recorder(const Recorder &) = delete;
    Recorder &operator=(const Recorder &) = delete;

    /// Creates @p path (gzip when it ends in "gz"); false, with @p error set, when it cannot.
    bool open(const QString &path, const Field &field, QString *error);
    /// An episode starts: FORCE_START with its first frame.
    void startEpisode();
    /// One vision frame of the episode under way (view.time from its start).
    void frame(const WorldView &view);
    /// The episode ended: STOP, with the last frame held for half a second.
    void endEpisode();
    /// Flushes and closes; false, with @p error set, when anything could not be written.
    bool close(QString *error);

private:
    /// STOP, and @p view for half a second.
    void holdFrames(const WorldView &view);
    void writeVision(std::int64_t ns, const WorldView &view);
    void writeGeometry(std::int64_t ns);
    void writeReferee(std::int64_t ns, int command);

    std::unique_ptr<ssl::LogWriter> mLog;
    QString mPath;
    Field mField;
    std::int64_t mEpisodeStartNs = 0; ///< log time of the running episode's t = 0
    std::int64_t mLastNs = 0;
    std::int64_t mLastGeometryNs = -1;
    std::int64_t mLastRefereeNs = -1;
    std::uint32_t mFrame = 0;
    std::uint32_t mCommandCounter = 0;
    int mCommand = -1;
    bool mStarting = false; ///< startEpisode() called, its first frame not yet seen
    WorldView mLastView;
};

} // namespace sc::sim
