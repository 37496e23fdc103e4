// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/planname.h"

#include <QRegularExpression>

namespace sc {

namespace {

const QString kMirroredSuffix = QStringLiteral(" (mirrored)");

/// @p to written in the case of @p from: "Left" -> "Right", "LEFT" -> "RIGHT".
QString inCaseOf(const QString &from, const QString &to)
{
    if (from == from.toUpper())
        return to.toUpper();
    if (from.front().isUpper())
        return to.front().toUpper() + to.mid(1);
    return to;
}

} // namespace

QString mirroredPlanName(const QString &name)
{
    // A side word stands between non-letters: "left-wing", "wing_left 2",
    // but not "leftover".
    static const QRegularExpression side(QStringLiteral("(?<!\\p{L})(left|right)(?!\\p{L})"),
                                         QRegularExpression::CaseInsensitiveOption);
    QString out;
    qsizetype last = 0;
    bool swapped = false;
    for (const QRegularExpressionMatch &m : side.globalMatch(name)) {
        const QString word = m.captured(1);
        out += name.mid(last, m.capturedStart(1) - last);
        out += inCaseOf(word, word.compare(u"left", Qt::CaseInsensitive) == 0
                                  ? QStringLiteral("right")
                                  : QStringLiteral("left"));
        last = m.capturedEnd(1);
        swapped = true;
    }
    if (swapped)
        return out + name.mid(last);
    if (name.endsWith(kMirroredSuffix))
        return name.chopped(kMirroredSuffix.size());
    return name + kMirroredSuffix;
}

} // namespace sc
