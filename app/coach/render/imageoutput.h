// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QSize>
#include <QString>

#include <optional>

namespace sc::cli {

/// What `coach render` and `coach map` share to read a picture's size.
inline constexpr QSize kDefaultImageSize(1280, 800);
inline constexpr int kMaxImageSide = 8192;

/// "WxH", each side 64 to kMaxImageSide; nullopt otherwise.
std::optional<QSize> parseImageSize(const QString &text);
/// The usage error text for a bad --size value.
QString imageSizeError(const QString &text);

} // namespace sc::cli
