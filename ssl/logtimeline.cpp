// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/logtimeline.h"

#include "ssl/framepump.h"

#include <algorithm>

namespace sc::ssl {

namespace {

/// Whether @p record gives @p world a new frame: the Replay's choice of
/// records (vision 2014 and referee 2013; the others leave it as it is).
bool feed(WorldModel &world, const LogRecord &record)
{
    switch (LogMessageType(record.type)) {
    case LogMessageType::Vision2014:
        return world.feedVision(record.payload) == WorldModel::Input::NewFrame;
    case LogMessageType::Referee2013:
        world.feedReferee(record.payload);
        return false;
    default:
        return false;
    }
}

} // namespace

LogTimeline::LogTimeline(TeamColor ours, int keyframeEvery)
    : mOurs(ours), mKeyframeEvery(std::max(1, keyframeEvery))
{
}

bool LogTimeline::open(const QString &path, QString *error, Coach *coach,
                       const LiveCoachOptions &options)
{
    LogReader reader;
    if (!reader.open(path, error))
        return false;
    mPath = path;
    FramePump pump(mOurs, coach, options);
    LogRecord record;
    std::optional<std::int64_t> first;
    int lastCommand = -1;
    while (reader.next(record)) {
        if (!first)
            first = record.timestampNs;
        const int frames = frameCount();
        if (frames % mKeyframeEvery == 0 &&
            (mKeyframes.empty() || mKeyframes.back().nextFrame != frames))
            mKeyframes.push_back({frames, record.offset, pump.world()});
        const double t = double(record.timestampNs - *first) * 1e-9;
        const FramePump::Fed in = pump.record(record, t);
        if (in == FramePump::Fed::Bad)
            ++mBad;
        if (in != FramePump::Fed::Frame)
            continue;
        mTimes.push_back(t);
        const LiveDecision &d = pump.frame().decision;
        if (coach && (mDecisions.empty() || d.differsFrom(mDecisions.back().second)))
            mDecisions.emplace_back(frames, d);
        const auto &referee = pump.world().referee();
        const int command = referee ? referee->command : -1;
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

LiveDecision LogTimeline::decisionAt(int index) const
{
    const auto after =
        std::upper_bound(mDecisions.begin(), mDecisions.end(), index,
                         [](int i, const std::pair<int, LiveDecision> &d) { return i < d.first; });
    if (after == mDecisions.begin())
        return {};
    LiveDecision decision = std::prev(after)->second;
    // How a plan ended belongs to its frame alone.
    if (std::prev(after)->first != index)
        decision.ended.reset();
    return decision;
}

const Frame *LogTimeline::cached(int index) const
{
    if (mCache.empty() || index < mCache.front().index || index > mCache.back().index)
        return nullptr;
    return &mCache[std::size_t(index - mCache.front().index)];
}

const Frame *LogTimeline::frame(int index, QString *error)
{
    if (index < 0 || index >= frameCount())
        return nullptr;
    if (const Frame *f = cached(index))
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
        if (!feed(mCursor->world, record))
            continue;
        const WorldModel &world = mCursor->world;
        Frame f{mCursor->nextFrame,
                double(record.timestampNs - mFirstNs) * 1e-9,
                world.situation(),
                world.referee(),
                world.turn(),
                world.isComplete(),
                decisionAt(mCursor->nextFrame)};
        f.situation.gameState = f.decision.gameState.value_or(GameState::Running);
        mCache.push_back(std::move(f));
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
