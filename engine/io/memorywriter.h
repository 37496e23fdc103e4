// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/memorystore.h"
#include "engine/selection/memory.h"

#include <QString>
#include <QStringList>

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace sc {

/// One save for MemoryWriter: merge what a writer learnt from @p base to
/// @p mine into the file at @p path (mergedMemory, under the file's lock).
struct MemorySaveJob
{
    QString path;
    CoachMemory base;
    CoachMemory mine;
    quint64 serial = 0; ///< the caller's number for it, given back in the result
};

/// What a MemorySaveJob came to.
struct MemorySaveResult
{
    QString path;
    quint64 serial = 0; ///< of the last job merged into this save
    bool saved = false;
    QString error;      ///< when not saved: one line per problem
    CoachMemory merged; ///< when saved: the file as written
};

/// Saves coach memories on a thread of its own, so that a receiving thread
/// never waits for the lock, the disk or its sync. Saves of one file that
/// wait together are coalesced into one: a job whose base is the counts of
/// the job still waiting for its path (as MemorySync::send() makes them)
/// extends that job (its base stays, its counts become the newer ones), so
/// a flood of outcomes costs one save at a time. A failed save is kept and
/// tried again with the next job of its path, or by finish(), which gives
/// up on it after that last try.
///
/// Thread-safety: save() and finish() may be called from any thread;
/// @p onSaved runs on the writer's thread, once per save attempted.
class MemoryWriter
{
public:
    using Callback = std::function<void(const MemorySaveResult &)>;

    explicit MemoryWriter(Callback onSaved = {}, MemoryLockOptions lock = {});
    /// Waits for the pending saves (finish()).
    ~MemoryWriter();

    /// Queues @p job; returns at once.
    void save(MemorySaveJob job);
    /// Waits until no save is pending or under way, a failed one tried once
    /// more and then dropped; true when everything sent since the last
    /// finish() was saved. Later save() calls still work.
    bool finish();

    /// The files written so far, sorted.
    QStringList written() const;
    /// Saves that failed so far (each also reported through the callback).
    int failures() const;

private:
    struct Entry
    {
        MemorySaveJob job;
        bool failed = false; ///< tried and failed: waits for a new job or finish()
    };

    void run();
    /// The next entry to try, or end(); with the mutex held.
    std::deque<Entry>::iterator next();
    MemorySaveResult attempt(const MemorySaveJob &job) const;

    Callback mOnSaved;
    MemoryLockOptions mLock;
    mutable std::mutex mMutex;
    std::condition_variable mWake;
    std::condition_variable mIdle;
    std::deque<Entry> mQueue;
    QStringList mWritten;
    int mFailures = 0;
    bool mFinishing = false; ///< finish() waits: failed entries get their last try
    bool mLost = false;      ///< a job was dropped unsaved since the last finish()
    bool mBusy = false;
    bool mStop = false;
    std::thread mThread; ///< last: starts once the rest is ready
};

} // namespace sc
