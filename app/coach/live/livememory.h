// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/memorysync.h"
#include "engine/io/memorywriter.h"
#include "engine/selection/coach.h"

#include <QObject>
#include <QTextStream>

namespace sc::cli {

/// The memory `coach live` learns into: one file (--memory M) or one per
/// opponent (--memory-dir DIR, memoryFileNameForTeam()). After each outcome
/// learnt() hands what the Coach learnt since the last save to a
/// MemoryWriter thread, which merges it into the file under its lock
/// (MemorySync), so the sockets never wait for the disk and nothing another
/// writer learnt is lost; the merged file comes back into the Coach.
class LiveMemory : public QObject
{
    Q_OBJECT
public:
    LiveMemory(Coach &coach, QTextStream &err);

    /// --memory M, already loaded into the Coach: checks that M's folder is
    /// there and writable; false after saying why.
    bool openFile(const QString &path);
    /// --memory-dir DIR: makes DIR if needed and checks that it is
    /// writable; false after saying why.
    bool openDirectory(const QString &dir);
    /// With a directory: switches to the memory of opponent @p name when
    /// it is not the one loaded (saving what was learnt of the last one).
    void follow(const QString &name);
    /// Saves what the Coach learnt (off this thread); returns at once.
    void learnt();
    /// Waits for the last save; says which files were written and, when
    /// learning could not be saved, why. False in that case.
    bool finish();

private:
    bool checkWritable(const QString &dir);
    void saved(const MemorySaveResult &result);

    Coach &mCoach;
    QTextStream &mErr;
    QString mDir;
    QString mOpponent;
    bool mNamed = false;
    MemorySync mSync;
    quint64 mSerial = 0;  ///< of the last save sent
    MemoryWriter mWriter; ///< last: its thread stops before the rest goes
};

} // namespace sc::cli
