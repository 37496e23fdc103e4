// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/diagnostic.h"
#include "ssl/livesession.h"

#include <QKeySequence>
#include <QObject>

#include <functional>
#include <optional>

class QAction;
class QMenu;
class QWidget;

namespace sc {

class LiveController;
class SituationActions;
class SituationController;
class SituationDocument;

/// Live mode's menu entries and what they do: the mode switch, File ▸
/// Open log… and Connect… / Disconnect, the timeline's transport (play,
/// step, referee events) and "Copy as situation".
class LiveActions : public QObject
{
    Q_OBJECT
public:
    /// Where to listen: vision and referee.
    struct Endpoints
    {
        ssl::Endpoint vision;
        ssl::Endpoint referee;
    };
    /// Asked for a log file to open (empty = cancelled).
    using OpenLogPrompt = std::function<QString()>;
    /// Asked for the addresses to listen on (nullopt = cancelled).
    using ConnectPrompt = std::function<std::optional<Endpoints>()>;

    /// The league's defaults: vision 224.5.23.2:10006, referee 224.5.23.1:10003.
    static Endpoints defaultEndpoints();

    LiveActions(LiveController *live, SituationActions *situationActions,
                SituationController *situations, QWidget *dialogParent, QObject *parent = nullptr);

    /// Checkable: Live mode on or off (Ctrl+L).
    QAction *modeAction() const { return mMode; }
    QAction *openLogAction() const { return mOpenLog; }
    QAction *connectAction() const { return mConnect; }
    QAction *disconnectAction() const { return mDisconnect; }
    QAction *copyAsSituationAction() const { return mCopy; }
    /// Checkable: playing at real time.
    QAction *playAction() const { return mPlay; }
    QAction *stepBackAction() const { return mStepBack; }
    QAction *stepForwardAction() const { return mStepForward; }
    QAction *previousEventAction() const { return mPreviousEvent; }
    QAction *nextEventAction() const { return mNextEvent; }

    void populateFileMenu(QMenu *menu) const;
    /// The transport and the copy, for the Live menu.
    void populateLiveMenu(QMenu *menu) const;

    /// Opens @p fileName in Live mode's timeline and turns Live mode on;
    /// failures go to loadFailed.
    bool openLog(const QString &fileName);
    /// Listens with the current planbase's Coach and turns Live mode on;
    /// failures go to message.
    bool connectLive(const Endpoints &endpoints);
    /// The frame shown as a new situation, after asking about unsaved
    /// changes of the one being edited; it is unsaved. Null when there is
    /// no frame or the coach cancelled.
    SituationDocument *copyAsSituation();

    void setOpenLogPrompt(OpenLogPrompt prompt) { mOpenLogPrompt = std::move(prompt); }
    void setConnectPrompt(ConnectPrompt prompt) { mConnectPrompt = std::move(prompt); }

    static QString fileFilter();

signals:
    void loadFailed(const QString &fileName, const sc::Diagnostics &diagnostics);
    void message(const QString &text);
    /// A situation was made of the frame: Situation mode should show it.
    void situationCopied(sc::SituationDocument *document);

private:
    QAction *addAction(const QString &text, const QString &objectName, const QString &tip,
                       const QKeySequence &key = {});
    void createActions();
    void updateActions();

    LiveController *mLive;
    SituationActions *mSituationActions;
    SituationController *mSituations;
    QWidget *mDialogParent;
    OpenLogPrompt mOpenLogPrompt;
    ConnectPrompt mConnectPrompt;
    QAction *mMode = nullptr;
    QAction *mOpenLog = nullptr;
    QAction *mConnect = nullptr;
    QAction *mDisconnect = nullptr;
    QAction *mCopy = nullptr;
    QAction *mPlay = nullptr;
    QAction *mStepBack = nullptr;
    QAction *mStepForward = nullptr;
    QAction *mPreviousEvent = nullptr;
    QAction *mNextEvent = nullptr;
};

} // namespace sc
