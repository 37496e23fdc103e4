// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/bytesource.h"

#include <QFile>

#include <zlib.h>

#include <algorithm>

namespace sc::ssl {

namespace {

class PlainSource final : public ByteSource
{
public:
    explicit PlainSource(const QString &path) : mFile(path) {}
    bool open()
    {
        if (!mFile.open(QIODevice::ReadOnly))
            return false;
        mSize = mFile.size(); // once: size() asks the system every time
        return true;
    }
    QString openError() const { return mFile.errorString(); }

    std::int64_t read(char *data, std::int64_t size) override
    {
        const qint64 n = mFile.read(data, size);
        if (n < 0) {
            mError = mFile.errorString();
            return 0;
        }
        return n;
    }
    std::int64_t skip(std::int64_t size) override
    {
        const std::int64_t n = std::min(size, remaining());
        mFile.seek(mFile.pos() + n);
        return n;
    }
    std::int64_t remaining() const override { return mSize - mFile.pos(); }
    std::int64_t position() const override { return mFile.pos(); }
    QString error() const override { return mError; }

private:
    QFile mFile;
    std::int64_t mSize = 0;
    QString mError;
};

class GzipSource final : public ByteSource
{
public:
    explicit GzipSource(gzFile file) : mFile(file) { gzbuffer(mFile, 1 << 17); }
    ~GzipSource() override { gzclose(mFile); }

    std::int64_t read(char *data, std::int64_t size) override
    {
        std::int64_t done = 0;
        while (done < size && mError.isEmpty()) {
            const unsigned chunk = unsigned(std::min<std::int64_t>(size - done, 1 << 30));
            const int n = gzread(mFile, data + done, chunk);
            if (n < 0) {
                int code = 0;
                mError = QString::fromLatin1(gzerror(mFile, &code));
                break;
            }
            if (n == 0) {
                // A stream cut short reads as an end; zlib says so here.
                int code = 0;
                const char *message = gzerror(mFile, &code);
                if (code != Z_OK && code != Z_BUF_ERROR)
                    mError = QString::fromLatin1(message);
                else if (code == Z_BUF_ERROR)
                    mError = QStringLiteral("the compressed data ends early");
                break;
            }
            done += n;
        }
        mPosition += done;
        return done;
    }
    std::int64_t remaining() const override { return -1; }
    std::int64_t position() const override { return mPosition; }
    QString error() const override { return mError; }

private:
    gzFile mFile;
    std::int64_t mPosition = 0;
    QString mError;
};

class MemorySource final : public ByteSource
{
public:
    explicit MemorySource(QByteArray bytes) : mBytes(std::move(bytes)) {}
    std::int64_t read(char *data, std::int64_t size) override
    {
        const std::int64_t n = std::min(size, remaining());
        std::copy_n(mBytes.constData() + mPosition, n, data);
        mPosition += n;
        return n;
    }
    std::int64_t skip(std::int64_t size) override
    {
        const std::int64_t n = std::min(size, remaining());
        mPosition += n;
        return n;
    }
    std::int64_t remaining() const override { return mBytes.size() - mPosition; }
    std::int64_t position() const override { return mPosition; }
    QString error() const override { return {}; }

private:
    QByteArray mBytes;
    std::int64_t mPosition = 0;
};

} // namespace

std::unique_ptr<ByteSource> ByteSource::fromBytes(QByteArray bytes)
{
    return std::make_unique<MemorySource>(std::move(bytes));
}

std::int64_t ByteSource::skip(std::int64_t size)
{
    char buffer[8192];
    std::int64_t done = 0;
    while (done < size) {
        const std::int64_t n = read(buffer, std::min<std::int64_t>(size - done, sizeof buffer));
        if (n <= 0)
            break;
        done += n;
    }
    return done;
}

std::unique_ptr<ByteSource> ByteSource::open(const QString &path, QString *error)
{
    if (path.endsWith(u"gz")) {
        const QByteArray name = QFile::encodeName(path);
        if (gzFile f = gzopen(name.constData(), "rb"))
            return std::make_unique<GzipSource>(f);
        if (error)
            *error = QStringLiteral("cannot open the file");
        return nullptr;
    }
    auto source = std::make_unique<PlainSource>(path);
    if (!source->open()) {
        if (error)
            *error = source->openError();
        return nullptr;
    }
    return source;
}

} // namespace sc::ssl
