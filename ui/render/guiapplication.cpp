// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/guiapplication.h"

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
    return std::make_unique<QGuiApplication>(count, args.data());
}

bool hasGuiApplication()
{
    return qobject_cast<QGuiApplication *>(QCoreApplication::instance()) != nullptr;
}

} // namespace sc
