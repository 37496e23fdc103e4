// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/documents/filecontroller.h"

#include "ui/editor/documents/document.h"
#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>

namespace sc {

namespace {
constexpr int kMaxRecent = 10;
const QString kRecentKey = QStringLiteral("recentFiles");
} // namespace

FileController::FileController(DocumentManager *manager, QWidget *dialogParent, QObject *parent)
    : QObject(parent), mManager(manager), mSaver(new DocumentSaver(this)),
      mDialogParent(dialogParent)
{
    connect(mSaver, &DocumentSaver::saved, this,
            [this](Document *, const QString &fileName) { noteRecent(fileName); });
    connect(mSaver, &DocumentSaver::saveFailed, this, &FileController::saveFailed);
    connect(mSaver, &DocumentSaver::message, this, &FileController::message);
    mUnsavedPrompt = [this](PlanbaseDocument *document) {
        return QMessageBox::question(mDialogParent, tr("Unsaved changes"),
                                     tr("\u201c%1\u201d has changes that are not saved. Save them?")
                                         .arg(document->displayName()),
                                     QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                     QMessageBox::Save);
    };
    mSaveNamePrompt = [this](PlanbaseDocument *document) {
        return QFileDialog::getSaveFileName(mDialogParent, tr("Save planbase"),
                                            document->suggestedFileName(), fileFilter());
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

std::function<QString()> FileController::askName(PlanbaseDocument *document) const
{
    return [this, document] { return mSaveNamePrompt(document); };
}

bool FileController::save(PlanbaseDocument *document)
{
    return mSaver->save(document, askName(document));
}

bool FileController::saveAs(PlanbaseDocument *document, const QString &fileName)
{
    return mSaver->saveAs(document, fileName, askName(document));
}

bool FileController::close(PlanbaseDocument *document)
{
    if (!document)
        return true;
    if (document->isModified()) {
        mManager->setCurrent(document, mManager->currentDocument() == document
                                           ? mManager->currentPath()
                                           : ElementPath{});
        if (!mSaver->settleUnsaved(document, mUnsavedPrompt(document), askName(document)))
            return false;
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
