// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/savefile.h"

#include <QSaveFile>

namespace sc {

bool writeFileAtomically(const QString &path, const QByteArray &data, QString *error)
{
    QSaveFile file(path);
    const auto fail = [&](const QString &what) {
        if (error)
            *error = QStringLiteral("cannot %1 %2: %3").arg(what, path, file.errorString());
        file.cancelWriting();
        return false;
    };
    if (!file.open(QIODevice::WriteOnly))
        return fail(QStringLiteral("open"));
    if (file.write(data) != data.size())
        return fail(QStringLiteral("write"));
    if (!file.commit())
        return fail(QStringLiteral("save"));
    return true;
}

} // namespace sc
