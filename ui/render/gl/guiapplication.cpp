// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/gl/guiapplication.h"

#include <QtGlobal>

#include <vector>

namespace sc {

std::unique_ptr<QGuiApplication> ensureGuiApplication(int argc, char **argv)
{
    if (QCoreApplication::instance()) {
        if (!hasGuiApplication())
            qWarning("sc::ensureGuiApplication: a QCoreApplication exists already; "
                     "the field will be drawn without text");
        return nullptr;
    }
    // "-platform offscreen" on the command line wins over QT_QPA_PLATFORM.
    // Qt keeps pointers into argv for the application's lifetime and strips
    // the arguments it consumes, so the extended copy lives on (one per
    // process; a second application would reuse it).
    static std::vector<char *> args;
    static int count = 0;
    static char platformFlag[] = "-platform";
    static char platformName[] = "offscreen";
    args.assign(argv, argv + argc);
    args.push_back(platformFlag);
    args.push_back(platformName);
    args.push_back(nullptr);
    count = argc + 2;
    // Without a session (a CI job, a cron job), Qt's platform setup says on
    // stderr that XDG_RUNTIME_DIR is unset: true, harmless, and noise in a
    // command line tool's output. Only that notice is dropped, and only
    // while the application is made.
    static QtMessageHandler previous = nullptr;
    previous = qInstallMessageHandler(
        [](QtMsgType type, const QMessageLogContext &context, const QString &message) {
            if (message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR")))
                return;
            if (previous)
                previous(type, context, message);
            else
                qt_message_output(type, context, message);
        });
    auto app = std::make_unique<QGuiApplication>(count, args.data());
    qInstallMessageHandler(previous);
    return app;
}

bool hasGuiApplication()
{
    return qobject_cast<QGuiApplication *>(QCoreApplication::instance()) != nullptr;
}

} // namespace sc
