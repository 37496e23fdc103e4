// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/memorystore.h"

#include "engine/io/memoryio.h"
#include "engine/io/savefile.h"

#include <QLockFile>
#include <QStringList>

#include <algorithm>
#include <cerrno>

namespace sc {

namespace {

/// Longer than any update takes; only a lock file a crash left without its
/// owner's pid grows this old.
constexpr int kStaleLockMs = 5 * 60 * 1000;

QString lockError(const QString &path, const QLockFile &lock, int timeoutMs, int osError)
{
    switch (lock.error()) {
    case QLockFile::LockFailedError: {
        qint64 pid = 0;
        QString host, app;
        const QString owner =
            lock.getLockInfo(&pid, &host, &app) ? QStringLiteral(" (pid %1)").arg(pid) : QString();
        const QString wait = timeoutMs % 1000 == 0 ? QStringLiteral("%1 s").arg(timeoutMs / 1000)
                                                   : QStringLiteral("%1 ms").arg(timeoutMs);
        return QStringLiteral("%1: error: locked by another process%2 for more than %3")
            .arg(path, owner, wait);
    }
    case QLockFile::PermissionError:
        return QStringLiteral("%1: error: cannot create the lock file %2: Permission denied")
            .arg(path, memoryLockPath(path));
    default: // QLockFile says no more; errno, taken right after, does
        return QStringLiteral("%1: error: cannot create the lock file %2: %3")
            .arg(path, memoryLockPath(path),
                 osError ? qt_error_string(osError) : QStringLiteral("unknown reason"));
    }
}

} // namespace

QString memoryLockPath(const QString &memoryPath)
{
    return memoryPath + QStringLiteral(".lock");
}

bool updateMemoryFile(const QString &path, const std::function<void(CoachMemory &)> &apply,
                      QString *error, const MemoryLockOptions &options)
{
    QLockFile lock(memoryLockPath(path));
    lock.setStaleLockTime(kStaleLockMs); // a dead owner's lock is stale at once
    errno = 0;
    if (!lock.tryLock(std::max(0, options.timeoutMs))) {
        const int osError = errno;
        if (error)
            *error = lockError(path, lock, options.timeoutMs, osError);
        return false;
    }
    MemoryReadResult read = readMemoryFile(path);
    if (!read.value) {
        if (error) {
            QStringList lines;
            for (const Diagnostic &d : read.diagnostics)
                lines << d.toString();
            *error = lines.join(QLatin1Char('\n'));
        }
        return false;
    }
    apply(*read.value);
    return writeFileAtomically(path, writeMemory(*read.value), error);
}

} // namespace sc
