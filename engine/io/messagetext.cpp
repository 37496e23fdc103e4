// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/messagetext.h"

namespace sc {

QString quoted(QStringView text)
{
    constexpr qsizetype kMaxShown = 48;
    QString out;
    out += u'\'';
    if (text.size() <= kMaxShown) {
        out += text;
    } else {
        out += text.first(kMaxShown / 2);
        out += QStringLiteral("...");
        out += text.last(kMaxShown / 2 - 3);
    }
    out += u'\'';
    return out;
}

} // namespace sc
