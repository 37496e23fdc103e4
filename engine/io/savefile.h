// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>

namespace sc {

/// Replaces the file at @p path with @p data through QSaveFile: the new bytes
/// go to a temporary file next to it that is renamed over the old one only
/// when every write and the final sync to disk succeeded, so a failure (a
/// full disk, a read-only directory) or a crash mid-save never destroys or
/// truncates the old file. On failure returns false and, if @p error is
/// given, sets it to `PATH: error: REASON` with the operating system's
/// reason in words (e.g. "No space left on device").
/// Thread-safety: reentrant; two writers of one path need a lock (see
/// memorystore.h), or the last rename wins.
bool writeFileAtomically(const QString &path, const QByteArray &data, QString *error);

} // namespace sc
