// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/model/planbase.h"

#include "engine/io/messagetext.h"

#include <QRegularExpression>

namespace sc {

int Planbase::indexOfPlan(QStringView name) const
{
    for (int i = 0; i < int(plans.size()); ++i)
        if (plans[i].name == name)
            return i;
    return -1;
}

QStringList splitTags(QStringView text)
{
    static const QRegularExpression space(QStringLiteral("\\s+"));
    return text.toString().split(space, Qt::SkipEmptyParts);
}

QString tagsProblem(const QStringList &tags)
{
    static const QRegularExpression space(QStringLiteral("\\s"));
    for (qsizetype t = 0; t < tags.size(); ++t) {
        const QString &tag = tags[t];
        if (tag.isEmpty() || tag.contains(space))
            return QStringLiteral("tag %1 is empty or holds white space (tags are single words, "
                                  "separated by spaces)")
                .arg(quoted(tag));
        if (tag.size() > Plan::kMaxTagLength)
            return QStringLiteral("tag %1 is longer than %2 characters")
                .arg(quoted(tag.left(Plan::kMaxTagLength) + u'\u2026'),
                     QString::number(Plan::kMaxTagLength));
        if (tags.indexOf(tag) < t)
            return QStringLiteral("tag %1 appears twice").arg(quoted(tag));
    }
    return {};
}

} // namespace sc
