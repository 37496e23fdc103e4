// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ssl/bytesource.h"
#include "ssl/logformat.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <memory>

namespace sc::ssl {

/// One record of a log file.
struct LogRecord
{
    std::int64_t timestampNs = 0; ///< receive time, ns since the Unix epoch
    std::int32_t type = 0;        ///< a LogMessageType, or any other number
    std::int64_t offset = 0;      ///< of the record header in the (uncompressed) file
    /// The raw message; empty for the index record, whose offsets are
    /// checked but never loaded.
    QByteArray payload;
};

/// Reads an `SSL_LOG_FILE` (plain, or gzip when the name ends in "gz")
/// record by record, holding one record in memory at a time.
///
/// A record whose size is negative, runs past the end of the file or is
/// larger than any datagram (a 2 GB size field) is bad: it is counted,
/// described in problems() and its bytes are skipped; when the reader
/// cannot know where the next record starts (a negative size, a size past
/// the end, a truncated header) the file ends there. Nothing in a file
/// makes the reader allocate more than logformat::kMaxPayload bytes.
class LogReader
{
public:
    /// Opens @p path and checks the header. On failure returns false and
    /// sets @p error to a sentence (the caller prefixes `FILE:1:1: error: `).
    bool open(const QString &path, QString *error);
    /// The same over any source (bytes in memory for the fuzz target).
    bool open(std::unique_ptr<ByteSource> source, QString *error);

    /// The next good record; false at the end of the file.
    bool next(LogRecord &record);
    /// Moves forward to @p offset (a record header's LogRecord::offset seen
    /// in an earlier reading of the same file), without reading the records
    /// between: a seek in a plain file, decompressing in a gzip one. False
    /// when @p offset is behind the reader or past the end.
    bool skipTo(std::int64_t offset);

    std::int64_t records() const { return mRecords; } ///< headers read, good or bad
    std::int64_t bad() const { return mBad; }
    /// One line per bad record ("offset N: ..."), the first kMaxProblems of them.
    const QStringList &problems() const { return mProblems; }
    /// Whether the file ends with a well-formed index, and its entry count.
    bool isIndexed() const { return mIndexEntries >= 0; }
    std::int64_t indexEntries() const { return mIndexEntries; }

    static constexpr int kMaxProblems = 20;

private:
    void problem(std::int64_t offset, const QString &text);
    bool readIndex(std::int64_t offset, std::int32_t size);

    std::unique_ptr<ByteSource> mSource;
    std::int64_t mRecords = 0;
    std::int64_t mBad = 0;
    std::int64_t mIndexEntries = -1;
    QStringList mProblems;
    bool mEnded = false;
};

} // namespace sc::ssl
