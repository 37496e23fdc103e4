// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <memory>

namespace sc::ssl {

/// A file read front to back, plain or gzip-compressed, never whole in
/// memory.
class ByteSource
{
public:
    virtual ~ByteSource() = default;
    /// Reads up to @p size bytes; fewer only at the end of the data or on
    /// an error (see error()).
    virtual std::int64_t read(char *data, std::int64_t size) = 0;
    /// Skips @p size bytes; returns how many were skipped.
    virtual std::int64_t skip(std::int64_t size);
    /// Bytes left when known (a plain file), -1 otherwise (gzip).
    virtual std::int64_t remaining() const = 0;
    /// Offset of the next byte in the (uncompressed) data.
    virtual std::int64_t position() const = 0;
    /// Empty, or why the data could not be read (a corrupt gzip stream).
    virtual QString error() const = 0;

    /// A gzip reader when @p path ends in "gz", a plain one otherwise;
    /// null with @p error set when the file cannot be opened.
    static std::unique_ptr<ByteSource> open(const QString &path, QString *error);
    /// Bytes already in memory (the fuzz target, tests).
    static std::unique_ptr<ByteSource> fromBytes(QByteArray bytes);
};

} // namespace sc::ssl
