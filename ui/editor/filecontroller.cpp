// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/filecontroller.h"

#include "ui/editor/documentmanager.h"
#include "ui/editor/planbasedocument.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QUndoStack>

namespace sc {

namespace {
constexpr int kMaxRecent = 10;
const QString kRecentKey = QStringLiteral("recentFiles");
} // namespace

FileController::FileController(DocumentManager *manager, QWidget *dialogParent, QObject *parent)
    : QObject(parent), mManager(manager), mDialogParent(dialogParent)
{
    mUnsavedPrompt = [this](PlanbaseDocument *document) {
        return QMessageBox::question(mDialogParent, tr("Unsaved changes"),
                                     tr("\u201c%1\u201d has changes that are not saved. Save them?")
                                         .arg(document->displayName()),
                                     QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                     QMessageBox::Save);
    };
    mSaveNamePrompt = [this](PlanbaseDocument *document) {
        QString suggestion = document->fileName();
        if (suggestion.isEmpty())
            suggestion = document->displayName().toLower().replace(u' ', u'-') +
                         QStringLiteral(".planbase.xml");
        return QFileDialog::getSaveFileName(mDialogParent, tr("Save planbase"), suggestion,
                                            fileFilter());
    };
}

QString FileController::fileFilter()
{
    return tr("Planbases (*.planbase.xml);;XML files (*.xml);;All files (*)");
}

PlanbaseDocument *FileController::newDocument(const QString &name)
{
    Planbase planbase;
    planbase.name = name.trimmed().isEmpty() ? tr("New planbase") : name.trimmed();
    return mManager->addDocument(std::make_unique<PlanbaseDocument>(std::move(planbase)));
}

int FileController::open(const QStringList &fileNames)
{
    int opened = 0;
    for (const QString &fileName : fileNames) {
        if (PlanbaseDocument *open = mManager->findByFileName(fileName)) {
            mManager->setCurrent(open, mManager->currentPath());
            ++opened;
            continue;
        }
        Diagnostics diagnostics;
        std::unique_ptr<PlanbaseDocument> document = PlanbaseDocument::load(fileName, &diagnostics);
        if (!document) {
            emit loadFailed(fileName, diagnostics);
            continue;
        }
        mManager->addDocument(std::move(document));
        noteRecent(fileName);
        ++opened;
    }
    if (!fileNames.isEmpty())
        emit message(tr("Opened %1 of %n file(s).", nullptr, int(fileNames.size())).arg(opened));
    return opened;
}

bool FileController::save(PlanbaseDocument *document)
{
    if (!document)
        return false;
    return saveAs(document, document->fileName());
}

bool FileController::saveAs(PlanbaseDocument *document, const QString &fileName)
{
    if (!document)
        return false;
    const QString target = fileName.isEmpty() ? mSaveNamePrompt(document) : fileName;
    if (target.isEmpty())
        return false;
    QString error;
    if (!document->save(target, &error)) {
        emit saveFailed(target, error);
        return false;
    }
    noteRecent(target);
    emit message(tr("Saved %1").arg(QFileInfo(target).fileName()));
    return true;
}

bool FileController::close(PlanbaseDocument *document)
{
    if (!document)
        return true;
    if (document->isModified()) {
        mManager->setCurrent(document, mManager->currentDocument() == document
                                           ? mManager->currentPath()
                                           : ElementPath{});
        switch (mUnsavedPrompt(document)) {
        case QMessageBox::Save:
            if (!save(document))
                return false;
            break;
        case QMessageBox::Discard:
            break;
        default:
            return false;
        }
    }
    mManager->closeDocument(document);
    return true;
}

bool FileController::closeAll()
{
    while (mManager->documentCount() > 0)
        if (!close(mManager->document(mManager->documentCount() - 1)))
            return false;
    return true;
}

QStringList FileController::recentFiles() const
{
    return QSettings().value(kRecentKey).toStringList();
}

void FileController::clearRecentFiles()
{
    QSettings().remove(kRecentKey);
    emit recentFilesChanged();
}

void FileController::noteRecent(const QString &fileName)
{
    const QString path = QFileInfo(fileName).absoluteFilePath();
    QStringList files = recentFiles();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecent)
        files.removeLast();
    QSettings().setValue(kRecentKey, files);
    emit recentFilesChanged();
}

} // namespace sc
