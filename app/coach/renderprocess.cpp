// SPDX-License-Identifier: GPL-3.0-or-later
#include "renderprocess.h"

#include "command.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace sc::cli {

namespace {

QString coachRenderPath()
{
    const QString given = qEnvironmentVariable("SC_COACH_RENDER");
    if (!given.isEmpty())
        return given;
    const QDir here(QCoreApplication::applicationDirPath());
    // The build tree keeps both programs in one directory; an installation
    // puts coach-render, which no one runs by hand, under libexec.
    for (const QString &candidate :
         {here.filePath(QStringLiteral("coach-render")),
          here.filePath(QStringLiteral(SC_COACH_RENDER_RELATIVE "/coach-render"))})
        if (QFileInfo(candidate).isExecutable())
            return QDir::cleanPath(candidate);
    return here.filePath(QStringLiteral(SC_COACH_RENDER_RELATIVE "/coach-render"));
}

} // namespace

int execCoachRender(char *argv[])
{
    // exec, not a child process: stdin, stdout, stderr, signals and the
    // exit status are coach-render's own, byte for byte, and no second
    // process waits for it.
    const QByteArray path = QFile::encodeName(coachRenderPath());
    ::execv(path.constData(), argv);
    const int error = errno;
    std::fprintf(stderr, "coach: cannot run %s, which draws for coach: %s\n", path.constData(),
                 std::strerror(error));
    return InvalidInput;
}

} // namespace sc::cli
