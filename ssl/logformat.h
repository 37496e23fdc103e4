// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArrayView>

#include <cstdint>

namespace sc::ssl {

/// The league's `SSL_LOG_FILE` layout (docs/ssl.md): a 16-byte header
/// ("SSL_LOG_FILE", int32 big-endian version 1), then records of an int64
/// receive time in ns, an int32 type, an int32 size and that many payload
/// bytes, all big-endian.
namespace logformat {
inline constexpr QByteArrayView kMagic = "SSL_LOG_FILE";
inline constexpr std::int32_t kVersion = 1;
inline constexpr int kHeaderSize = 16;
inline constexpr int kRecordHeaderSize = 16;
/// Ends an indexed file: the last record (type Index) holds the record
/// offsets, an int64 "seek back" and these 7 bytes.
inline constexpr QByteArrayView kIndexedMarker = "INDEXED";
/// No UDP datagram is larger; an index of a long game is (8 bytes a record).
inline constexpr std::int32_t kMaxPayload = 1 << 16;
inline constexpr std::int32_t kMaxIndexPayload = 64 << 20;
} // namespace logformat

/// Record types (ssl-go-tools numbering).
enum class LogMessageType : std::int32_t
{
    Blank = 0,
    Unknown = 1,
    Vision2010 = 2,
    Referee2013 = 3,
    Vision2014 = 4,
    Tracker2020 = 5,
    Index2021 = 6
};

} // namespace sc::ssl
