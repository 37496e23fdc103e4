// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/selection/memory.h"

#include <QString>

#include <functional>

namespace sc {

/// How long updateMemoryFile() waits for another writer of the same memory.
struct MemoryLockOptions
{
    static constexpr int kDefaultTimeoutMs = 10000;
    int timeoutMs = kDefaultTimeoutMs; ///< 0: give up at once if locked
};

/// The lock file that guards @p memoryPath: `MEMORY.lock`, next to it.
QString memoryLockPath(const QString &memoryPath);

/// Read-modify-write of a coach memory file, exclusive between processes
/// and threads: takes `MEMORY.lock` (QLockFile; waits at most
/// @p options.timeoutMs), reads the memory (a missing file is empty), calls
/// @p apply on it, writes it back atomically (writeFileAtomically) and
/// releases the lock. Every writer of a memory (the `coach learn` command,
/// the Strategist's panel, the live Coach) goes through here, so no update
/// is lost when several of them learn at once.
///
/// A lock whose process is gone (a writer killed mid-update) is stale and
/// taken over; so is one untouched for five minutes (a lock file left empty
/// by a crash). On failure the memory file is unchanged, @p apply may or
/// may not have run, and @p error (if given) holds one line per problem:
/// the reader's `FILE:LINE:COLUMN: error: TEXT` diagnostics,
/// `MEMORY: error: locked by another process (pid N) for more than 10 s`,
/// or the save's `MEMORY: error: No space left on device`.
bool updateMemoryFile(const QString &path, const std::function<void(CoachMemory &)> &apply,
                      QString *error, const MemoryLockOptions &options = {});

} // namespace sc
