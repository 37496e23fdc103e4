// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>

namespace sc {

/// Replaces the file at @p path with @p data through QSaveFile: the new bytes
/// go to a temporary file that is renamed over the old one only when all of
/// them are written, so a failure or a crash mid-save never destroys the old
/// file. On failure returns false and, if @p error is given, says why.
bool writeFileAtomically(const QString &path, const QByteArray &data, QString *error);

} // namespace sc
