// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ssl/logformat.h"

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

namespace sc::ssl {

/// Writes an `SSL_LOG_FILE` (gzip-compressed when the name ends in "gz"),
/// for the synthetic logs of the tests and benchmarks.
class LogWriter
{
public:
    LogWriter();
    ~LogWriter();
    LogWriter(const LogWriter &) = delete;
    LogWriter &operator=(const LogWriter &) = delete;

    /// Creates @p path and writes the header (@p version, normally 1).
    bool open(const QString &path, std::int32_t version = logformat::kVersion);
    void write(std::int64_t timestampNs, std::int32_t type, QByteArrayView payload);
    /// Appends the index record (uncompressed files only), as ssl-log-indexer does.
    void writeIndex();
    /// Raw bytes, for tests that make broken files.
    void writeRaw(QByteArrayView bytes);
    /// Flushes and closes; false when anything could not be written.
    bool close();

    /// The header and a record header, big-endian.
    static QByteArray header(std::int32_t version = logformat::kVersion);
    static QByteArray recordHeader(std::int64_t timestampNs, std::int32_t type, std::int32_t size);

private:
    struct Sink;
    std::unique_ptr<Sink> mSink;
    std::vector<std::int64_t> mOffsets;
    std::int64_t mPosition = 0;
};

} // namespace sc::ssl
