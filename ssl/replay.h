// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ssl/framepump.h"
#include "ssl/logreader.h"
#include "ssl/worldmodel.h"

#include <functional>
#include <limits>

namespace sc::ssl {

/// What a replay counted, record by record: records = visionFrames +
/// referee + skipped + bad.
struct ReplayCounts
{
    std::int64_t records = 0;
    std::int64_t visionFrames = 0; ///< good vision 2014 records
    std::int64_t referee = 0;      ///< good referee records
    std::int64_t skipped = 0;      ///< records of a known type the Coach does not use
    std::int64_t bad = 0;          ///< unknown type, unparsable payload, broken record
    std::int64_t mergedFrames = 0; ///< frames the Coach ran on
};

/// The live Coach over a log file, as fast as the file reads: records go
/// through the FramePump; each merged frame within [from, to] goes through
/// the LiveCoach and to the caller.
class Replay
{
public:
    Replay(Coach &coach, TeamColor ours, LiveCoachOptions options = {});

    /// Opens the log; false with @p error (a sentence) when it is not one.
    bool open(const QString &path, QString *error);

    struct Window
    {
        double from = 0;
        double to = std::numeric_limits<double>::infinity();
    };
    /// Runs to the end of the log or of the window, or until @p onFrame
    /// returns false.
    void run(Window window, const std::function<bool(const Frame &)> &onFrame);

    const ReplayCounts &counts() const { return mCounts; }
    /// One line per bad record ("offset N: ..."), the reader's and the
    /// replay's, the first LogReader::kMaxProblems of each.
    QStringList problems() const { return mReader.problems() + mProblems; }
    const LogReader &reader() const { return mReader; }
    const LiveCoach &liveCoach() const { return *mPump.liveCoach(); }
    const WorldModel &world() const { return mPump.world(); }
    /// The field until a geometry packet says otherwise (WorldModel::setField()).
    void setField(const Field &field) { mPump.world().setField(field); }
    /// The frames come from the log's tracker records (type 5); vision
    /// records give the geometry only (WorldModel::useTracker()).
    void useTracker(bool use) { mPump.world().useTracker(use); }

private:
    bool feed(const LogRecord &record, double t, Window window,
              const std::function<bool(const Frame &)> &onFrame);

    void bad(const LogRecord &record, const QString &text);

    LogReader mReader;
    QStringList mProblems;
    FramePump mPump;
    ReplayCounts mCounts;
};

} // namespace sc::ssl
