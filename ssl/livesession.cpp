// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/livesession.h"

namespace sc::ssl {

std::optional<Endpoint> Endpoint::parse(const QString &text, QString *error)
{
    const qsizetype colon = text.lastIndexOf(u':');
    bool ok = false;
    const uint port = colon > 0 ? text.mid(colon + 1).toUInt(&ok) : 0;
    Endpoint e{QHostAddress(text.left(colon)), quint16(port)};
    if (!ok || port == 0 || port > 65535 || e.address.isNull()) {
        *error = QStringLiteral("'%1' is not ADDRESS:PORT (e.g. 224.5.23.2:10006)").arg(text);
        return std::nullopt;
    }
    return e;
}

LiveSession::LiveSession(Coach &coach, TeamColor ours, LiveCoachOptions options)
    : mPump(ours, &coach, options)
{
    connect(&mVision, &QUdpSocket::readyRead, this, &LiveSession::readVision);
    connect(&mReferee, &QUdpSocket::readyRead, this, &LiveSession::readReferee);
    connect(&mTracker, &QUdpSocket::readyRead, this, &LiveSession::readTracker);
}

bool LiveSession::bind(QUdpSocket &socket, const Endpoint &at, QString *error)
{
    const bool multicast = at.address.isMulticast();
    const QHostAddress local = multicast ? QHostAddress(QHostAddress::AnyIPv4) : at.address;
    if (!socket.bind(local, at.port, QUdpSocket::ShareAddress | QUdpSocket::ReuseAddressHint) ||
        (multicast && !socket.joinMulticastGroup(at.address))) {
        *error = QStringLiteral("cannot listen on %1: %2").arg(at.toString(), socket.errorString());
        return false;
    }
    return true;
}

bool LiveSession::listen(const Endpoint &vision, const Endpoint &referee, QString *error,
                         std::optional<Endpoint> tracker)
{
    if (!bind(mVision, vision, error) || !bind(mReferee, referee, error) ||
        (tracker && !bind(mTracker, *tracker, error)))
        return false;
    mPump.world().useTracker(tracker.has_value());
    mClock.start();
    return true;
}

void LiveSession::readVision()
{
    readFrames(mVision, false);
}

void LiveSession::readTracker()
{
    readFrames(mTracker, true);
}

void LiveSession::readFrames(QUdpSocket &socket, bool tracker)
{
    while (socket.hasPendingDatagrams()) {
        const qint64 size = socket.pendingDatagramSize();
        mDatagram.resize(size < 0 ? 0 : size);
        if (socket.readDatagram(mDatagram.data(), mDatagram.size()) < 0)
            continue;
        const double t = double(mClock.nsecsElapsed()) * 1e-9;
        const FramePump::Fed in =
            tracker ? mPump.tracker(mDatagram, t) : mPump.vision(mDatagram, t);
        warn();
        if (in == FramePump::Fed::Bad) {
            ++mCounts.bad;
            continue;
        }
        ++mCounts.visionFrames;
        if (in != FramePump::Fed::Frame)
            continue;
        ++mCounts.mergedFrames;
        if (onFrame)
            onFrame(mPump.frame());
    }
}

void LiveSession::readReferee()
{
    while (mReferee.hasPendingDatagrams()) {
        const qint64 size = mReferee.pendingDatagramSize();
        mDatagram.resize(size < 0 ? 0 : size);
        if (mReferee.readDatagram(mDatagram.data(), mDatagram.size()) < 0)
            continue;
        if (mPump.referee(mDatagram) == FramePump::Fed::Bad)
            ++mCounts.bad;
        else
            ++mCounts.referee;
        warn();
    }
}

void LiveSession::warn()
{
    if (!onWarning)
        return;
    for (const QString &w : mPump.world().takeWarnings())
        onWarning(w);
}

} // namespace sc::ssl
