// SPDX-License-Identifier: GPL-3.0-or-later
// coach-render: `coach` with the field renderer, which `coach` runs for
// the command lines that draw (`render`, `map --output`).
#include "app/coach/coachmain.h"
#include "app/coach/render/renderdrawing.h"

#include "ui/render/gl/guiapplication.h"

int main(int argc, char *argv[])
{
    // Text needs a QGuiApplication: an offscreen one, so that it runs with
    // no display whatever DISPLAY and QT_QPA_PLATFORM say.
    const auto app = sc::ensureGuiApplication(argc, argv);
    sc::cli::installFieldRenderer();
    return sc::cli::runCoach();
}
