// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/situation/situationactions.h"

#include "ui/editor/documents/document.h"
#include "ui/editor/documents/situationcommands.h"
#include "ui/editor/documents/situationdocument.h"
#include "ui/editor/situation/situationcontroller.h"
#include "ui/editor/tools/situationtool.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>

namespace sc {

SituationActions::SituationActions(SituationController *controller, QWidget *dialogParent,
                                   QObject *parent)
    : QObject(parent), mController(controller), mSaver(new DocumentSaver(this)),
      mDialogParent(dialogParent)
{
    connect(mSaver, &DocumentSaver::saveFailed, this, &SituationActions::saveFailed);
    connect(mSaver, &DocumentSaver::message, this, &SituationActions::message);
    mUnsavedPrompt = [this](SituationDocument *document) {
        return QMessageBox::question(
            mDialogParent, tr("Unsaved changes"),
            tr("The situation \u201c%1\u201d has changes that are not saved. Save them?")
                .arg(document->displayName()),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    };
    mSaveNamePrompt = [this](SituationDocument *document) {
        return QFileDialog::getSaveFileName(mDialogParent, tr("Save situation"),
                                            document->suggestedFileName(), fileFilter());
    };
    mOpenNamePrompt = [this] {
        return QFileDialog::getOpenFileName(mDialogParent, tr("Open situation"), QString(),
                                            fileFilter());
    };
    createActions();
    connect(controller, &SituationController::documentChanged, this,
            [this](SituationDocument *document) {
                if (document) {
                    connect(document, &SituationDocument::modifiedChanged, this,
                            &SituationActions::titleChanged);
                    connect(document, &SituationDocument::fileNameChanged, this,
                            &SituationActions::titleChanged);
                }
                updateActions();
                emit titleChanged();
            });
    connect(controller, &SituationController::situationChanged, this,
            &SituationActions::updateActions);
    connect(controller->tool(), &SituationTool::targetChanged, this,
            &SituationActions::updateActions);
    connect(controller->tool(), &SituationTool::contextMenuRequested, this,
            &SituationActions::showContextMenu);
    updateActions();
}

QString SituationActions::fileFilter()
{
    return tr("Situations (*.situation.xml);;XML files (*.xml);;All files (*)");
}

QAction *SituationActions::addAction(const QString &text, const QString &objectName,
                                     const QString &tip)
{
    auto *action = new QAction(text, this);
    action->setObjectName(objectName);
    action->setToolTip(tip);
    action->setStatusTip(tip);
    return action;
}

void SituationActions::createActions()
{
    mNew = addAction(tr("New si&tuation"), QStringLiteral("newSituationAction"),
                     tr("Start a kick-off situation to try the plans in"));
    connect(mNew, &QAction::triggered, this, [this] { newSituation(); });
    mOpen = addAction(tr("Open s&ituation\u2026"), QStringLiteral("openSituationAction"),
                      tr("Open a situation file (*.situation.xml)"));
    connect(mOpen, &QAction::triggered, this, [this] {
        if (const QString name = mOpenNamePrompt(); !name.isEmpty())
            open(name);
    });
    mSave = addAction(tr("Save situa&tion"), QStringLiteral("saveSituationAction"),
                      tr("Save the current situation"));
    connect(mSave, &QAction::triggered, this, [this] { save(); });
    mSaveAs = addAction(tr("Save situation as\u2026"), QStringLiteral("saveSituationAsAction"),
                        tr("Save the current situation under another name"));
    connect(mSaveAs, &QAction::triggered, this, [this] { saveAs(); });

    mMode = addAction(tr("&Situation mode"), QStringLiteral("situationModeAction"),
                      tr("Situation mode (Ctrl+E): place robots and the ball to try the plans "
                         "in; off: edit plans"));
    mMode->setCheckable(true);
    mMode->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    mMode->setIconText(tr("Situation mode"));

    mMakeCarrier = addAction(tr("Make &ball carrier"), QStringLiteral("makeBallCarrierAction"),
                             tr("This robot holds the ball, wherever the ball is"));
    connect(mMakeCarrier, &QAction::triggered, this, [this] {
        const auto robot = mController->tool()->target();
        if (robot && robot->team == Team::Own && mController->document())
            mController->push(new SetBallCarrier(mController->document(), robot->id));
    });
    mAutomaticCarrier =
        addAction(tr("&Automatic ball carrier"), QStringLiteral("automaticBallCarrierAction"),
                  tr("The ball carrier is the own robot nearest the ball, within 200 mm"));
    connect(mAutomaticCarrier, &QAction::triggered, this, [this] {
        if (mController->document())
            mController->push(new SetBallCarrier(mController->document(), std::nullopt));
    });
    mDeleteRobot = addAction(tr("&Delete robot"), QStringLiteral("deleteRobotAction"),
                             tr("Remove the robot from the situation (Delete on the field)"));
    connect(mDeleteRobot, &QAction::triggered, this, [this] {
        if (const auto robot = mController->tool()->target())
            mController->tool()->deleteRobot(*robot);
    });
}

void SituationActions::updateActions()
{
    SituationDocument *document = mController->document();
    const auto robot = mController->tool()->target();
    mSave->setEnabled(document);
    mSaveAs->setEnabled(document);
    mMakeCarrier->setEnabled(document && robot && robot->team == Team::Own &&
                             document->situation().ballCarrierId != robot->id);
    mAutomaticCarrier->setEnabled(document && document->situation().ballCarrierId);
    mDeleteRobot->setEnabled(document && robot);
    // The menu names the robot it acts on.
    const bool own = robot && robot->team == Team::Own;
    mMakeCarrier->setText(own ? tr("Make robot %1 &ball carrier").arg(robot->id)
                              : tr("Make &ball carrier"));
    mDeleteRobot->setText(!robot ? tr("&Delete robot")
                          : own  ? tr("&Delete robot %1").arg(robot->id)
                                 : tr("&Delete opponent %1").arg(robot->id));
}

void SituationActions::populateFileMenu(QMenu *menu) const
{
    menu->addActions({mNew, mOpen, mSave, mSaveAs});
}

void SituationActions::populateSituationMenu(QMenu *menu) const
{
    menu->addActions({mMakeCarrier, mAutomaticCarrier, mDeleteRobot});
}

void SituationActions::showContextMenu(const QPoint &globalPos)
{
    updateActions();
    QMenu menu(mDialogParent);
    populateSituationMenu(&menu);
    menu.exec(globalPos);
}

bool SituationActions::maybeDiscard()
{
    SituationDocument *document = mController->document();
    if (!document || !document->isModified())
        return true;
    return mSaver->settleUnsaved(document, mUnsavedPrompt(document), askName());
}

SituationDocument *SituationActions::newSituation()
{
    if (!maybeDiscard())
        return nullptr;
    const Field field = mController->field();
    Situation situation = SituationDocument::kickOff(field);
    if (!(field == Field{}))
        situation.field = field;
    auto *document = new SituationDocument(std::move(situation));
    mController->setDocument(document);
    return document;
}

SituationDocument *SituationActions::open(const QString &fileName)
{
    if (!maybeDiscard())
        return nullptr;
    Diagnostics diagnostics;
    std::unique_ptr<SituationDocument> document = SituationDocument::load(fileName, &diagnostics);
    if (!document) {
        emit loadFailed(fileName, diagnostics);
        return nullptr;
    }
    SituationDocument *opened = document.release();
    mController->setDocument(opened);
    emit message(tr("Opened %1").arg(QFileInfo(fileName).fileName()));
    return opened;
}

std::function<QString()> SituationActions::askName() const
{
    return [this] { return mSaveNamePrompt(mController->document()); };
}

bool SituationActions::save()
{
    return mSaver->save(mController->document(), askName());
}

bool SituationActions::saveAs(const QString &fileName)
{
    return mSaver->saveAs(mController->document(), fileName, askName());
}

} // namespace sc
