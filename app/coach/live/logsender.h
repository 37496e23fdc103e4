// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ssl/livesession.h"

#include <QString>

#include <cstdint>
#include <limits>
#include <utility>

namespace sc::cli {

/// Where and how fast `coach replay LOG --send` plays a log.
struct LogSendOptions
{
    ssl::Endpoint vision;  ///< vision records (types 2 and 4) go here
    ssl::Endpoint referee; ///< referee records (type 3) go here
    double speed = 1;      ///< times real time, > 0
    /// Seconds since the log's first record, as `coach replay --from/--to`.
    double from = 0;
    double to = std::numeric_limits<double>::infinity();
};

/// What was sent.
struct LogSendCounts
{
    std::int64_t vision = 0;
    std::int64_t referee = 0;
    std::int64_t skipped =
        0;                ///< other records (tracker, index, unknown) and those outside the window
    std::int64_t bad = 0; ///< records the reader could not read (LogReader::bad())
    double seconds = 0;   ///< wall-clock time from the first datagram to the last
};

/// Sends the vision and referee records of an SSL log as UDP datagrams, one
/// record a datagram, at the times they were received scaled by 1/speed:
/// what a vision system and a referee would have sent, for `coach live` or
/// a team's own software (docs/ssl.md, "Playing a log into a live setup").
/// The record at t seconds (since the log's first record) goes out at
/// (t - from) / speed after the first one sent. Blocks until the last.
class LogSender
{
public:
    explicit LogSender(LogSendOptions options) : mOptions(std::move(options)) {}

    /// Sends @p log; false, with @p error (a sentence for `LOG:1:1: error: `),
    /// when it cannot be opened or a datagram cannot be sent.
    bool send(const QString &log, QString *error);

    const LogSendCounts &counts() const { return mCounts; }

private:
    LogSendOptions mOptions;
    LogSendCounts mCounts;
};

} // namespace sc::cli
