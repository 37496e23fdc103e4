// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMessageBox>
#include <QObject>
#include <QString>

#include <functional>

class QUndoStack;

namespace sc {

/// What every open document has, whatever it holds (a planbase, a
/// situation): its file, its undo stack, its modified state and its save,
/// as Tiled's Document. Subclasses add the model, its mutators and their
/// change signal, and say how they are written (toXml()).
///
/// The document is modified while its undo stack is not clean: save()
/// marks the stack clean, undoing past that point makes it modified again.
class Document : public QObject
{
    Q_OBJECT
public:
    ~Document() override;

    QString fileName() const { return mFileName; }
    void setFileName(const QString &fileName);
    /// What the window title, the tabs and the prompts call the document.
    virtual QString displayName() const = 0;

    QUndoStack *undoStack() const { return mUndoStack; }
    bool isModified() const;

    /// The canonical XML of the engine's writer: what save() writes.
    virtual QByteArray toXml() const = 0;
    /// Writes toXml() atomically (writeFileAtomically) to @p fileName, takes
    /// that name and marks the document clean. On failure the file, the
    /// name and the modified state stay as they were; @p error says why.
    bool save(const QString &fileName, QString *error);

    /// What Save As offers: the file's name, else the display name as a
    /// file name ("New planbase" -> "new-planbase.planbase.xml").
    QString suggestedFileName() const;

signals:
    void modifiedChanged(bool modified);
    void fileNameChanged(const QString &fileName);

protected:
    explicit Document(const QString &fileName, QObject *parent = nullptr);
    /// The ending of the kind's files, e.g. ".planbase.xml".
    virtual QString fileSuffix() const = 0;

private:
    QString mFileName;
    QUndoStack *mUndoStack;
};

/// Save, Save As and the answer to "Save your changes?" for every kind of
/// document: the GUI's one save path. The file actions of each kind
/// (FileController, SituationActions) own one, ask their own questions and
/// pass on its signals.
class DocumentSaver : public QObject
{
    Q_OBJECT
public:
    /// Asked for a file name to save to; empty = cancelled.
    using NamePrompt = std::function<QString()>;

    explicit DocumentSaver(QObject *parent = nullptr);

    /// Saves @p document to @p fileName, or, when that is empty, to the name
    /// @p askName gives. False when there is no document, the coach
    /// cancelled or the save failed (saveFailed says why).
    bool saveAs(Document *document, const QString &fileName, const NamePrompt &askName);
    /// Saves under the document's own name (asks for one when it has none).
    bool save(Document *document, const NamePrompt &askName);
    /// Acts on the coach's @p answer to "Save the changes?": Save saves
    /// (true if it did), Discard lets the changes go (true), anything else
    /// cancels (false).
    bool settleUnsaved(Document *document, QMessageBox::StandardButton answer,
                       const NamePrompt &askName);

signals:
    /// After a successful save, before message().
    void saved(sc::Document *document, const QString &fileName);
    void saveFailed(const QString &fileName, const QString &error);
    void message(const QString &text);
};

} // namespace sc
