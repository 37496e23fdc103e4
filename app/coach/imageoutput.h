// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "command.h"

#include <QImage>
#include <QSize>
#include <QString>

#include <optional>

namespace sc::cli {

/// What `coach render` and `coach map` share to write a picture.
inline constexpr QSize kDefaultImageSize(1280, 800);
inline constexpr int kMaxImageSide = 8192;

/// "WxH", each side 64 to kMaxImageSide; nullopt otherwise.
std::optional<QSize> parseImageSize(const QString &text);
/// The usage error text for a bad --size value.
QString imageSizeError(const QString &text);

/// Writes @p image atomically as PNG; on failure says so on stderr as
/// "coach COMMAND: cannot write PATH: WHY" and returns InvalidInput.
int writePng(const QImage &image, const QString &path, const QString &command, Io &io);

/// Takes the Mesa shader compiler's fast path for a process that draws one
/// frame, unless the user set GALLIVM_PERF.
void preferFastShaderCompile();

} // namespace sc::cli
