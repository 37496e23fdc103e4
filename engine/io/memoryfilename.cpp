// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/memoryfilename.h"

#include <QCryptographicHash>
#include <QList>

namespace sc {

namespace {

constexpr int kHashDigits = 12;

/// Whether code point @p c may stand in a file name as it is. Fixed ranges,
/// so that a name maps to the same file whatever Qt's Unicode version.
bool kept(char32_t c)
{
    if (c < 0x80)
        return (c >= u'a' && c <= u'z') || (c >= u'A' && c <= u'Z') || (c >= u'0' && c <= u'9') ||
               c == u'-' || c == u'_';
    const bool invisible = c <= 0xA0 || c == 0xAD || c == 0x1680 || c == 0x180E ||
                           (c >= 0x2000 && c <= 0x206F) || c == 0x3000 ||
                           (c >= 0xD800 && c <= 0xDFFF) || (c >= 0xFE00 && c <= 0xFE0F) ||
                           c == 0xFEFF || (c >= 0xFFF0 && c <= 0xFFFF) ||
                           (c >= 0xE0000 && c <= 0xE0FFF) || c > 0x10FFFF;
    return !invisible;
}

} // namespace

QString memoryFileNameForTeam(const QString &team)
{
    const QString suffix = QStringLiteral(".memory.xml");
    QString stem;
    bool changed = team.isEmpty() || team.toUtf8().size() > kMaxStemBytes;
    for (const char32_t c : team.toUcs4()) {
        const bool keep = kept(c);
        changed |= !keep;
        stem += keep ? QString::fromUcs4(&c, 1) : QStringLiteral("_");
    }
    if (!changed)
        return stem + suffix;
    // Cut whole characters until the stem, '~' and the hash fit.
    const int room = kMaxStemBytes - 1 - kHashDigits;
    while (stem.toUtf8().size() > room)
        stem.chop(stem.back().isLowSurrogate() ? 2 : 1);
    if (stem.isEmpty())
        stem = QStringLiteral("unnamed");
    const QByteArray hash =
        QCryptographicHash::hash(team.toUtf8(), QCryptographicHash::Sha256).toHex();
    return stem + u'~' + QString::fromLatin1(hash.left(kHashDigits)) + suffix;
}

} // namespace sc
