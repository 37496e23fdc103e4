// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/render/imageoutput.h"

#include <QRegularExpression>

namespace sc::cli {

std::optional<QSize> parseImageSize(const QString &text)
{
    static const QRegularExpression pattern(QStringLiteral("^(\\d{1,5})[xX](\\d{1,5})$"));
    const QRegularExpressionMatch m = pattern.match(text);
    if (!m.hasMatch())
        return std::nullopt;
    const QSize size(m.captured(1).toInt(), m.captured(2).toInt());
    if (size.width() < 64 || size.height() < 64 || size.width() > kMaxImageSide ||
        size.height() > kMaxImageSide)
        return std::nullopt;
    return size;
}

QString imageSizeError(const QString &text)
{
    return QStringLiteral("--size takes WxH, each 64 to %1, not '%2'").arg(kMaxImageSide).arg(text);
}

} // namespace sc::cli
