// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/live/liveactions.h"

#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/documents/situationdocument.h"
#include "ui/editor/live/livecontroller.h"
#include "ui/editor/situation/situationactions.h"
#include "ui/editor/situation/situationcontroller.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QStyle>
#include <QUndoStack>

namespace sc {

namespace {

/// The Connect… dialog: two ADDRESS:PORT fields, checked before it closes.
std::optional<LiveActions::Endpoints> askEndpoints(QWidget *parent)
{
    static LiveActions::Endpoints last = LiveActions::defaultEndpoints();
    QDialog dialog(parent);
    dialog.setWindowTitle(QObject::tr("Connect to a game"));
    auto *form = new QFormLayout(&dialog);
    auto *vision = new QLineEdit(last.vision.toString());
    auto *referee = new QLineEdit(last.referee.toString());
    form->addRow(QObject::tr("Vision (SSL_WrapperPacket):"), vision);
    form->addRow(QObject::tr("Referee (game controller):"), referee);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(buttons);
    std::optional<LiveActions::Endpoints> result;
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, [&] {
        QString error;
        const auto v = ssl::Endpoint::parse(vision->text().trimmed(), &error);
        const auto r = v ? ssl::Endpoint::parse(referee->text().trimmed(), &error) : std::nullopt;
        if (!v || !r) {
            QMessageBox::warning(&dialog, QObject::tr("Connect to a game"), error);
            return;
        }
        result = LiveActions::Endpoints{*v, *r};
        dialog.accept();
    });
    if (dialog.exec() != QDialog::Accepted)
        return std::nullopt;
    last = *result;
    return result;
}

} // namespace

LiveActions::Endpoints LiveActions::defaultEndpoints()
{
    return {{QHostAddress(QStringLiteral("224.5.23.2")), 10006},
            {QHostAddress(QStringLiteral("224.5.23.1")), 10003}};
}

LiveActions::LiveActions(LiveController *live, SituationActions *situationActions,
                         SituationController *situations, QWidget *dialogParent, QObject *parent)
    : QObject(parent), mLive(live), mSituationActions(situationActions), mSituations(situations),
      mDialogParent(dialogParent)
{
    mOpenLogPrompt = [this] {
        return QFileDialog::getOpenFileName(mDialogParent, tr("Open log"), QString(), fileFilter());
    };
    mConnectPrompt = [this] { return askEndpoints(mDialogParent); };
    createActions();
    connect(live, &LiveController::sourceChanged, this, &LiveActions::updateActions);
    connect(live, &LiveController::frameChanged, this, &LiveActions::updateActions);
    connect(live, &LiveController::playingChanged, mPlay, &QAction::setChecked);
    connect(live, &LiveController::failed, this, &LiveActions::message);
    updateActions();
}

QString LiveActions::fileFilter()
{
    return tr("SSL logs (*.log *.log.gz *.gz);;All files (*)");
}

QAction *LiveActions::addAction(const QString &text, const QString &objectName, const QString &tip,
                                const QKeySequence &key)
{
    auto *action = new QAction(text, this);
    action->setObjectName(objectName);
    action->setToolTip(tip);
    action->setStatusTip(tip);
    action->setShortcut(key);
    return action;
}

void LiveActions::createActions()
{
    QStyle *style = QApplication::style();
    mMode = addAction(tr("&Live mode"), QStringLiteral("liveModeAction"),
                      tr("Live mode (Ctrl+L): a log file or a game, frame by frame, with what "
                         "the Coach would pick"),
                      QKeySequence(Qt::CTRL | Qt::Key_L));
    mMode->setCheckable(true);
    mMode->setIconText(tr("Live mode"));
    mOpenLog = addAction(tr("Open &log\u2026"), QStringLiteral("openLogAction"),
                         tr("Open an SSL log file (SSL_LOG_FILE, also gzip) in Live mode"));
    connect(mOpenLog, &QAction::triggered, this, [this] {
        if (const QString name = mOpenLogPrompt(); !name.isEmpty())
            openLog(name);
    });
    mConnect = addAction(tr("&Connect to a game\u2026"), QStringLiteral("connectAction"),
                         tr("Listen to vision and referee (224.5.23.2:10006, 224.5.23.1:10003)"));
    connect(mConnect, &QAction::triggered, this, [this] {
        if (const auto endpoints = mConnectPrompt())
            connectLive(*endpoints);
    });
    mDisconnect = addAction(tr("&Disconnect"), QStringLiteral("disconnectAction"),
                            tr("Stop listening to the game"));
    connect(mDisconnect, &QAction::triggered, mLive, &LiveController::closeSource);
    mCopy = addAction(tr("Copy as &situation"), QStringLiteral("copyAsSituationAction"),
                      tr("Edit the frame shown as a new situation (Situation mode)"),
                      QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C));
    connect(mCopy, &QAction::triggered, this, [this] { copyAsSituation(); });

    mPlay = addAction(tr("&Play"), QStringLiteral("playAction"), tr("Play the log at real time"),
                      QKeySequence(Qt::Key_Space));
    mPlay->setCheckable(true);
    mPlay->setIcon(style->standardIcon(QStyle::SP_MediaPlay));
    connect(mPlay, &QAction::toggled, mLive, &LiveController::setPlaying);
    mStepBack = addAction(tr("Step &back"), QStringLiteral("stepBackAction"), tr("One frame back"),
                          QKeySequence(Qt::Key_Comma));
    mStepBack->setIcon(style->standardIcon(QStyle::SP_MediaSeekBackward));
    connect(mStepBack, &QAction::triggered, this, [this] { mLive->step(-1); });
    mStepForward = addAction(tr("Step &forward"), QStringLiteral("stepForwardAction"),
                             tr("One frame forward"), QKeySequence(Qt::Key_Period));
    mStepForward->setIcon(style->standardIcon(QStyle::SP_MediaSeekForward));
    connect(mStepForward, &QAction::triggered, this, [this] { mLive->step(1); });
    mPreviousEvent = addAction(tr("P&revious referee event"), QStringLiteral("previousEventAction"),
                               tr("Back to the last change of the referee command"),
                               QKeySequence(Qt::SHIFT | Qt::Key_Comma));
    mPreviousEvent->setIcon(style->standardIcon(QStyle::SP_MediaSkipBackward));
    connect(mPreviousEvent, &QAction::triggered, mLive, &LiveController::previousEvent);
    mNextEvent = addAction(tr("&Next referee event"), QStringLiteral("nextEventAction"),
                           tr("On to the next change of the referee command"),
                           QKeySequence(Qt::SHIFT | Qt::Key_Period));
    mNextEvent->setIcon(style->standardIcon(QStyle::SP_MediaSkipForward));
    connect(mNextEvent, &QAction::triggered, mLive, &LiveController::nextEvent);
    // The transport (and its keys) works in Live mode only.
    connect(mMode, &QAction::toggled, this, &LiveActions::updateActions);
}

void LiveActions::updateActions()
{
    const ssl::LogTimeline *log = mMode->isChecked() ? mLive->timeline() : nullptr;
    const int frame = mLive->currentFrame();
    const int last = log ? log->frameCount() - 1 : -1;
    mPlay->setEnabled(log && last >= 0);
    mStepBack->setEnabled(log && frame > 0);
    mStepForward->setEnabled(log && frame < last);
    mPreviousEvent->setEnabled(log && log->previousEvent(frame) >= 0);
    mNextEvent->setEnabled(log && log->nextEvent(frame) >= 0);
    mDisconnect->setEnabled(mLive->isConnected());
    mCopy->setEnabled(mMode->isChecked() && mLive->frame().has_value());
}

void LiveActions::populateFileMenu(QMenu *menu) const
{
    menu->addActions({mOpenLog, mConnect, mDisconnect});
}

void LiveActions::populateLiveMenu(QMenu *menu) const
{
    menu->addActions({mPlay, mStepBack, mStepForward, mPreviousEvent, mNextEvent});
    menu->addSeparator();
    menu->addAction(mCopy);
}

bool LiveActions::openLog(const QString &fileName)
{
    QString error;
    PlanbaseDocument *document = mSituations->manager()->currentDocument();
    // Indexing reads the whole file once (about a second for a half).
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const bool opened =
        mLive->openLog(fileName, document ? document->planbase() : Planbase{}, &error);
    QApplication::restoreOverrideCursor();
    if (!opened) {
        emit loadFailed(fileName, {Diagnostic{fileName, 1, 1, error}});
        return false;
    }
    mMode->setChecked(true); // what the log is opened for
    const ssl::LogTimeline *log = mLive->timeline();
    emit message(tr("Opened %1: %2 frames, %3 s%4")
                     .arg(QFileInfo(fileName).fileName())
                     .arg(log->frameCount())
                     .arg(log->duration(), 0, 'f', 1)
                     .arg(log->badRecords() ? tr(", %1 bad records skipped").arg(log->badRecords())
                                            : QString()));
    return true;
}

bool LiveActions::connectLive(const Endpoints &endpoints)
{
    PlanbaseDocument *document = mSituations->manager()->currentDocument();
    QString error;
    if (!mLive->connectLive(endpoints.vision, endpoints.referee,
                            document ? document->planbase() : Planbase{}, &error)) {
        emit message(error);
        return false;
    }
    mMode->setChecked(true);
    emit message(tr("Listening: %1").arg(mLive->sourceName()));
    return true;
}

SituationDocument *LiveActions::copyAsSituation()
{
    if (!mLive->frame() || !mSituationActions->maybeDiscard())
        return nullptr;
    auto *document = new SituationDocument(mLive->frame()->situation);
    // Made, not read: unsaved until the coach saves it.
    document->undoStack()->resetClean();
    mSituations->setDocument(document);
    emit message(tr("Frame at %1 s copied as a situation").arg(mLive->frame()->t, 0, 'f', 2));
    emit situationCopied(document);
    return document;
}

} // namespace sc
