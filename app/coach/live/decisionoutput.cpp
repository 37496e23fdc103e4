// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/live/decisionoutput.h"

#include <QTcpSocket>

#include <algorithm>

namespace sc::cli {

std::optional<DecisionTarget> DecisionTarget::parse(const QString &text, QString *error)
{
    DecisionTarget t;
    if (text == u"-")
        return t;
    QString rest = text;
    t.kind = Kind::Udp;
    if (text.startsWith(u"tcp:")) {
        t.kind = Kind::Tcp;
        rest = text.mid(4);
    } else if (text.startsWith(u"udp:")) {
        rest = text.mid(4);
    }
    const auto at = ssl::Endpoint::parse(rest, error);
    if (!at) {
        *error = QStringLiteral("--decisions takes -, ADDR:PORT, udp:ADDR:PORT or tcp:ADDR:PORT, "
                                "not '%1'")
                     .arg(text);
        return std::nullopt;
    }
    t.at = *at;
    return t;
}

QString DecisionTarget::toString() const
{
    switch (kind) {
    case Kind::Stdout:
        return QStringLiteral("stdout");
    case Kind::Udp:
        return QStringLiteral("udp ") + at.toString();
    case Kind::Tcp:
        return QStringLiteral("tcp ") + at.toString();
    }
    return {};
}

DecisionOutput::DecisionOutput(DecisionTarget target, QTextStream &out, QTextStream &err,
                               int maxClients)
    : mTarget(std::move(target)), mOut(out), mErr(err), mMaxClients(maxClients)
{
    connect(&mServer, &QTcpServer::newConnection, this, &DecisionOutput::accept);
}

DecisionOutput::~DecisionOutput()
{
    // The server deletes the clients' sockets after mClients is gone, and a
    // socket says it disconnected as it goes: nobody may listen then.
    for (QTcpSocket *client : mClients)
        disconnect(client, nullptr, this, nullptr);
}

bool DecisionOutput::open(QString *error)
{
    if (mTarget.kind != DecisionTarget::Kind::Tcp)
        return true;
    if (!mServer.listen(mTarget.at.address, mTarget.at.port)) {
        *error = QStringLiteral("cannot listen for decision clients on %1: %2")
                     .arg(mTarget.at.toString(), mServer.errorString());
        return false;
    }
    return true;
}

void DecisionOutput::accept()
{
    while (QTcpSocket *client = mServer.nextPendingConnection()) {
        if (qsizetype(mClients.size()) >= mMaxClients) {
            // Closed now, its descriptor freed now: not left for the server to reap.
            ++mRefused;
            client->abort();
            delete client;
            continue;
        }
        mClients.push_back(client);
        // What a client sends is not read: drop it instead of buffering it.
        connect(client, &QTcpSocket::readyRead, client, [client] { client->readAll(); });
        connect(client, &QTcpSocket::disconnected, this, [this, client] {
            mClients.erase(std::remove(mClients.begin(), mClients.end(), client), mClients.end());
            client->deleteLater();
        });
        if (!mLastLine.isEmpty())
            toClient(client, mLastLine);
    }
}

void DecisionOutput::toClient(QTcpSocket *client, const QByteArray &bytes)
{
    if (client->bytesToWrite() + bytes.size() > kMaxBacklog) {
        mErr << "coach live: dropping decision client " << client->peerAddress().toString() << ':'
             << client->peerPort() << ": it is " << client->bytesToWrite() << " bytes behind\n";
        mErr.flush();
        ++mDropped;
        client->abort(); // emits disconnected, which forgets it
        return;
    }
    client->write(bytes);
}

void DecisionOutput::send(QStringView lines)
{
    if (lines.isEmpty())
        return;
    if (mTarget.kind == DecisionTarget::Kind::Stdout) {
        mOut << lines;
        mOut.flush();
        return;
    }
    if (mTarget.kind == DecisionTarget::Kind::Udp) {
        for (const QStringView line : lines.split(u'\n', Qt::SkipEmptyParts))
            mUdp.writeDatagram(line.toUtf8(), mTarget.at.address, mTarget.at.port);
        return;
    }
    // Encoded once, one write per client for all the lines (each ends in '\n').
    const QByteArray bytes = lines.toUtf8();
    mLastLine = bytes.mid(bytes.lastIndexOf('\n', bytes.size() - 2) + 1);
    const std::vector<QTcpSocket *> clients = mClients; // toClient may drop one
    for (QTcpSocket *client : clients)
        toClient(client, bytes);
}

} // namespace sc::cli
