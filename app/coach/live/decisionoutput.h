// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ssl/livesession.h"

#include <QObject>
#include <QTcpServer>
#include <QTextStream>
#include <QUdpSocket>

#include <optional>
#include <vector>

namespace sc::cli {

/// Where `coach live` sends its decision lines (--decisions).
struct DecisionTarget
{
    enum class Kind
    {
        Stdout, ///< "-"
        Udp,    ///< "ADDR:PORT" or "udp:ADDR:PORT": one datagram per line
        Tcp     ///< "tcp:ADDR:PORT": a stream to every client that connects
    };
    Kind kind = Kind::Stdout;
    ssl::Endpoint at;

    /// Nullopt, with @p error set, for anything else.
    static std::optional<DecisionTarget> parse(const QString &text, QString *error);
    QString toString() const;
};

/// Sends newline-terminated decision lines to a DecisionTarget. On TCP it
/// listens: a client that connects gets the latest line at once (so it
/// knows the current decision without waiting for a change), then every
/// line. A client that reads slower than the Coach writes is dropped once
/// kMaxBacklog bytes wait for it, so it cannot make the Coach's memory grow.
/// At most maxClients are served at once: one more is closed as soon as it
/// is accepted and counted (refused()), so clients can neither take every
/// file descriptor (the memory files need some) nor the Coach's time.
class DecisionOutput : public QObject
{
    Q_OBJECT
public:
    static constexpr qint64 kMaxBacklog = 1 << 20;
    static constexpr int kDefaultMaxClients = 32;

    DecisionOutput(DecisionTarget target, QTextStream &out, QTextStream &err,
                   int maxClients = kDefaultMaxClients);
    ~DecisionOutput() override;

    /// Binds the TCP listener; false with @p error when it cannot.
    bool open(QString *error);

    /// Sends @p lines (complete lines, each ending in '\n').
    void send(QStringView lines);

    qsizetype clients() const { return qsizetype(mClients.size()); }
    /// Clients closed at once because maxClients were connected.
    qint64 refused() const { return mRefused; }
    /// Clients dropped because they fell kMaxBacklog behind.
    qint64 dropped() const { return mDropped; }

private:
    void accept();
    void toClient(QTcpSocket *client, const QByteArray &bytes);

    DecisionTarget mTarget;
    QTextStream &mOut;
    QTextStream &mErr;
    QUdpSocket mUdp;
    QTcpServer mServer;
    std::vector<QTcpSocket *> mClients;
    QByteArray mLastLine;
    int mMaxClients;
    qint64 mRefused = 0;
    qint64 mDropped = 0;
};

} // namespace sc::cli
