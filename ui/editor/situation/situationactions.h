// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/diagnostic.h"

#include <QMessageBox>
#include <QObject>

#include <functional>

class QAction;
class QMenu;

namespace sc {

class DocumentSaver;
class SituationController;
class SituationDocument;

/// The situation's menu entries and what they do: File ▸ New situation,
/// Open situation…, Save situation (As…) with the prompt for unsaved
/// changes (saves are atomic, in the engine's situation format); the mode
/// switch; and the robot actions of the context menu (make ball carrier,
/// automatic ball carrier, delete robot). Saves go through the
/// DocumentSaver that planbases use too.
class SituationActions : public QObject
{
    Q_OBJECT
public:
    /// Asked before dropping a modified situation: Save, Discard or Cancel.
    using UnsavedPrompt = std::function<QMessageBox::StandardButton(SituationDocument *)>;
    /// Asked for a file name to save to (empty = cancelled).
    using SaveNamePrompt = std::function<QString(SituationDocument *)>;
    /// Asked for a file to open (empty = cancelled).
    using OpenNamePrompt = std::function<QString()>;

    SituationActions(SituationController *controller, QWidget *dialogParent,
                     QObject *parent = nullptr);

    QAction *newAction() const { return mNew; }
    QAction *openAction() const { return mOpen; }
    QAction *saveAction() const { return mSave; }
    QAction *saveAsAction() const { return mSaveAs; }
    /// Checkable: Situation mode on or off (Ctrl+E).
    QAction *modeAction() const { return mMode; }
    QAction *makeBallCarrierAction() const { return mMakeCarrier; }
    QAction *automaticBallCarrierAction() const { return mAutomaticCarrier; }
    QAction *deleteRobotAction() const { return mDeleteRobot; }

    void populateFileMenu(QMenu *menu) const;
    void populateSituationMenu(QMenu *menu) const;

    /// A kick-off on the current field, after asking about unsaved changes;
    /// nullptr if the coach cancelled.
    SituationDocument *newSituation();
    /// Opens @p fileName in place of the current situation; failures go to loadFailed.
    SituationDocument *open(const QString &fileName);
    bool save();
    bool saveAs(const QString &fileName = {});
    /// Asks about unsaved changes of the current situation; true when it may go.
    bool maybeDiscard();

    void setUnsavedPrompt(UnsavedPrompt prompt) { mUnsavedPrompt = std::move(prompt); }
    void setSaveNamePrompt(SaveNamePrompt prompt) { mSaveNamePrompt = std::move(prompt); }
    void setOpenNamePrompt(OpenNamePrompt prompt) { mOpenNamePrompt = std::move(prompt); }

    static QString fileFilter();

signals:
    void loadFailed(const QString &fileName, const sc::Diagnostics &diagnostics);
    void saveFailed(const QString &fileName, const QString &error);
    void message(const QString &text);
    /// Another situation, or the current one's file name or modified flag changed.
    void titleChanged();

private:
    QAction *addAction(const QString &text, const QString &objectName, const QString &tip);
    void createActions();
    void updateActions();
    void showContextMenu(const QPoint &globalPos);
    /// The name prompt, for the current situation, as DocumentSaver asks for it.
    std::function<QString()> askName() const;

    SituationController *mController;
    DocumentSaver *mSaver;
    QWidget *mDialogParent;
    UnsavedPrompt mUnsavedPrompt;
    SaveNamePrompt mSaveNamePrompt;
    OpenNamePrompt mOpenNamePrompt;
    QAction *mNew = nullptr;
    QAction *mOpen = nullptr;
    QAction *mSave = nullptr;
    QAction *mSaveAs = nullptr;
    QAction *mMode = nullptr;
    QAction *mMakeCarrier = nullptr;
    QAction *mAutomaticCarrier = nullptr;
    QAction *mDeleteRobot = nullptr;
};

} // namespace sc
