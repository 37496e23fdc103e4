// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/logreader.h"

#include <QtEndian>

namespace sc::ssl {

namespace {

std::int64_t bigEndian64(const char *p)
{
    return qFromBigEndian<qint64>(p);
}
std::int32_t bigEndian32(const char *p)
{
    return qFromBigEndian<qint32>(p);
}

} // namespace

bool LogReader::open(const QString &path, QString *error)
{
    std::unique_ptr<ByteSource> source = ByteSource::open(path, error);
    return source && open(std::move(source), error);
}

bool LogReader::open(std::unique_ptr<ByteSource> source, QString *error)
{
    mSource = std::move(source);
    char header[logformat::kHeaderSize];
    const std::int64_t n = mSource->read(header, sizeof header);
    if (n < std::int64_t(logformat::kMagic.size()) ||
        QByteArrayView(header, logformat::kMagic.size()) != logformat::kMagic) {
        *error = mSource->error().isEmpty()
                     ? QStringLiteral("not an SSL log file (no SSL_LOG_FILE header)")
                     : QStringLiteral("cannot read the file: %1").arg(mSource->error());
        return false;
    }
    if (n < logformat::kHeaderSize) {
        *error = QStringLiteral("the header ends before its version");
        return false;
    }
    const std::int32_t version = bigEndian32(header + logformat::kMagic.size());
    if (version != logformat::kVersion) {
        *error = QStringLiteral("unsupported SSL log file version %1 (only %2 is known)")
                     .arg(version)
                     .arg(logformat::kVersion);
        return false;
    }
    return true;
}

void LogReader::problem(std::int64_t offset, const QString &text)
{
    ++mBad;
    if (mProblems.size() < kMaxProblems)
        mProblems.append(QStringLiteral("offset %1: %2").arg(offset).arg(text));
}

bool LogReader::next(LogRecord &record)
{
    while (!mEnded) {
        const std::int64_t offset = mSource->position();
        char head[logformat::kRecordHeaderSize];
        const std::int64_t n = mSource->read(head, sizeof head);
        if (n == 0 && mSource->error().isEmpty()) {
            mEnded = true;
            break;
        }
        ++mRecords;
        if (n < std::int64_t(sizeof head)) {
            problem(offset, mSource->error().isEmpty()
                                ? QStringLiteral("truncated record header")
                                : QStringLiteral("unreadable: %1").arg(mSource->error()));
            mEnded = true;
            break;
        }
        const std::int64_t timestamp = bigEndian64(head);
        const std::int32_t type = bigEndian32(head + 8);
        const std::int32_t size = bigEndian32(head + 12);
        const std::int64_t left = mSource->remaining();
        if (size < 0 || (left >= 0 && size > left)) {
            problem(offset, size < 0 ? QStringLiteral("negative record size %1").arg(size)
                                     : QStringLiteral("record size %1 beyond the end of the "
                                                      "file (%2 bytes left)")
                                           .arg(size)
                                           .arg(left));
            mEnded = true;
            break;
        }
        if (type == int(LogMessageType::Index2021) && size <= logformat::kMaxIndexPayload) {
            if (!readIndex(offset, size))
                continue;
            record = {timestamp, type, offset, {}};
            return true;
        }
        if (size > logformat::kMaxPayload) {
            // Never loaded: skipped (a compressed file's size is unknown).
            const bool whole = mSource->skip(size) == size;
            problem(offset,
                    QStringLiteral("record size %1 larger than any datagram%2")
                        .arg(size)
                        .arg(whole ? QString() : QStringLiteral("; the file ends inside it")));
            mEnded = !whole;
            continue;
        }
        record.payload.resize(size);
        if (mSource->read(record.payload.data(), size) < size) {
            problem(offset, QStringLiteral("the file ends inside the record"));
            mEnded = true;
            break;
        }
        record.timestampNs = timestamp;
        record.type = type;
        record.offset = offset;
        return true;
    }
    return false;
}

bool LogReader::skipTo(std::int64_t offset)
{
    const std::int64_t gap = offset - mSource->position();
    return !mEnded && gap >= 0 && mSource->skip(gap) == gap;
}

bool LogReader::readIndex(std::int64_t offset, std::int32_t size)
{
    // Offsets (int64 each), then int64 seek-back = 16 + size, then "INDEXED".
    const int trailer = 8 + int(logformat::kIndexedMarker.size());
    const std::int32_t entriesBytes = size - trailer;
    if (entriesBytes < 0 || entriesBytes % 8 != 0) {
        problem(offset, QStringLiteral("malformed index record"));
        mSource->skip(size);
        return false;
    }
    if (mSource->skip(entriesBytes) < entriesBytes) {
        problem(offset, QStringLiteral("the file ends inside the record"));
        mEnded = true;
        return false;
    }
    char tail[32];
    if (mSource->read(tail, trailer) < trailer ||
        bigEndian64(tail) != std::int64_t(logformat::kRecordHeaderSize) + size ||
        QByteArrayView(tail + 8, logformat::kIndexedMarker.size()) != logformat::kIndexedMarker) {
        problem(offset, QStringLiteral("malformed index record"));
        return false;
    }
    mIndexEntries = entriesBytes / 8;
    return true;
}

} // namespace sc::ssl
