// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/diagnostic.h"

#include <QMessageBox>
#include <QObject>
#include <QStringList>

#include <functional>

namespace sc {

class DocumentManager;
class DocumentSaver;
class PlanbaseDocument;

/// New, Open, Save, Save As, Recent files and Close of planbases, with the
/// prompt for unsaved changes. Saves go through the DocumentSaver that
/// situations use too: atomic, in the engine's canonical XML.
class FileController : public QObject
{
    Q_OBJECT
public:
    /// Asked before closing a modified document: Save, Discard or Cancel.
    using UnsavedPrompt = std::function<QMessageBox::StandardButton(PlanbaseDocument *)>;
    /// Asked for a file name to save to; empty = cancelled.
    using SaveNamePrompt = std::function<QString(PlanbaseDocument *)>;

    FileController(DocumentManager *manager, QWidget *dialogParent, QObject *parent = nullptr);

    /// An empty planbase named @p name (default "New planbase").
    PlanbaseDocument *newDocument(const QString &name = {});
    /// Opens each file (or shows it if already open); failures are reported
    /// through loadFailed. Returns the number opened.
    int open(const QStringList &fileNames);
    bool save(PlanbaseDocument *document);
    bool saveAs(PlanbaseDocument *document, const QString &fileName = {});
    /// Closes after asking about unsaved changes; false if the coach cancelled.
    bool close(PlanbaseDocument *document);
    bool closeAll();

    QStringList recentFiles() const;
    void clearRecentFiles();

    /// Replace the dialogs, e.g. in tests.
    void setUnsavedPrompt(UnsavedPrompt prompt) { mUnsavedPrompt = std::move(prompt); }
    void setSaveNamePrompt(SaveNamePrompt prompt) { mSaveNamePrompt = std::move(prompt); }

    static QString fileFilter();

signals:
    void loadFailed(const QString &fileName, const sc::Diagnostics &diagnostics);
    void saveFailed(const QString &fileName, const QString &error);
    void recentFilesChanged();
    void message(const QString &text);

private:
    void noteRecent(const QString &fileName);
    /// The name prompt, for @p document, as DocumentSaver asks for it.
    std::function<QString()> askName(PlanbaseDocument *document) const;

    DocumentManager *mManager;
    DocumentSaver *mSaver;
    QWidget *mDialogParent;
    UnsavedPrompt mUnsavedPrompt;
    SaveNamePrompt mSaveNamePrompt;
};

} // namespace sc
