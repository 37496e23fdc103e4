// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/logtimeline.h"

#include <algorithm>

namespace sc::ssl {

namespace {

/// What a record does to the world model: the Replay's choice of records
/// (vision 2014 and referee 2013; the others leave it as it is).
WorldModel::Input feed(WorldModel &world, const LogRecord &record)
{
    switch (LogMessageType(record.type)) {
    case LogMessageType::Vision2014:
        return world.feedVision(record.payload);
    case LogMessageType::Referee2013:
        return world.feedReferee(record.payload);
    default:
        return WorldModel::Input::Nothing;
    }
}

} // namespace

LogTimeline::LogTimeline(TeamColor ours, int keyframeEvery)
    : mOurs(ours), mKeyframeEvery(std::max(1, keyframeEvery))
{
}

bool LogTimeline::open(const QString &path, QString *error)
{
    LogReader reader;
    if (!reader.open(path, error))
        return false;
    mPath = path;
    WorldModel world(mOurs);
    LogRecord record;
    std::optional<std::int64_t> first;
    int lastCommand = -1;
    while (reader.next(record)) {
        if (!first)
            first = record.timestampNs;
        const int frames = frameCount();
        if (frames % mKeyframeEvery == 0 &&
            (mKeyframes.empty() || mKeyframes.back().nextFrame != frames))
            mKeyframes.push_back({frames, record.offset, world});
        const WorldModel::Input in = feed(world, record);
        if (in == WorldModel::Input::Bad)
            ++mBad;
        if (in != WorldModel::Input::NewFrame)
            continue;
        mTimes.push_back(double(record.timestampNs - *first) * 1e-9);
        const int command = world.referee() ? world.referee()->command : -1;
        if (command >= 0 && command != lastCommand)
            mEvents.push_back({frames, command});
        lastCommand = command;
    }
    mFirstNs = first.value_or(0);
    mBad += reader.bad();
    mProblems = reader.problems();
    return true;
}

double LogTimeline::time(int frame) const
{
    if (mTimes.empty())
        return 0;
    return mTimes[std::size_t(std::clamp(frame, 0, frameCount() - 1))];
}

int LogTimeline::frameAt(double t) const
{
    const auto after = std::upper_bound(mTimes.begin(), mTimes.end(), t);
    return std::max(0, int(after - mTimes.begin()) - 1);
}

int LogTimeline::nextEvent(int frame) const
{
    for (const RefereeEvent &e : mEvents)
        if (e.frame > frame)
            return e.frame;
    return -1;
}

int LogTimeline::previousEvent(int frame) const
{
    for (auto e = mEvents.rbegin(); e != mEvents.rend(); ++e)
        if (e->frame < frame)
            return e->frame;
    return -1;
}

const TimelineFrame *LogTimeline::cached(int index) const
{
    if (mCache.empty() || index < mCache.front().index || index > mCache.back().index)
        return nullptr;
    return &mCache[std::size_t(index - mCache.front().index)];
}

const TimelineFrame *LogTimeline::frame(int index, QString *error)
{
    if (index < 0 || index >= frameCount())
        return nullptr;
    if (const TimelineFrame *f = cached(index))
        return f;
    // The keyframe at or before the frame; the reading under way when it is
    // between that keyframe and the frame (never further back).
    const auto key =
        std::prev(std::upper_bound(mKeyframes.begin(), mKeyframes.end(), index,
                                   [](int i, const Point &p) { return i < p.nextFrame; }));
    const bool goOn =
        mCursor && mCursor->nextFrame <= index && mCursor->nextFrame >= key->nextFrame;
    if (!goOn && !restartAt(*key, error))
        return nullptr;
    while (mCursor->nextFrame <= index)
        if (!readNextFrame(error))
            return nullptr;
    return &mCache.back();
}

bool LogTimeline::restartAt(const Point &point, QString *error)
{
    ++mRestarts;
    mCursor.reset();
    mCache.clear();
    QString why;
    mReader = LogReader{};
    if (!mReader.open(mPath, &why) || !mReader.skipTo(point.offset)) {
        if (error)
            *error =
                why.isEmpty() ? QStringLiteral("the log file changed since it was opened") : why;
        return false;
    }
    mCursor = point;
    return true;
}

bool LogTimeline::readNextFrame(QString *error)
{
    LogRecord record;
    while (mReader.next(record)) {
        if (feed(mCursor->world, record) != WorldModel::Input::NewFrame)
            continue;
        const WorldModel &world = mCursor->world;
        mCache.push_back({mCursor->nextFrame, double(record.timestampNs - mFirstNs) * 1e-9,
                          world.situation(), world.referee(), world.isTurned()});
        if (int(mCache.size()) > kCacheFrames)
            mCache.pop_front();
        ++mCursor->nextFrame;
        return true;
    }
    mCursor.reset();
    if (error)
        *error = QStringLiteral("the log file ends before the frame (it changed since it "
                                "was opened)");
    return false;
}

} // namespace sc::ssl
