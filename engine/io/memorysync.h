// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/memoryio.h"
#include "engine/io/memorystore.h"
#include "engine/selection/memory.h"

#include <QString>

namespace sc {

/// Three-way merge of a memory file: @p file as it is now, plus what a
/// writer changed between its @p base (the counts it last read or wrote)
/// and its @p mine (its counts now). For every record the writer changed:
/// if nobody else touched it (file == base) the result is the writer's
/// record exactly; otherwise the writer's change is added to the file's
/// counts (file + mine - base), clamped to [0, Record::kMaxCount]. So counts
/// add: two writers that each learnt 5 outcomes leave 10 more in the file.
/// A change that lowers counts (forgetting scaled them, a reset dropped the
/// record) lowers the file's by as much, never below 0; a record the writer
/// dropped goes from the file when nothing is left of it. Records the
/// writer did not change are the file's.
CoachMemory mergedMemory(const CoachMemory &file, const CoachMemory &base, const CoachMemory &mine);

/// One writer's link to a memory file that other writers (other `coach
/// live` processes, `coach learn`, the Strategist) update too. It keeps
/// the base: the counts of the file as this writer last read or wrote
/// them, so a save adds only what this writer learnt since (mergedMemory)
/// and never writes over what the others learnt meanwhile.
///
/// Thread-safety: one object belongs to one thread; save() may block on
/// the file's lock (MemoryLockOptions) and on the disk.
class MemorySync
{
public:
    explicit MemorySync(QString path = {}, MemoryLockOptions lock = {});

    const QString &path() const { return mPath; }
    /// The counts of the file as this writer last saw them.
    const CoachMemory &base() const { return mBase; }

    /// Reads the file (missing: empty) and makes it the base; its memory, or
    /// the diagnostics that say why there is none (the base is then empty).
    MemoryReadResult load();
    /// Sets the base to @p memory, e.g. after reading the file elsewhere.
    void setBase(CoachMemory memory) { mBase = std::move(memory); }

    /// Merges what @p mine learnt since the base into the file under its
    /// lock, writes it atomically, and sets both the base and @p mine to
    /// the merged memory. False, with @p error, when the file cannot be
    /// locked, read or written; @p mine and the base are then unchanged.
    bool save(CoachMemory &mine, QString *error);

    /// For a save made elsewhere (a worker thread, MemoryWriter): marks
    /// @p mine as sent, returning the base it was sent against; the base
    /// becomes @p mine.
    CoachMemory send(const CoachMemory &mine);
    /// Takes @p merged, the file after the save of what was sent last, as
    /// the new base, and refreshes @p mine with it: what @p mine learnt
    /// since it was sent stays, what the other writers learnt comes in.
    void adopt(const CoachMemory &merged, CoachMemory &mine);

private:
    QString mPath;
    MemoryLockOptions mLock;
    CoachMemory mBase;
};

} // namespace sc
