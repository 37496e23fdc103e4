// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/replay.h"

namespace sc::ssl {

Replay::Replay(Coach &coach, TeamColor ours, LiveCoachOptions options)
    : mPump(ours, &coach, options)
{
}

bool Replay::open(const QString &path, QString *error)
{
    return mReader.open(path, error);
}

void Replay::run(Window window, const std::function<bool(const Frame &)> &onFrame)
{
    LogRecord record;
    std::optional<std::int64_t> first;
    bool goOn = true;
    while (goOn && mReader.next(record)) {
        if (!first)
            first = record.timestampNs;
        const double t = double(record.timestampNs - *first) * 1e-9;
        if (t > window.to && record.type != int(LogMessageType::Index2021))
            break;
        goOn = feed(record, t, window, onFrame);
    }
    // Records the reader found broken are bad too; a record read past the
    // window is not counted.
    mCounts.bad += mReader.bad();
    mCounts.records = mCounts.visionFrames + mCounts.referee + mCounts.skipped + mCounts.bad;
}

void Replay::bad(const LogRecord &record, const QString &text)
{
    ++mCounts.bad;
    if (mProblems.size() < LogReader::kMaxProblems)
        mProblems.append(QStringLiteral("offset %1: %2").arg(record.offset).arg(text));
}

bool Replay::feed(const LogRecord &record, double t, Window window,
                  const std::function<bool(const Frame &)> &onFrame)
{
    switch (LogMessageType(record.type)) {
    case LogMessageType::Vision2014:
        break;
    case LogMessageType::Tracker2020:
        if (!mPump.world().usesTracker()) {
            ++mCounts.skipped;
            return true;
        }
        break;
    case LogMessageType::Referee2013:
        if (mPump.referee(record.payload) == FramePump::Fed::Bad)
            bad(record, QStringLiteral("a referee message that does not parse or lacks "
                                       "its command, stage or teams"));
        else
            ++mCounts.referee;
        return true;
    case LogMessageType::Blank:
    case LogMessageType::Unknown:
    case LogMessageType::Vision2010:
    case LogMessageType::Index2021:
        ++mCounts.skipped;
        return true;
    default:
        bad(record, QStringLiteral("unknown record type %1").arg(record.type));
        return true;
    }
    const bool inWindow = t >= window.from;
    const bool tracked = record.type == int(LogMessageType::Tracker2020);
    const FramePump::Fed in = tracked ? mPump.tracker(record.payload, t, inWindow)
                                      : mPump.vision(record.payload, t, inWindow);
    if (in == FramePump::Fed::Bad) {
        bad(record, tracked
                        ? QStringLiteral("a tracker packet that does not parse or lacks its frame")
                        : QStringLiteral("a vision packet that does not parse or holds "
                                         "impossible values"));
        return true;
    }
    ++mCounts.visionFrames;
    if (in != FramePump::Fed::Frame || !inWindow)
        return true;
    ++mCounts.mergedFrames;
    return onFrame(mPump.frame());
}

} // namespace sc::ssl
