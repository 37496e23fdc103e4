// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/live/livememory.h"

#include "engine/io/memoryfilename.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace sc::cli {

LiveMemory::LiveMemory(Coach &coach, QTextStream &err)
    : mCoach(coach), mErr(err), mWriter([this](const MemorySaveResult &r) {
          // Back to the thread that owns the Coach.
          QMetaObject::invokeMethod(
              this, [this, r] { saved(r); }, Qt::QueuedConnection);
      })
{
}

bool LiveMemory::checkWritable(const QString &dir)
{
    const QFileInfo info(dir);
    if (!info.isDir()) {
        mErr << "coach live: error: the memory folder " << dir << " does not exist\n";
        return false;
    }
    if (!info.isWritable()) {
        mErr << "coach live: error: cannot write in the memory folder " << dir << '\n';
        return false;
    }
    return true;
}

bool LiveMemory::openFile(const QString &path)
{
    if (!checkWritable(QFileInfo(path).absolutePath()))
        return false;
    mSync = MemorySync(path);
    mSync.setBase(mCoach.memory()); // loaded by the caller from the same file
    return true;
}

bool LiveMemory::openDirectory(const QString &dir)
{
    if (!QDir().mkpath(dir)) {
        mErr << "coach live: error: cannot create the memory folder " << dir << '\n';
        return false;
    }
    mDir = dir;
    return checkWritable(dir);
}

void LiveMemory::follow(const QString &name)
{
    if (mDir.isEmpty() || (mNamed && name == mOpponent))
        return;
    learnt(); // what the last opponent taught goes to its file
    mNamed = true;
    mOpponent = name;
    mSync = MemorySync(QDir(mDir).filePath(memoryFileNameForTeam(name)));
    const MemoryReadResult read = mSync.load();
    for (const Diagnostic &d : read.diagnostics)
        mErr << d.toString() << '\n';
    mCoach.setMemory(read.value.value_or(CoachMemory{}));
    mErr << "coach live: playing " << (name.isEmpty() ? QStringLiteral("an unnamed team") : name)
         << ", memory " << mSync.path() << '\n';
    mErr.flush();
}

void LiveMemory::learnt()
{
    if (mSync.path().isEmpty() || mCoach.memory() == mSync.base())
        return;
    const CoachMemory &mine = mCoach.memory();
    mWriter.save({mSync.path(), mSync.send(mine), mine, ++mSerial});
}

void LiveMemory::saved(const MemorySaveResult &result)
{
    if (!result.saved) {
        mErr << result.error << '\n';
        mErr.flush();
        return;
    }
    // Only when nothing newer is on its way: the merge needs the counts sent last.
    if (result.path == mSync.path() && result.serial == mSerial)
        mSync.adopt(result.merged, mCoach.memory());
}

bool LiveMemory::finish()
{
    learnt();
    const bool allSaved = mWriter.finish();
    QCoreApplication::sendPostedEvents(this, QEvent::MetaCall); // the last results' errors
    const QStringList written = mWriter.written();
    if (!allSaved)
        mErr << "coach live: error: what was learnt could not all be saved (the errors above "
                "say why)\n";
    if (!mSync.path().isEmpty())
        mErr << "coach live: memory "
             << (written.isEmpty()
                     ? QStringLiteral("unchanged, nothing written")
                     : QStringLiteral("saved to ") + written.join(QStringLiteral(", ")))
             << '\n';
    mErr.flush();
    return allSaved;
}

} // namespace sc::cli
