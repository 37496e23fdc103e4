// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/live/logsender.h"

#include "ssl/logreader.h"

#include <QElapsedTimer>
#include <QUdpSocket>
#include <QVariant>

#include <chrono>
#include <optional>
#include <thread>

namespace sc::cli {

bool LogSender::send(const QString &log, QString *error)
{
    ssl::LogReader reader;
    if (!reader.open(log, error))
        return false;
    QUdpSocket socket;
    // A multicast group on this host (224.5.23.x, as ssl-vision sends) must
    // reach a `coach live` listening here too.
    socket.setSocketOption(QAbstractSocket::MulticastLoopbackOption, QVariant(1));
    QElapsedTimer clock;
    std::optional<std::int64_t> first;
    ssl::LogRecord r;
    while (reader.next(r)) {
        if (!first)
            first = r.timestampNs;
        const double t = double(r.timestampNs - *first) * 1e-9;
        const auto type = ssl::LogMessageType(r.type);
        const bool vision =
            type == ssl::LogMessageType::Vision2010 || type == ssl::LogMessageType::Vision2014;
        const bool referee = type == ssl::LogMessageType::Referee2013;
        if ((!vision && !referee) || t < mOptions.from || t > mOptions.to) {
            ++mCounts.skipped;
            continue;
        }
        if (!clock.isValid())
            clock.start();
        // Due times from the log, not from the previous datagram: a late
        // datagram does not delay the ones after it.
        const auto due =
            std::chrono::nanoseconds(qint64((t - mOptions.from) / mOptions.speed * 1e9));
        const auto wait = due - std::chrono::nanoseconds(clock.nsecsElapsed());
        if (wait.count() > 0)
            std::this_thread::sleep_for(wait);
        const ssl::Endpoint &to = vision ? mOptions.vision : mOptions.referee;
        // Nobody listening yet is no error: UDP, as a vision system sends.
        if (socket.writeDatagram(r.payload, to.address, to.port) != r.payload.size() &&
            socket.error() != QAbstractSocket::ConnectionRefusedError) {
            *error =
                QStringLiteral("cannot send to %1: %2").arg(to.toString(), socket.errorString());
            return false;
        }
        ++(vision ? mCounts.vision : mCounts.referee);
    }
    mCounts.bad = reader.bad();
    mCounts.seconds = clock.isValid() ? double(clock.nsecsElapsed()) * 1e-9 : 0;
    return true;
}

} // namespace sc::cli
