// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ssl/framepump.h"
#include "ssl/replay.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QObject>
#include <QUdpSocket>

#include <functional>
#include <optional>

namespace sc::ssl {

/// An address and a port, "224.5.23.2:10006" or "127.0.0.1:10006".
struct Endpoint
{
    QHostAddress address;
    quint16 port = 0;

    /// Nullopt, with @p error set, for anything else.
    static std::optional<Endpoint> parse(const QString &text, QString *error);
    QString toString() const { return QStringLiteral("%1:%2").arg(address.toString()).arg(port); }
};

/// The live Coach in a game: vision and referee datagrams (one message per
/// datagram, multicast groups joined, unicast addresses bound) through the
/// FramePump, on the Qt event loop of the calling thread. Bad datagrams
/// are counted and dropped.
class LiveSession : public QObject
{
    Q_OBJECT
public:
    LiveSession(Coach &coach, TeamColor ours, LiveCoachOptions options = {});

    /// Binds the sockets; false with @p error when one cannot be bound.
    /// With @p tracker, the frames come from the tracker's
    /// `TrackerWrapperPacket`s there and vision gives the geometry only.
    bool listen(const Endpoint &vision, const Endpoint &referee, QString *error,
                std::optional<Endpoint> tracker = {});

    /// Called for every merged frame, t in seconds since listen().
    std::function<void(const Frame &)> onFrame;

    /// Called with each one-time warning of the world model (WorldModel::takeWarnings()).
    std::function<void(const QString &)> onWarning;

    /// Datagrams by kind: visionFrames (tracker datagrams included), referee
    /// and bad (records unused).
    const ReplayCounts &counts() const { return mCounts; }
    const LiveCoach &liveCoach() const { return *mPump.liveCoach(); }
    const WorldModel &world() const { return mPump.world(); }
    /// The field until a geometry packet says otherwise (WorldModel::setField()).
    void setField(const Field &field) { mPump.world().setField(field); }
    /// Raw vision through the VisionFilter (VisionMerger::setFiltering()).
    void setFiltering(bool on) { mPump.world().vision().setFiltering(on); }

private:
    bool bind(QUdpSocket &socket, const Endpoint &at, QString *error);
    void readVision();
    void readReferee();
    void readTracker();
    void readFrames(QUdpSocket &socket, bool tracker);
    void warn();

    FramePump mPump;
    ReplayCounts mCounts;
    QUdpSocket mVision;
    QUdpSocket mReferee;
    QUdpSocket mTracker;
    QElapsedTimer mClock;
    QByteArray mDatagram;
};

} // namespace sc::ssl
