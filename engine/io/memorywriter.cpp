// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/memorywriter.h"

#include "engine/io/memorysync.h"

#include <algorithm>

namespace sc {

MemoryWriter::MemoryWriter(Callback onSaved, MemoryLockOptions lock)
    : mOnSaved(std::move(onSaved)), mLock(lock), mThread([this] { run(); })
{
}

MemoryWriter::~MemoryWriter()
{
    finish();
    {
        const std::lock_guard guard(mMutex);
        mStop = true;
    }
    mWake.notify_all();
    mThread.join();
}

void MemoryWriter::save(MemorySaveJob job)
{
    {
        const std::lock_guard guard(mMutex);
        const auto last = std::find_if(mQueue.rbegin(), mQueue.rend(),
                                       [&](const Entry &e) { return e.job.path == job.path; });
        if (last != mQueue.rend() && last->job.mine == job.base) {
            last->job.mine = std::move(job.mine);
            last->job.serial = job.serial;
            last->failed = false; // the new counts are worth another try
        } else {
            mQueue.push_back({std::move(job)});
        }
    }
    mWake.notify_all();
}

bool MemoryWriter::finish()
{
    std::unique_lock guard(mMutex);
    mFinishing = true;
    mWake.notify_all();
    mIdle.wait(guard, [this] { return mQueue.empty() && !mBusy; });
    mFinishing = false;
    const bool allSaved = !mLost;
    mLost = false;
    return allSaved;
}

QStringList MemoryWriter::written() const
{
    const std::lock_guard guard(mMutex);
    return mWritten;
}

int MemoryWriter::failures() const
{
    const std::lock_guard guard(mMutex);
    return mFailures;
}

std::deque<MemoryWriter::Entry>::iterator MemoryWriter::next()
{
    return std::find_if(mQueue.begin(), mQueue.end(),
                        [this](const Entry &e) { return !e.failed || mFinishing; });
}

MemorySaveResult MemoryWriter::attempt(const MemorySaveJob &job) const
{
    MemorySaveResult result;
    result.path = job.path;
    result.serial = job.serial;
    result.saved = updateMemoryFile(
        job.path,
        [&](CoachMemory &file) {
            file = mergedMemory(file, job.base, job.mine);
            result.merged = file;
        },
        &result.error, mLock);
    if (!result.saved)
        result.merged = {};
    return result;
}

void MemoryWriter::run()
{
    std::unique_lock guard(mMutex);
    for (;;) {
        mWake.wait(guard, [this] { return mStop || next() != mQueue.end(); });
        if (mStop)
            return;
        const auto it = next();
        const bool lastTry = it->failed; // only finish() retries a failed entry
        const MemorySaveJob job = it->job;
        mQueue.erase(it);
        mBusy = true;
        guard.unlock();
        const MemorySaveResult result = attempt(job);
        if (mOnSaved)
            mOnSaved(result);
        guard.lock();
        mBusy = false;
        if (result.saved) {
            if (!mWritten.contains(job.path)) {
                mWritten << job.path;
                mWritten.sort();
            }
        } else {
            ++mFailures;
            if (lastTry)
                mLost = true;
            else
                mQueue.push_front({job, true});
        }
        if (mQueue.empty())
            mIdle.notify_all();
    }
}

} // namespace sc
