// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDir>
#include <QHash>
#include <QObject>
#include <QStringList>

#include <memory>

class QLockFile;
class QTimer;

namespace sc {

class DocumentManager;
class PlanbaseDocument;

/// Writes every modified document to a recovery file every few seconds and,
/// after a crash, offers those files back.
///
/// Each running editor keeps its files in a session folder of its own under
/// the recovery directory (AppDataLocation/recovery by default), held by a
/// lock file. A folder whose lock is stale belongs to an editor that died:
/// its files are what can be recovered. A clean save or close removes a
/// document's file; a clean exit removes the session folder.
class RecoveryManager : public QObject
{
    Q_OBJECT
public:
    struct Recovery
    {
        QString recoveryFile; ///< the planbase as it was when last written
        QString originalFile; ///< where it came from; empty for a new document
        QString sessionDir;
        QString planbaseName; ///< the recovered planbase's own name, empty if unreadable
    };
    /// How the recovery offer names @p recovery: its file, or for work
    /// never saved the name the coach gave the planbase.
    static QString describe(const Recovery &recovery);

    explicit RecoveryManager(DocumentManager *manager, QObject *parent = nullptr,
                             const QString &directory = {});
    ~RecoveryManager() override;

    static QString defaultDirectory();
    QString sessionDirectory() const { return mSessionDir; }
    void setInterval(int milliseconds);

    /// Writes every modified document now (the timer calls this).
    void writeNow();
    /// What editors that died left behind.
    std::vector<Recovery> pendingRecoveries() const;
    /// Opens a recovered document, modified and named after its original
    /// file; removes the recovery file. Returns nullptr if unreadable.
    PlanbaseDocument *restore(const Recovery &recovery);
    /// Forgets a crashed session's files without opening them.
    void discard(const Recovery &recovery);

private:
    void watch(PlanbaseDocument *document);
    void forget(PlanbaseDocument *document);
    QString fileFor(PlanbaseDocument *document);

    DocumentManager *mManager;
    QString mDirectory;
    QString mSessionDir;
    std::unique_ptr<QLockFile> mLock;
    QTimer *mTimer;
    QHash<PlanbaseDocument *, QString> mFiles;
    QHash<PlanbaseDocument *, bool> mDirty; ///< changed since last written
    int mNext = 0;
};

} // namespace sc
