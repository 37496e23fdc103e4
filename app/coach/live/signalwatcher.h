// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

class QSocketNotifier;

namespace sc::cli {

/// Turns SIGTERM and SIGINT into a Qt signal on the event loop, so that a
/// killed `coach live` still finishes its saves and says what it did. The
/// handler only writes the signal's number to a socket pair (a self-pipe);
/// a QSocketNotifier reads it on the event loop. One watcher per process.
class SignalWatcher : public QObject
{
    Q_OBJECT
public:
    explicit SignalWatcher(QObject *parent = nullptr);
    ~SignalWatcher() override;

    /// False when the socket pair or the handlers could not be set up.
    bool isActive() const { return mNotifier != nullptr; }
    /// "SIGTERM" or "SIGINT".
    static QString name(int signal);

signals:
    void received(int signal);

private:
    void readSignal();

    QSocketNotifier *mNotifier = nullptr;
    bool mOwner = false; ///< this one made the socket pair
};

} // namespace sc::cli
