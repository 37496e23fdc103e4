// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/logwriter.h"

#include <QFile>
#include <QtEndian>

#include <zlib.h>

namespace sc::ssl {

struct LogWriter::Sink
{
    QFile file;
    gzFile gz = nullptr;
    bool ok = true;

    void put(QByteArrayView bytes)
    {
        if (bytes.isEmpty())
            return;
        if (gz)
            ok = gzwrite(gz, bytes.data(), unsigned(bytes.size())) == int(bytes.size()) && ok;
        else
            ok = file.write(bytes.data(), bytes.size()) == bytes.size() && ok;
    }
};

LogWriter::LogWriter() = default;

LogWriter::~LogWriter()
{
    close();
}

QByteArray LogWriter::header(std::int32_t version)
{
    QByteArray h = logformat::kMagic.toByteArray();
    h.resize(logformat::kHeaderSize);
    qToBigEndian<qint32>(version, h.data() + logformat::kMagic.size());
    return h;
}

QByteArray LogWriter::recordHeader(std::int64_t timestampNs, std::int32_t type, std::int32_t size)
{
    QByteArray h(logformat::kRecordHeaderSize, Qt::Uninitialized);
    qToBigEndian<qint64>(timestampNs, h.data());
    qToBigEndian<qint32>(type, h.data() + 8);
    qToBigEndian<qint32>(size, h.data() + 12);
    return h;
}

bool LogWriter::open(const QString &path, std::int32_t version)
{
    close();
    mSink = std::make_unique<Sink>();
    if (path.endsWith(u"gz")) {
        mSink->gz = gzopen(QFile::encodeName(path).constData(), "wb6");
        if (!mSink->gz) {
            mSink.reset();
            return false;
        }
    } else {
        mSink->file.setFileName(path);
        if (!mSink->file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
            mSink.reset();
            return false;
        }
    }
    mOffsets.clear();
    mPosition = 0;
    writeRaw(header(version));
    return true;
}

void LogWriter::writeRaw(QByteArrayView bytes)
{
    if (!mSink)
        return;
    mSink->put(bytes);
    mPosition += bytes.size();
}

void LogWriter::write(std::int64_t timestampNs, std::int32_t type, QByteArrayView payload)
{
    mOffsets.push_back(mPosition);
    writeRaw(recordHeader(timestampNs, type, std::int32_t(payload.size())));
    writeRaw(payload);
}

void LogWriter::writeIndex()
{
    const int trailer = 8 + int(logformat::kIndexedMarker.size());
    const auto size = std::int32_t(mOffsets.size() * 8 + trailer);
    QByteArray body(qsizetype(mOffsets.size() * 8), Qt::Uninitialized);
    for (std::size_t i = 0; i < mOffsets.size(); ++i)
        qToBigEndian<qint64>(mOffsets[i], body.data() + i * 8);
    QByteArray tail(8, Qt::Uninitialized);
    qToBigEndian<qint64>(logformat::kRecordHeaderSize + size, tail.data());
    tail += logformat::kIndexedMarker.toByteArray();
    writeRaw(recordHeader(0, std::int32_t(LogMessageType::Index2021), size));
    writeRaw(body);
    writeRaw(tail);
}

bool LogWriter::close()
{
    if (!mSink)
        return true;
    bool ok = mSink->ok;
    if (mSink->gz)
        ok = gzclose(mSink->gz) == Z_OK && ok;
    else
        ok = mSink->file.flush() && ok;
    mSink.reset();
    return ok;
}

} // namespace sc::ssl
