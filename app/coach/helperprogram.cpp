// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/helperprogram.h"

#include "app/coach/command.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace sc::cli {

namespace {

/// "coach-ssl" -> "SC_COACH_SSL"
QByteArray environmentName(const QString &program)
{
    return "SC_" + program.toUpper().replace(u'-', u'_').toLatin1();
}

QString helperPath(const QString &program)
{
    QString given = qEnvironmentVariable(environmentName(program).constData());
    if (!given.isEmpty())
        return given;
    const QDir here(QCoreApplication::applicationDirPath());
    // The build tree keeps every program in one directory; an installation
    // puts the helpers, which no one runs by hand, under libexec.
    const QString installed =
        here.filePath(QStringLiteral(SC_COACH_LIBEXEC_RELATIVE "/") + program);
    for (const QString &candidate : {here.filePath(program), installed})
        if (QFileInfo(candidate).isExecutable())
            return QDir::cleanPath(candidate);
    return QDir::cleanPath(installed);
}

} // namespace

int execHelper(const QString &program, char *argv[])
{
    // exec, not a child process: stdin, stdout, stderr, signals and the
    // exit status are the helper's own, byte for byte, and no second
    // process waits for it.
    const QByteArray path = QFile::encodeName(helperPath(program));
    ::execv(path.constData(), argv);
    const int error = errno;
    std::fprintf(stderr, "coach: cannot run %s for 'coach %s': %s (%s may name %s)\n",
                 path.constData(), argv[1] ? argv[1] : "", std::strerror(error),
                 environmentName(program).constData(), qPrintable(program));
    return InvalidInput;
}

} // namespace sc::cli
