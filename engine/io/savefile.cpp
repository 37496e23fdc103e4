// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/savefile.h"

#include <QSaveFile>

#include <cerrno>

#ifdef Q_OS_UNIX
#include <unistd.h>
#endif

namespace sc {

namespace {

/// The operating system's words for why @p file failed. Qt's own text can be
/// empty or "Unknown error" when the failure surfaced later than the call
/// that set errno; @p osError, taken right after the failing call, is then
/// the better witness.
QString reasonOf(const QFileDevice &file, int osError)
{
    const QString qt = file.errorString();
    if (osError != 0 && (qt.isEmpty() || qt.contains(QLatin1String("Unknown error"))))
        return qt_error_string(osError);
    return qt.isEmpty() ? QStringLiteral("cannot write the file") : qt;
}

} // namespace

bool writeFileAtomically(const QString &path, const QByteArray &data, QString *error)
{
    QSaveFile file(path);
    const auto fail = [&](const QString &reason) {
        if (error)
            *error = QStringLiteral("%1: error: %2").arg(path, reason);
        file.cancelWriting();
        return false;
    };
    // Unbuffered: every write reaches the system now, so a full disk shows
    // in the write that hit it, not in a flush whose result commit() ignores.
    errno = 0;
    if (!file.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
        return fail(reasonOf(file, errno));
    for (qint64 done = 0; done < data.size();) {
        errno = 0;
        const qint64 n = file.write(data.constData() + done, data.size() - done);
        if (n <= 0)
            return fail(reasonOf(file, errno ? errno : EIO));
        done += n;
    }
#ifdef Q_OS_UNIX
    // QSaveFile syncs too but ignores the result; a disk that is full (or
    // gone) may say so only here, and then the old file must stay.
    if (::fsync(file.handle()) != 0)
        return fail(qt_error_string(errno));
#endif
    errno = 0;
    if (!file.commit()) {
        const int osError = errno;
        if (error)
            *error = QStringLiteral("%1: error: %2").arg(path, reasonOf(file, osError));
        return false;
    }
    return true;
}

} // namespace sc
