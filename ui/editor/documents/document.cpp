// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/documents/document.h"

#include "engine/io/savefile.h"

#include <QFileInfo>
#include <QUndoStack>

namespace sc {

Document::Document(const QString &fileName, QObject *parent)
    : QObject(parent), mFileName(fileName), mUndoStack(new QUndoStack(this))
{
    connect(mUndoStack, &QUndoStack::cleanChanged, this,
            [this](bool clean) { emit modifiedChanged(!clean); });
}

Document::~Document() = default;

void Document::setFileName(const QString &fileName)
{
    if (fileName == mFileName)
        return;
    mFileName = fileName;
    emit fileNameChanged(fileName);
}

bool Document::isModified() const
{
    return !mUndoStack->isClean();
}

bool Document::save(const QString &fileName, QString *error)
{
    if (!writeFileAtomically(fileName, toXml(), error))
        return false;
    setFileName(fileName);
    mUndoStack->setClean();
    return true;
}

QString Document::suggestedFileName() const
{
    if (!mFileName.isEmpty())
        return mFileName;
    return displayName().toLower().replace(u' ', u'-') + fileSuffix();
}

DocumentSaver::DocumentSaver(QObject *parent) : QObject(parent) {}

bool DocumentSaver::saveAs(Document *document, const QString &fileName, const NamePrompt &askName)
{
    if (!document)
        return false;
    const QString target = fileName.isEmpty() ? askName() : fileName;
    if (target.isEmpty())
        return false;
    QString error;
    if (!document->save(target, &error)) {
        emit saveFailed(target, error);
        return false;
    }
    emit saved(document, target);
    emit message(tr("Saved %1").arg(QFileInfo(target).fileName()));
    return true;
}

bool DocumentSaver::save(Document *document, const NamePrompt &askName)
{
    return document && saveAs(document, document->fileName(), askName);
}

bool DocumentSaver::settleUnsaved(Document *document, QMessageBox::StandardButton answer,
                                  const NamePrompt &askName)
{
    switch (answer) {
    case QMessageBox::Save:
        return save(document, askName);
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

} // namespace sc
