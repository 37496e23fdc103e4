// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ssl/frame.h"
#include "ssl/logreader.h"
#include "ssl/worldmodel.h"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace sc::ssl {

/// A referee command coming into force: the first merged frame that has it.
struct RefereeEvent
{
    int frame = 0;
    int command = 0;
};

/// Random access to the merged frames of a log file without holding the
/// file: the Strategist's timeline scrubber.
///
/// open() streams the file once and keeps, per merged frame, its time (8
/// bytes), the referee events, and every kKeyframeEvery frames a keyframe:
/// the record offset to go on from and a copy of the world model there
/// (the vision merge depends on the frames before, so a frame cannot be
/// rebuilt from its own records). frame(i) goes on from the reading under
/// way when i lies ahead of it within reach, else from the keyframe before
/// i: a plain file seeks to the keyframe's offset; a gzip file cannot seek,
/// so it is decompressed again from the start up to that offset (zlib's
/// state is not saved: keyframes stay independent of the compression).
/// The kCacheFrames frames read last are kept, so that stepping back is
/// cheap. With a Coach, the index pass runs the log through the FramePump
/// as `coach replay` does and keeps each decision that differs from the one
/// before (LiveDecision::differsFrom): a frame carries the Coach's decision of
/// its time. Memory is that of the times, the keyframes, the decisions and
/// the cache, never the file's.
class LogTimeline
{
public:
    static constexpr int kKeyframeEvery = 300; ///< 5 s at 60 Hz
    static constexpr int kCacheFrames = kKeyframeEvery;

    explicit LogTimeline(TeamColor ours, int keyframeEvery = kKeyframeEvery);

    /// Reads @p path through once to index it, with @p coach (may be null:
    /// frames without decisions) deciding on every frame as in a replay;
    /// false with @p error (a sentence) when it is not a log file. The
    /// Coach learns as it plays; give it a copy the caller can spare.
    bool open(const QString &path, QString *error, Coach *coach = nullptr,
              const LiveCoachOptions &options = {});

    const QString &path() const { return mPath; }
    TeamColor ours() const { return mOurs; }
    int frameCount() const { return int(mTimes.size()); }
    /// Of frame @p frame (clamped to the frames).
    double time(int frame) const;
    double duration() const { return mTimes.empty() ? 0 : mTimes.back(); }
    /// The last frame at or before @p t (the first for earlier times).
    int frameAt(double t) const;
    const std::vector<RefereeEvent> &refereeEvents() const { return mEvents; }
    /// The first event after @p frame, or before it; -1 when there is none.
    int nextEvent(int frame) const;
    int previousEvent(int frame) const;

    /// Frame @p index, or null when it is out of range or the file can no
    /// longer be read (@p error says why). Valid until the next call.
    const Frame *frame(int index, QString *error = nullptr);
    /// The Coach's decision on frame @p index (empty without a Coach).
    LiveDecision decisionAt(int index) const;
    /// Frames whose decision differs from the frame before (the lines
    /// `coach replay --json` writes).
    int decisionChanges() const { return int(mDecisions.size()); }

    /// Records the index pass found broken or could not use.
    std::int64_t badRecords() const { return mBad; }
    QStringList problems() const { return mProblems; }
    int keyframeCount() const { return int(mKeyframes.size()); }
    /// Keyframes restarted from so far (for tests of the cursor and cache).
    int restarts() const { return mRestarts; }

private:
    /// Where a reading can start: before the record at @p offset, with
    /// @p nextFrame frames merged and the world model as it was then.
    struct Point
    {
        int nextFrame = 0;
        std::int64_t offset = 0;
        WorldModel world;
    };

    bool restartAt(const Point &point, QString *error);
    bool readNextFrame(QString *error);
    const Frame *cached(int index) const;

    TeamColor mOurs;
    int mKeyframeEvery;
    QString mPath;
    std::int64_t mFirstNs = 0;
    std::vector<double> mTimes;
    std::vector<RefereeEvent> mEvents;
    std::vector<std::pair<int, LiveDecision>> mDecisions; ///< (first frame, decision), by frame
    std::vector<Point> mKeyframes;
    std::int64_t mBad = 0;
    QStringList mProblems;

    LogReader mReader; ///< the reading under way
    std::optional<Point> mCursor;
    std::deque<Frame> mCache; ///< consecutive frames, the cursor's last at the back
    int mRestarts = 0;
};

} // namespace sc::ssl
