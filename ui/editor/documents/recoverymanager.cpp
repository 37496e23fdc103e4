// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/documents/recoverymanager.h"

#include "engine/io/savefile.h"
#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QLockFile>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoStack>
#include <QUuid>

namespace sc {

namespace {
constexpr int kDefaultInterval = 5000;
const QString kLockName = QStringLiteral("session.lock");
const QString kIndexName = QStringLiteral("index.ini");

QString recoveredName(const QString &recoveryFile)
{
    Diagnostics diagnostics;
    const std::unique_ptr<PlanbaseDocument> document =
        PlanbaseDocument::load(recoveryFile, &diagnostics);
    return document ? document->planbase().name : QString();
}
} // namespace

QString RecoveryManager::describe(const Recovery &recovery)
{
    if (!recovery.originalFile.isEmpty())
        return QFileInfo(recovery.originalFile).fileName();
    if (recovery.planbaseName.isEmpty())
        return tr("an unsaved new planbase");
    return tr("\u201c%1\u201d, a new planbase never saved").arg(recovery.planbaseName);
}

RecoveryManager::RecoveryManager(DocumentManager *manager, QObject *parent,
                                 const QString &directory)
    : QObject(parent), mManager(manager),
      mDirectory(directory.isEmpty() ? defaultDirectory() : directory), mTimer(new QTimer(this))
{
    mSessionDir = QDir(mDirectory).filePath(QUuid::createUuid().toString(QUuid::WithoutBraces));
    QDir().mkpath(mSessionDir);
    mLock = std::make_unique<QLockFile>(QDir(mSessionDir).filePath(kLockName));
    mLock->setStaleLockTime(0); // only a dead owner makes the lock stale
    mLock->tryLock(0);

    mTimer->setInterval(kDefaultInterval);
    connect(mTimer, &QTimer::timeout, this, &RecoveryManager::writeNow);
    mTimer->start();
    for (int i = 0; i < manager->documentCount(); ++i)
        watch(manager->document(i));
    connect(manager, &DocumentManager::documentAdded, this, &RecoveryManager::watch);
    connect(manager, &DocumentManager::documentAboutToClose, this, &RecoveryManager::forget);
}

RecoveryManager::~RecoveryManager()
{
    // A clean exit: nothing is left to recover.
    mLock->unlock();
    QDir(mSessionDir).removeRecursively();
}

QString RecoveryManager::defaultDirectory()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("recovery"));
}

void RecoveryManager::setInterval(int milliseconds)
{
    mTimer->setInterval(milliseconds);
}

void RecoveryManager::watch(PlanbaseDocument *document)
{
    mDirty[document] = document->isModified();
    connect(document, &PlanbaseDocument::changed, this,
            [this, document] { mDirty[document] = true; });
    connect(document, &PlanbaseDocument::modifiedChanged, this, [this, document](bool modified) {
        // Saved (or undone back to the saved state): the file on disk is the truth.
        if (!modified && mFiles.contains(document)) {
            QFile::remove(mFiles.value(document));
            QSettings index(QDir(mSessionDir).filePath(kIndexName), QSettings::IniFormat);
            index.remove(QFileInfo(mFiles.value(document)).fileName());
            mFiles.remove(document);
        }
        mDirty[document] = modified;
    });
}

void RecoveryManager::forget(PlanbaseDocument *document)
{
    disconnect(document, nullptr, this, nullptr);
    if (mFiles.contains(document)) {
        QFile::remove(mFiles.value(document));
        QSettings index(QDir(mSessionDir).filePath(kIndexName), QSettings::IniFormat);
        index.remove(QFileInfo(mFiles.value(document)).fileName());
    }
    mFiles.remove(document);
    mDirty.remove(document);
}

QString RecoveryManager::fileFor(PlanbaseDocument *document)
{
    auto it = mFiles.find(document);
    if (it == mFiles.end())
        it = mFiles.insert(
            document,
            QDir(mSessionDir).filePath(QStringLiteral("document-%1.planbase.xml").arg(++mNext)));
    return *it;
}

void RecoveryManager::writeNow()
{
    for (int i = 0; i < mManager->documentCount(); ++i) {
        PlanbaseDocument *document = mManager->document(i);
        if (!document->isModified() || !mDirty.value(document))
            continue;
        const QString path = fileFor(document);
        // A failed write (a full disk) leaves the last recovery file whole
        // and the document dirty, so the next tick tries again.
        QString error;
        if (!writeFileAtomically(path, document->toXml(), &error)) {
            qWarning("%s", qPrintable(error));
            continue;
        }
        QSettings index(QDir(mSessionDir).filePath(kIndexName), QSettings::IniFormat);
        index.setValue(QFileInfo(path).fileName(), document->fileName());
        index.sync();
        mDirty[document] = false;
    }
}

std::vector<RecoveryManager::Recovery> RecoveryManager::pendingRecoveries() const
{
    std::vector<Recovery> out;
    const QDir root(mDirectory);
    for (const QString &name : root.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
        const QString dir = root.filePath(name);
        if (dir == mSessionDir)
            continue;
        // A live editor holds its lock; only a dead one's folder is offered.
        QLockFile lock(QDir(dir).filePath(kLockName));
        lock.setStaleLockTime(0);
        if (!lock.tryLock(0))
            continue;
        lock.unlock();
        const QSettings index(QDir(dir).filePath(kIndexName), QSettings::IniFormat);
        for (const QString &file :
             QDir(dir).entryList({QStringLiteral("*.planbase.xml")}, QDir::Files, QDir::Name))
            out.push_back({QDir(dir).filePath(file), index.value(file).toString(), dir,
                           recoveredName(QDir(dir).filePath(file))});
    }
    return out;
}

PlanbaseDocument *RecoveryManager::restore(const Recovery &recovery)
{
    Diagnostics diagnostics;
    std::unique_ptr<PlanbaseDocument> document =
        PlanbaseDocument::load(recovery.recoveryFile, &diagnostics);
    if (!document)
        return nullptr;
    document->setFileName(recovery.originalFile);
    // Recovered work is unsaved work.
    document->undoStack()->resetClean();
    discard(recovery);
    PlanbaseDocument *added = mManager->addDocument(std::move(document));
    mDirty[added] = true;
    return added;
}

void RecoveryManager::discard(const Recovery &recovery)
{
    QFile::remove(recovery.recoveryFile);
    QDir dir(recovery.sessionDir);
    if (dir.entryList({QStringLiteral("*.planbase.xml")}, QDir::Files).isEmpty())
        dir.removeRecursively();
}

} // namespace sc
