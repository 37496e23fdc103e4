// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

class QMainWindow;

namespace sc {

/// The About box's text (rich text): the Strategist's version, the git
/// commit it was built from and the file formats it reads and writes.
QString aboutText();

/// Adds the Help menu with "About Strategist" (and "About Qt") to @p window.
void addHelpMenu(QMainWindow *window);

} // namespace sc
